// SPDX-License-Identifier: Apache-2.0
// Golden connectivity payloads of format version 1: each file under tests/golden/v1/ must keep
// decoding to the mesh recorded in connectivity_expected.txt (counts, order flag and the XXH64
// of the decoded index array). The files are never edited; a format change adds a new folder.
#include <gtest/gtest.h>
#include <xxhash.h>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_encoder.h"
#include "tests/connectivity/mesh_generators.h"
#include "tests/support/test_paths.h"

namespace ddc::connectivity {
namespace {

using testing::TestMesh;

std::string GoldenDir() { return ddc::testing::TestDataDir() + "/golden/v1"; }

uint64_t HashTriangles(const std::vector<uint32_t>& triangles) {
  std::vector<uint8_t> bytes;
  bytes.reserve(triangles.size() * 4);
  for (const uint32_t v : triangles) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  return XXH64(bytes.data(), bytes.size(), 0);
}

struct GoldenCase {
  std::string file;
  TestMesh mesh;
  OrderMode keep_order;
};

// The meshes behind the golden files (used only to create them, and as a second check).
std::vector<GoldenCase> GoldenCases() {
  std::mt19937 rng(20240601);
  std::vector<GoldenCase> cases;
  TestMesh grid = testing::ShuffleVertices(testing::Grid(4, 3), rng);
  grid = testing::RotateCorners(testing::ShuffleFaces(grid, rng), rng);
  cases.push_back({"connectivity_grid_ordered.bin", grid, OrderMode::kAll});
  cases.push_back(
      {"connectivity_icosphere_unordered.bin", testing::Icosphere(1), OrderMode::kNone});

  TestMesh defects = testing::Concatenate(testing::Icosphere(0), testing::Grid(3, 2));
  defects.num_vertices += 2;  // unreferenced
  const uint32_t v = defects.num_vertices;
  defects.num_vertices += 2;
  defects.triangles.insert(defects.triangles.end(), {0, 11, v, 11, 0, v + 1});  // fin edge 0-11
  defects.triangles.insert(defects.triangles.end(), {0, 11, 5});                // duplicate face
  defects.triangles.insert(defects.triangles.end(), {3, 3, 4, 6, 6, 6});        // degenerate
  defects.triangles.insert(defects.triangles.end(), {0, 12, 13});               // bowtie at 0
  defects = testing::ShuffleFaces(testing::ShuffleVertices(defects, rng), rng);
  cases.push_back({"connectivity_defects_ordered.bin", defects, OrderMode::kAll});
  cases.push_back({"connectivity_defects_unordered.bin", defects, OrderMode::kNone});

  TestMesh degenerate;
  degenerate.num_vertices = 4;
  degenerate.triangles = {0, 0, 1, 2, 3, 3, 1, 1, 1};
  cases.push_back({"connectivity_degenerate_only.bin", degenerate, OrderMode::kAll});
  TestMesh points;
  points.num_vertices = 5;
  cases.push_back({"connectivity_no_faces.bin", points, OrderMode::kAll});
  return cases;
}

struct Expected {
  std::string file;
  uint32_t num_vertices = 0;
  uint32_t num_faces = 0;
  OrderMode order = OrderMode::kAll;
  uint64_t hash = 0;
};

// The order column of connectivity_expected.txt: 1 all, 0 none (the v1 files), 2 vertices.
OrderMode OrderOfColumn(int order) {
  return order == 1 ? OrderMode::kAll : order == 2 ? OrderMode::kVertices : OrderMode::kNone;
}
int ColumnOfOrder(OrderMode order) {
  return order == OrderMode::kAll ? 1 : order == OrderMode::kVertices ? 2 : 0;
}

std::vector<Expected> ReadExpected() {
  std::vector<Expected> out;
  std::ifstream in(GoldenDir() + "/connectivity_expected.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Expected e;
    int order = 0;
    std::string hash;
    fields >> e.file >> e.num_vertices >> e.num_faces >> order >> hash;
    if (!fields) continue;
    e.order = OrderOfColumn(order);
    e.hash = std::stoull(hash, nullptr, 16);
    out.push_back(e);
  }
  return out;
}

std::vector<uint8_t> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST(ConnectivityGoldenTest, EveryGoldenFileDecodesToItsRecordedMesh) {
  const std::vector<Expected> expected = ReadExpected();
  ASSERT_EQ(expected.size(), GoldenCases().size()) << "connectivity_expected.txt incomplete";
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.file);
    const std::vector<uint8_t> payload = ReadFile(GoldenDir() + "/" + e.file);
    ASSERT_FALSE(payload.empty());
    const Result<DecodedConnectivity> dec = DecodeConnectivity(payload.data(), payload.size());
    ASSERT_TRUE(dec.ok()) << dec.status().ToString();
    EXPECT_EQ(dec.value().num_vertices, e.num_vertices);
    EXPECT_EQ(dec.value().triangles.size(), 3 * size_t{e.num_faces});
    EXPECT_EQ(dec.value().order, e.order);
    EXPECT_EQ(HashTriangles(dec.value().triangles), e.hash);
  }
}

