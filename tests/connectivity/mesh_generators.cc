// SPDX-License-Identifier: Apache-2.0
#include "tests/connectivity/mesh_generators.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <utility>

#include "tests/support/test_meshes.h"

namespace ddc::connectivity::testing {

namespace {

TestMesh ConnectivityOf(const TriangleMesh& mesh) {
  TestMesh m;
  m.num_vertices = mesh.num_vertices;
  m.triangles = mesh.triangles;
  return m;
}

}  // namespace

TestMesh Grid(uint32_t w, uint32_t h) {
  return ConnectivityOf(ddc::testing::Grid(w, h, ddc::testing::GridDiagonal::kRising));
}

TestMesh Tube(uint32_t rings, uint32_t segments) {
  TestMesh m;
  m.num_vertices = rings * segments;
  for (uint32_t r = 0; r + 1 < rings; ++r) {
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = r * segments + s, b = r * segments + (s + 1) % segments;
      const uint32_t c = a + segments, d = b + segments;
      m.triangles.insert(m.triangles.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

TestMesh Icosphere(int levels) { return ConnectivityOf(ddc::testing::Icosphere(levels)); }

TestMesh Concatenate(const TestMesh& a, const TestMesh& b) {
  TestMesh m = a;
  m.num_vertices = a.num_vertices + b.num_vertices;
  for (const uint32_t v : b.triangles) m.triangles.push_back(v + a.num_vertices);
  return m;
}

TestMesh ShuffleVertices(const TestMesh& m, std::mt19937& rng) {
  std::vector<uint32_t> label(m.num_vertices);
  std::iota(label.begin(), label.end(), 0u);
  std::shuffle(label.begin(), label.end(), rng);
  TestMesh out = m;
  for (uint32_t& v : out.triangles) v = label[v];
  return out;
}

TestMesh ShuffleFaces(const TestMesh& m, std::mt19937& rng) {
  std::vector<uint32_t> order(m.num_faces());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  TestMesh out = m;
  for (size_t i = 0; i < order.size(); ++i) {
    for (int k = 0; k < 3; ++k) out.triangles[3 * i + k] = m.triangles[3 * size_t{order[i]} + k];
  }
  return out;
}

TestMesh RotateCorners(const TestMesh& m, std::mt19937& rng) {
  TestMesh out = m;
  for (size_t f = 0; f < out.triangles.size(); f += 3) {
    std::rotate(out.triangles.begin() + f, out.triangles.begin() + f + rng() % 3,
                out.triangles.begin() + f + 3);
  }
  return out;
}

std::optional<TestMesh> ReadObjConnectivity(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  TestMesh m;
  std::vector<long> polygon;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) {
      ++m.num_vertices;
    } else if (line.size() > 1 && line[0] == 'f' && (line[1] == ' ' || line[1] == '\t')) {
      std::istringstream fields(line.substr(2));
      std::string token;
      polygon.clear();
      while (fields >> token) polygon.push_back(std::strtol(token.c_str(), nullptr, 10));
      if (polygon.size() < 3) return std::nullopt;
      for (long& index : polygon) {
        if (index < 0) index += static_cast<long>(m.num_vertices) + 1;  // relative index
        if (index < 1 || index > static_cast<long>(m.num_vertices)) return std::nullopt;
      }
      for (size_t k = 1; k + 1 < polygon.size(); ++k) {
        m.triangles.push_back(static_cast<uint32_t>(polygon[0] - 1));
        m.triangles.push_back(static_cast<uint32_t>(polygon[k] - 1));
        m.triangles.push_back(static_cast<uint32_t>(polygon[k + 1] - 1));
      }
    }
  }
  return m;
}

std::string FirstFrameFile(const std::string& sequence_dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<long, std::string>> frames;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sequence_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".obj") continue;
    const size_t digit = name.find_first_of("0123456789");
    if (digit == std::string::npos) continue;
    frames.emplace_back(std::strtol(name.c_str() + digit, nullptr, 10), entry.path().string());
  }
  if (frames.empty()) return "";
  return std::min_element(frames.begin(), frames.end())->second;
}

}  // namespace ddc::connectivity::testing
