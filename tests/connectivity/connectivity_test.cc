// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_encoder.h"
#include "tests/connectivity/mesh_generators.h"
#include "tests/support/test_paths.h"

namespace ddc::connectivity {
namespace {

using testing::TestMesh;

constexpr OrderMode kAllModes[] = {OrderMode::kAll, OrderMode::kVertices, OrderMode::kNone};

ConnectivityEncoding EncodeOrDie(const TestMesh& m, OrderMode keep_order = OrderMode::kAll) {
  ConnectivityOptions opts;
  opts.keep_order = keep_order;
  Result<ConnectivityEncoding> enc = EncodeConnectivity(m.num_vertices, m.triangles, opts);
  EXPECT_TRUE(enc.ok()) << enc.status().ToString();
  if (!enc.ok()) return ConnectivityEncoding();
  return std::move(enc).value();
}

Result<DecodedConnectivity> DecodeCopy(const std::vector<uint8_t>& payload,
                                       const ConnectivityLimits& limits = {}) {
  // A fresh, exactly sized buffer: ASan then sees any read past the end.
  const std::vector<uint8_t> copy(payload);
  return DecodeConnectivity(copy.data(), copy.size(), limits);
}

void ExpectExactRoundTrip(const TestMesh& m) {
  const ConnectivityEncoding enc = EncodeOrDie(m);
  ASSERT_FALSE(enc.payload.empty());
  EXPECT_TRUE(enc.vertex_order.empty());
  EXPECT_TRUE(enc.face_order.empty());
  EXPECT_EQ(enc.bytes.draco + enc.bytes.vertex_permutation + enc.bytes.face_permutation +
                enc.bytes.side_info,
            enc.payload.size());
  Result<DecodedConnectivity> dec = DecodeCopy(enc.payload);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  EXPECT_EQ(dec.value().order, OrderMode::kAll);
  EXPECT_EQ(dec.value().num_vertices, m.num_vertices);
  ASSERT_EQ(dec.value().triangles.size(), m.triangles.size());
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    ASSERT_EQ(dec.value().triangles[i], m.triangles[i]) << "face " << i / 3 << " corner " << i % 3;
  }
}

bool IsPermutation(const std::vector<uint32_t>& p, size_t n) {
  if (p.size() != n) return false;
  std::vector<bool> seen(n, false);
  for (const uint32_t x : p) {
    if (x >= n || seen[x]) return false;
    seen[x] = true;
  }
  return true;
}

// True when `got` is `want` in the same cyclic order, possibly rotated.
bool IsRotationOf(const std::array<uint32_t, 3>& got, const uint32_t* want) {
  bool same = false;
  for (int r = 0; r < 3; ++r) {
    same |= got[r] == want[0] && got[(r + 1) % 3] == want[1] && got[(r + 2) % 3] == want[2];
  }
  return same;
}

// The faces as a multiset of oriented triangles: each rotated to start at its smallest index.
std::vector<std::array<uint32_t, 3>> OrientedFaceSet(const std::vector<uint32_t>& triangles) {
  std::vector<std::array<uint32_t, 3>> faces;
  for (size_t f = 0; f < triangles.size() / 3; ++f) {
    const uint32_t* c = &triangles[3 * f];
    const int first = c[1] < c[0] && c[1] <= c[2] ? 1 : c[2] < c[0] && c[2] < c[1] ? 2 : 0;
    faces.push_back({c[first], c[(first + 1) % 3], c[(first + 2) % 3]});
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

// Without order: the decoded mesh is the input relabelled by the reported permutations, each
// face with its corners in the same cyclic order (possibly rotated).
void ExpectRelabelledRoundTrip(const TestMesh& m) {
  const ConnectivityEncoding enc = EncodeOrDie(m, OrderMode::kNone);
  EXPECT_EQ(enc.bytes.vertex_permutation, 0u);
  EXPECT_EQ(enc.bytes.face_permutation, 0u);
  ASSERT_TRUE(IsPermutation(enc.vertex_order, m.num_vertices));
  ASSERT_TRUE(IsPermutation(enc.face_order, m.num_faces()));
  Result<DecodedConnectivity> dec = DecodeCopy(enc.payload);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  EXPECT_EQ(dec.value().order, OrderMode::kNone);
  EXPECT_EQ(dec.value().num_vertices, m.num_vertices);
  ASSERT_EQ(dec.value().triangles.size(), m.triangles.size());
  for (uint32_t j = 0; j < m.num_faces(); ++j) {
    const uint32_t* got = &dec.value().triangles[3 * size_t{j}];
    const uint32_t* want = &m.triangles[3 * size_t{enc.face_order[j]}];
    const std::array<uint32_t, 3> mapped = {enc.vertex_order[got[0]], enc.vertex_order[got[1]],
                                            enc.vertex_order[got[2]]};
    ASSERT_TRUE(IsRotationOf(mapped, want))
        << "new face " << j << " is not input face " << enc.face_order[j];
  }
}

// Vertex order only: the input's vertex numbering, the same oriented triangles, and exactly
// the faces (order and rotation) of the unordered mode mapped back to input vertex indices,
// i.e. Draco's order.
void ExpectVertexOrderRoundTrip(const TestMesh& m) {
  const ConnectivityEncoding enc = EncodeOrDie(m, OrderMode::kVertices);
  const ConnectivityEncoding all = EncodeOrDie(m, OrderMode::kAll);
  const ConnectivityEncoding none = EncodeOrDie(m, OrderMode::kNone);
  EXPECT_TRUE(enc.vertex_order.empty());
  ASSERT_TRUE(IsPermutation(enc.face_order, m.num_faces()));
  EXPECT_EQ(enc.face_order, none.face_order);
  EXPECT_EQ(enc.bytes.face_permutation, 0u);
  EXPECT_EQ(enc.bytes.vertex_permutation, all.bytes.vertex_permutation);
  EXPECT_EQ(enc.bytes.draco + enc.bytes.vertex_permutation + enc.bytes.side_info,
            enc.payload.size());
  EXPECT_EQ(enc.bytes.draco, all.bytes.draco);
  // The ordered payload less its face stream (and the bytes of that stream's size varint).
  EXPECT_LE(enc.payload.size() + all.bytes.face_permutation, all.payload.size());
  EXPECT_GE(enc.payload.size() + all.bytes.face_permutation + 5, all.payload.size());
  Result<DecodedConnectivity> dec = DecodeCopy(enc.payload);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  EXPECT_EQ(dec.value().order, OrderMode::kVertices);
  EXPECT_EQ(dec.value().num_vertices, m.num_vertices);
  const std::vector<uint32_t>& got = dec.value().triangles;
  ASSERT_EQ(got.size(), m.triangles.size());
  EXPECT_EQ(OrientedFaceSet(got), OrientedFaceSet(m.triangles));
  for (uint32_t j = 0; j < m.num_faces(); ++j) {
    const std::array<uint32_t, 3> face = {got[3 * j], got[3 * j + 1], got[3 * j + 2]};
    ASSERT_TRUE(IsRotationOf(face, &m.triangles[3 * size_t{enc.face_order[j]}]))
        << "face " << j << " is not input face " << enc.face_order[j];
  }
  Result<DecodedConnectivity> unordered = DecodeCopy(none.payload);
  ASSERT_TRUE(unordered.ok());
  std::vector<uint32_t> draco_order;
  for (const uint32_t v : unordered.value().triangles) draco_order.push_back(none.vertex_order[v]);
  EXPECT_EQ(got, draco_order);
}

void ExpectRoundTripsInEveryMode(const TestMesh& m) {
  {
    SCOPED_TRACE("order kept");
    ExpectExactRoundTrip(m);
  }
  {
    SCOPED_TRACE("vertex order kept");
    ExpectVertexOrderRoundTrip(m);
  }
  {
    SCOPED_TRACE("order dropped");
    ExpectRelabelledRoundTrip(m);
  }
}

TEST(ConnectivityTest, RoundTripsGridExactly) { ExpectRoundTripsInEveryMode(testing::Grid(12, 9)); }

TEST(ConnectivityTest, RoundTripsTubeExactly) { ExpectRoundTripsInEveryMode(testing::Tube(9, 14)); }

TEST(ConnectivityTest, RoundTripsIcosphereExactly) {
  ExpectRoundTripsInEveryMode(testing::Icosphere(0));
  ExpectRoundTripsInEveryMode(testing::Icosphere(3));
}

TEST(ConnectivityTest, RoundTripsTwoComponentsExactly) {
  ExpectRoundTripsInEveryMode(testing::Concatenate(testing::Icosphere(2), testing::Grid(6, 5)));
}

TEST(ConnectivityTest, RoundTripsRandomVertexFaceAndCornerOrdersExactly) {
  std::mt19937 rng(2024);
  const TestMesh base = testing::Concatenate(testing::Icosphere(2), testing::Tube(6, 10));
  for (int trial = 0; trial < 4; ++trial) {
    TestMesh m = testing::ShuffleVertices(base, rng);
    m = testing::ShuffleFaces(m, rng);
    m = testing::RotateCorners(m, rng);
    ExpectRoundTripsInEveryMode(m);
  }
}

TEST(ConnectivityTest, RoundTripsSingleTriangleInAnyRotation) {
  for (const std::vector<uint32_t>& t :
       {std::vector<uint32_t>{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}, {0, 2, 1}}) {
    TestMesh m;
    m.num_vertices = 3;
    m.triangles = t;
    ExpectRoundTripsInEveryMode(m);
  }
}

// ---- Defects: whatever Draco alters or cannot represent must still come back exactly.

TEST(ConnectivityDefectTest, RoundTripsDuplicateFaces) {
  TestMesh m = testing::Icosphere(1);
  const std::vector<uint32_t> first(m.triangles.begin(), m.triangles.begin() + 3);
  m.triangles.insert(m.triangles.end(), first.begin(), first.end());         // exact copy
  m.triangles.insert(m.triangles.begin() + 30, first.begin(), first.end());  // another one
  m.triangles.insert(m.triangles.end(), {first[1], first[2], first[0]});     // rotated copy
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsReversedDuplicateFaces) {
  TestMesh m = testing::Grid(4, 4);
  m.triangles.insert(m.triangles.end(), {m.triangles[0], m.triangles[2], m.triangles[1]});
  m.triangles.insert(m.triangles.end(), {m.triangles[9], m.triangles[11], m.triangles[10]});
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsDegenerateFaces) {
  TestMesh m = testing::Grid(5, 3);
  m.triangles.insert(m.triangles.begin() + 6, {4, 4, 7});  // two equal corners
  m.triangles.insert(m.triangles.end(), {3, 3, 3});        // one vertex thrice
  m.triangles.insert(m.triangles.end(), {9, 2, 9});
  m.triangles.insert(m.triangles.end(), {0, 1, 1});
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsOnlyDegenerateFaces) {
  TestMesh m;
  m.num_vertices = 4;
  m.triangles = {0, 0, 1, 2, 3, 3, 1, 1, 1};
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsUnreferencedVertices) {
  // A grid whose vertices are spread among unused ones: 0, 2, 4, ... used, plus a tail.
  TestMesh m = testing::Grid(4, 4);
  for (uint32_t& v : m.triangles) v = 2 * v + 1;
  m.num_vertices = 2 * m.num_vertices + 7;
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsNoFacesAndNoVertices) {
  TestMesh points;
  points.num_vertices = 5;
  ExpectRoundTripsInEveryMode(points);
  ExpectRoundTripsInEveryMode(TestMesh());
}

TEST(ConnectivityDefectTest, RoundTripsNonManifoldEdges) {
  // Three and four triangles on one edge (fins), inside a larger mesh.
  TestMesh m = testing::Grid(3, 3);
  const uint32_t a = 5, b = 6, n = m.num_vertices;
  m.num_vertices += 3;
  m.triangles.insert(m.triangles.end(), {a, b, n, b, a, n + 1, a, b, n + 2});
  ExpectRoundTripsInEveryMode(m);
  TestMesh fins;
  fins.num_vertices = 6;
  fins.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4, 1, 0, 5};
  ExpectRoundTripsInEveryMode(fins);
}

TEST(ConnectivityDefectTest, RoundTripsNonManifoldVertices) {
  TestMesh bowtie;
  bowtie.num_vertices = 5;
  bowtie.triangles = {0, 1, 2, 0, 3, 4};
  ExpectRoundTripsInEveryMode(bowtie);
  TestMesh cones;  // two closed fans sharing their apex
  cones.num_vertices = 7;
  cones.triangles = {0, 1, 2, 0, 2, 3, 0, 3, 1, 0, 4, 5, 0, 5, 6, 0, 6, 4};
  ExpectRoundTripsInEveryMode(cones);
  // Two icospheres glued at one vertex.
  TestMesh glued = testing::Concatenate(testing::Icosphere(1), testing::Icosphere(1));
  const uint32_t half = glued.num_vertices / 2;
  for (size_t i = glued.triangles.size() / 2; i < glued.triangles.size(); ++i) {
    if (glued.triangles[i] == half) glued.triangles[i] = 0;
  }
  ExpectRoundTripsInEveryMode(glued);
}

TEST(ConnectivityDefectTest, RoundTripsInconsistentOrientation) {
  TestMesh m = testing::Grid(6, 6);
  std::mt19937 rng(5);
  for (size_t f = 0; f < m.triangles.size(); f += 3) {
    if (rng() % 3 == 0) std::swap(m.triangles[f + 1], m.triangles[f + 2]);
  }
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsMobiusStrip) {
  // A non-orientable strip: 2 x n vertices, the ends joined with a half twist.
  const uint32_t n = 9;
  TestMesh m;
  m.num_vertices = 2 * n;
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t a = i, b = i + n, c = (i + 1) % n, d = (i + 1) % n + n;
    if (i + 1 == n) std::swap(c, d);
    m.triangles.insert(m.triangles.end(), {a, c, b, b, c, d});
  }
  ExpectRoundTripsInEveryMode(m);
}

TEST(ConnectivityDefectTest, RoundTripsManyComponents) {
  TestMesh m;
  for (int i = 0; i < 40; ++i) {
    m = testing::Concatenate(m, i % 2 ? testing::Icosphere(0) : testing::Grid(1 + i % 3, 2));
  }
  std::mt19937 rng(77);
  ExpectRoundTripsInEveryMode(m);
  ExpectRoundTripsInEveryMode(testing::ShuffleFaces(testing::ShuffleVertices(m, rng), rng));
}

TEST(ConnectivityDefectTest, RoundTripsEveryDefectAtOnce) {
  std::mt19937 rng(31337);
  TestMesh m = testing::Concatenate(testing::Icosphere(2), testing::Grid(5, 4));
  m.num_vertices += 4;  // unreferenced
  const uint32_t v = m.num_vertices;
  m.num_vertices += 3;
  m.triangles.insert(m.triangles.end(), {0, 1, v, 1, 0, v + 1, 0, 1, v + 2});  // fins
  m.triangles.insert(m.triangles.end(), {m.triangles[3], m.triangles[4], m.triangles[5]});
  m.triangles.insert(m.triangles.end(), {7, 7, 8, 9, 9, 9});  // degenerate
  m.triangles.insert(m.triangles.end(), {0, 170, 171});       // touches two components at once
  m = testing::ShuffleFaces(testing::ShuffleVertices(m, rng), rng);
  ExpectRoundTripsInEveryMode(m);
}

// ---- API contract.

TEST(ConnectivityTest, EncodingIsDeterministic) {
  const TestMesh m = testing::Icosphere(2);
  EXPECT_EQ(EncodeOrDie(m).payload, EncodeOrDie(m).payload);
  for (const OrderMode mode : kAllModes) {
    EXPECT_EQ(EncodeOrDie(m, mode).payload, EncodeOrDie(m, mode).payload);
  }
}

TEST(ConnectivityTest, DroppingTheOrderMakesThePayloadSmaller) {
  std::mt19937 rng(3);
  const TestMesh m =
      testing::ShuffleFaces(testing::ShuffleVertices(testing::Icosphere(3), rng), rng);
  EXPECT_LT(EncodeOrDie(m, OrderMode::kNone).payload.size(),
            EncodeOrDie(m, OrderMode::kVertices).payload.size());
  EXPECT_LT(EncodeOrDie(m, OrderMode::kVertices).payload.size(),
            EncodeOrDie(m, OrderMode::kAll).payload.size());
}

TEST(ConnectivityTest, RejectsInvalidArguments) {
  EXPECT_EQ(EncodeConnectivity(3, {0, 1}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EncodeConnectivity(3, {0, 1, 3}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EncodeConnectivity(0, {0, 0, 0}).status().code(), StatusCode::kInvalidArgument);
  ConnectivityOptions unknown;
  unknown.keep_order = static_cast<OrderMode>(3);
  EXPECT_EQ(EncodeConnectivity(3, {0, 1, 2}, unknown).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(ConnectivityRobustnessTest, DracoFaceOrderFlagWithoutTheVertexOrderIsRejected) {
  std::vector<uint8_t> payload = EncodeOrDie(testing::Icosphere(1), OrderMode::kNone).payload;
  ASSERT_EQ(payload[0] & kFlagOrderPreserved, 0);
  payload[0] |= kFlagDracoFaceOrder;
  EXPECT_EQ(DecodeCopy(payload).status().code(), StatusCode::kCorruptData);
}

TEST(ConnectivityTest, RefusesPayloadsBeyondTheLimits) {
  const TestMesh m = testing::Grid(10, 10);
  const ConnectivityEncoding enc = EncodeOrDie(m);
  ConnectivityLimits limits;
  limits.max_vertices = m.num_vertices - 1;
  EXPECT_EQ(DecodeCopy(enc.payload, limits).status().code(), StatusCode::kLimitExceeded);
  limits = ConnectivityLimits();
  limits.max_faces = m.num_faces() - 1;
  EXPECT_EQ(DecodeCopy(enc.payload, limits).status().code(), StatusCode::kLimitExceeded);
  limits.max_faces = m.num_faces();
  EXPECT_TRUE(DecodeCopy(enc.payload, limits).ok());
}

// ---- Hostile input.

std::vector<TestMesh> RobustnessMeshes() {
  TestMesh defects = testing::Grid(3, 2);
  defects.num_vertices += 2;
  defects.triangles.insert(defects.triangles.end(), {0, 1, 5, 1, 0, 12, 2, 2, 3});
  defects.triangles.insert(defects.triangles.end(), {0, 1, 5});
  return {testing::Icosphere(1), defects};
}

TEST(ConnectivityRobustnessTest, EveryTruncationFails) {
  for (const TestMesh& m : RobustnessMeshes()) {
    for (const OrderMode keep_order : kAllModes) {
      SCOPED_TRACE(static_cast<int>(keep_order));
      const ConnectivityEncoding enc = EncodeOrDie(m, keep_order);
      for (size_t n = 0; n < enc.payload.size(); ++n) {
        const std::vector<uint8_t> prefix(enc.payload.begin(), enc.payload.begin() + n);
        const Result<DecodedConnectivity> dec =
            DecodeConnectivity(prefix.data(), prefix.size(), {});
        ASSERT_FALSE(dec.ok()) << n << "-byte prefix of " << enc.payload.size() << " decoded";
        ASSERT_EQ(dec.status().code(), StatusCode::kTruncated)
            << n << ": " << dec.status().ToString();
      }
    }
  }
}

TEST(ConnectivityRobustnessTest, TrailingBytesAreRejected) {
  for (const TestMesh& m : RobustnessMeshes()) {
    std::vector<uint8_t> padded = EncodeOrDie(m).payload;
    padded.push_back(0);
    EXPECT_EQ(DecodeCopy(padded).status().code(), StatusCode::kCorruptData);
  }
}

// Every single-bit flip decodes to an error or to some mesh within the limits; never a crash
// or an out-of-bounds access (the test is meant for ASan/UBSan builds too).
TEST(ConnectivityRobustnessTest, BitFlipsNeverCrash) {
  ConnectivityLimits limits;
  limits.max_vertices = 1000;
  limits.max_faces = 1000;
  for (const TestMesh& m : RobustnessMeshes()) {
    for (const OrderMode keep_order : kAllModes) {
      SCOPED_TRACE(static_cast<int>(keep_order));
      const ConnectivityEncoding enc = EncodeOrDie(m, keep_order);
      size_t accepted = 0;
      for (size_t bit = 0; bit < enc.payload.size() * 8; ++bit) {
        std::vector<uint8_t> flipped = enc.payload;
        flipped[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
        const Result<DecodedConnectivity> dec = DecodeCopy(flipped, limits);
        if (!dec.ok()) continue;
        ++accepted;
        for (const uint32_t v : dec.value().triangles) ASSERT_LT(v, dec.value().num_vertices);
      }
      // Most flips must be caught by the payload's own consistency checks.
      EXPECT_LT(accepted, enc.payload.size() * 8 / 4);
    }
  }
}

TEST(ConnectivityRobustnessTest, RandomGarbageNeverCrashes) {
  std::mt19937 rng(99);
  std::vector<std::vector<uint8_t>> valid;
  for (const OrderMode mode : kAllModes)
    valid.push_back(EncodeOrDie(testing::Icosphere(2), mode).payload);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> bytes = valid[trial % valid.size()];
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) bytes[rng() % bytes.size()] = static_cast<uint8_t>(rng());
    if (trial % 3 == 0) bytes.resize(rng() % bytes.size());
    const Result<DecodedConnectivity> dec = DecodeCopy(bytes);
    if (dec.ok()) {
      for (const uint32_t v : dec.value().triangles) ASSERT_LT(v, dec.value().num_vertices);
    }
  }
}

// ---- The shared sequences: every frame-0 mesh round-trips in every order mode.

class ConnectivityDatasetTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ConnectivityDatasetTest, RoundTripsFrameZeroExactly) {
  const std::string sequence = GetParam();
  const auto dir = ddc::testing::UnpackedSequenceDir(sequence);
  if (!dir) GTEST_SKIP() << ddc::testing::MissingSequenceMessage(sequence);
  const std::string file = testing::FirstFrameFile(*dir);
  ASSERT_FALSE(file.empty()) << "no frame in " << *dir;
  const auto mesh = testing::ReadObjConnectivity(file);
  ASSERT_TRUE(mesh.has_value()) << "cannot read " << file;
  ASSERT_GT(mesh->num_faces(), 0u);
  ExpectRoundTripsInEveryMode(*mesh);
}

INSTANTIATE_TEST_SUITE_P(SharedSequences, ConnectivityDatasetTest,
                         ::testing::Values("chickenCrossing", "pcow", "pdance", "samba",
                                           "horse-gallop"));

}  // namespace
}  // namespace ddc::connectivity