// The ordered golden files hold exactly their generating meshes.
TEST(ConnectivityGoldenTest, OrderedGoldenFilesHoldTheirMeshes) {
  for (const GoldenCase& c : GoldenCases()) {
    if (c.keep_order != OrderMode::kAll) continue;
    SCOPED_TRACE(c.file);
    const std::vector<uint8_t> payload = ReadFile(GoldenDir() + "/" + c.file);
    const Result<DecodedConnectivity> dec = DecodeConnectivity(payload.data(), payload.size());
    ASSERT_TRUE(dec.ok()) << dec.status().ToString();
    EXPECT_EQ(dec.value().num_vertices, c.mesh.num_vertices);
    EXPECT_EQ(dec.value().triangles, c.mesh.triangles);
  }
}

// The encoder still writes the golden bytes: adding an order mode changed neither the ordered
// nor the unordered payload.
TEST(ConnectivityGoldenTest, EncoderReproducesTheGoldenBytes) {
  for (const GoldenCase& c : GoldenCases()) {
    SCOPED_TRACE(c.file);
    ConnectivityOptions opts;
    opts.keep_order = c.keep_order;
    const Result<ConnectivityEncoding> enc =
        EncodeConnectivity(c.mesh.num_vertices, c.mesh.triangles, opts);
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    EXPECT_EQ(enc.value().payload, ReadFile(GoldenDir() + "/" + c.file));
  }
}

// Creates the golden files of a NEW format version folder; refuses to overwrite. Run once:
//   connectivity_golden_tests --gtest_also_run_disabled_tests --gtest_filter=*WriteGolden*
TEST(ConnectivityGoldenTest, DISABLED_WriteGoldenFiles) {
  std::filesystem::create_directories(GoldenDir());
  const std::string expected_path = GoldenDir() + "/connectivity_expected.txt";
  ASSERT_FALSE(std::filesystem::exists(expected_path)) << "golden files exist: never rewrite";
  std::ofstream expected(expected_path);
  expected << "# file num_vertices num_faces order (1 all, 0 none, 2 vertices) xxh64(decoded "
              "indices as LE u32)\n";
  for (const GoldenCase& c : GoldenCases()) {
    ConnectivityOptions opts;
    opts.keep_order = c.keep_order;
    const Result<ConnectivityEncoding> enc =
        EncodeConnectivity(c.mesh.num_vertices, c.mesh.triangles, opts);
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    const std::vector<uint8_t>& payload = enc.value().payload;
    std::ofstream(GoldenDir() + "/" + c.file, std::ios::binary)
        .write(reinterpret_cast<const char*>(payload.data()),
               static_cast<std::streamsize>(payload.size()));
    const Result<DecodedConnectivity> dec = DecodeConnectivity(payload.data(), payload.size());
    ASSERT_TRUE(dec.ok());
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, HashTriangles(dec.value().triangles));
    expected << c.file << ' ' << dec.value().num_vertices << ' ' << dec.value().triangles.size() / 3
             << ' ' << ColumnOfOrder(dec.value().order) << ' ' << hash << '\n';
  }
}

}  // namespace
}  // namespace ddc::connectivity
