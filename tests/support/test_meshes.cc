// SPDX-License-Identifier: Apache-2.0
#include "tests/support/test_meshes.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace ddc::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The icosahedron: 12 vertices (x, y, z) on a sphere of radius sqrt(1 + phi^2), 20 faces
// outward. phi is computed, not a literal, so that the positions stay bit-identical to what
// the tests were written against.
const std::vector<std::array<double, 3>>& IcosahedronVertices() {
  static const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  static const std::vector<std::array<double, 3>> v = {
      {-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
      {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  return v;
}
const std::vector<std::array<uint32_t, 3>>& IcosahedronFaces() {
  static const std::vector<std::array<uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return f;
}

}  // namespace

TriangleMesh Grid(uint32_t cells_x, uint32_t cells_y, GridDiagonal diagonal, double width,
                  double height) {
  TriangleMesh mesh;
  mesh.num_vertices = (cells_x + 1) * (cells_y + 1);
  for (uint32_t y = 0; y <= cells_y; ++y) {
    for (uint32_t x = 0; x <= cells_x; ++x) {
      mesh.positions.insert(mesh.positions.end(), {width * x / cells_x, height * y / cells_y, 0.0});
    }
  }
  for (uint32_t y = 0; y < cells_y; ++y) {
    for (uint32_t x = 0; x < cells_x; ++x) {
      const uint32_t a = y * (cells_x + 1) + x, b = a + 1, c = a + cells_x + 1, d = c + 1;
      const bool rising = diagonal == GridDiagonal::kRising ||
                          (diagonal == GridDiagonal::kAlternating && (x + y) % 2 == 0);
      if (rising) {
        mesh.triangles.insert(mesh.triangles.end(), {a, b, d, a, d, c});
      } else {
        mesh.triangles.insert(mesh.triangles.end(), {a, b, c, b, d, c});
      }
    }
  }
  return mesh;
}

TriangleMesh Icosphere(int levels) {
  std::vector<Eigen::Vector3d> v;
  for (const auto& p : IcosahedronVertices()) v.emplace_back(p[0], p[1], p[2]);
  std::vector<std::array<uint32_t, 3>> f = IcosahedronFaces();
  for (auto& p : v) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const uint32_t id = static_cast<uint32_t>(v.size() - 1);
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& [a, b, c] : f) {
      const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  mesh.num_vertices = static_cast<uint32_t>(v.size());
  for (const auto& p : v) mesh.positions.insert(mesh.positions.end(), {p.x(), p.y(), p.z()});
  for (const auto& tri : f) mesh.triangles.insert(mesh.triangles.end(), tri.begin(), tri.end());
  return mesh;
}

TriangleMesh GeodesicSphere(uint32_t frequency, double radius) {
  const std::vector<std::array<double, 3>>& base = IcosahedronVertices();
  TriangleMesh mesh;
  std::map<std::array<int64_t, 3>, uint32_t> index;  // deduplicate shared edge points
  auto vertex = [&](const std::array<double, 3>& q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    const std::array<int64_t, 3> key = {std::llround(q[0] / n * 1e9), std::llround(q[1] / n * 1e9),
                                        std::llround(q[2] / n * 1e9)};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const uint32_t id = mesh.num_vertices++;
    for (int k = 0; k < 3; ++k) mesh.positions.push_back(radius * q[k] / n);
    index.emplace(key, id);
    return id;
  };
  const uint32_t f = frequency;
  for (const auto& face : IcosahedronFaces()) {
    const auto& a = base[face[0]];
    const auto& b = base[face[1]];
    const auto& c = base[face[2]];
    auto point = [&](uint32_t i, uint32_t j) {  // a + i/f (b - a) + j/f (c - a)
      std::array<double, 3> q;
      for (int k = 0; k < 3; ++k) q[k] = a[k] + (b[k] - a[k]) * i / f + (c[k] - a[k]) * j / f;
      return vertex(q);
    };
    for (uint32_t i = 0; i < f; ++i) {
      for (uint32_t j = 0; i + j < f; ++j) {
        const uint32_t v0 = point(i, j), v1 = point(i + 1, j), v2 = point(i, j + 1);
        mesh.triangles.insert(mesh.triangles.end(), {v0, v1, v2});
        if (i + j + 1 < f) {
          const uint32_t v3 = point(i + 1, j + 1);
          mesh.triangles.insert(mesh.triangles.end(), {v1, v3, v2});
        }
      }
    }
  }
  return mesh;
}

namespace {

void AddRipple(uint32_t cols, uint32_t rows, uint32_t seed, AnimatedMesh* a) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(-0.05f, 0.05f);
  for (uint32_t f = 0; f < a->num_frames; ++f) {
    for (uint32_t r = 0; r < rows; ++r) {
      for (uint32_t c = 0; c < cols; ++c) {
        const float phase = 0.3f * static_cast<float>(f);
        a->positions.push_back(static_cast<float>(c) + noise(rng));
        a->positions.push_back(static_cast<float>(r) + noise(rng));
        a->positions.push_back(std::sin(0.5f * static_cast<float>(c) + phase) + noise(rng));
      }
    }
  }
}

void AddTwisting(uint32_t cols, uint32_t rows, uint32_t seed, AnimatedMesh* a) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  std::vector<double> rest(size_t{a->num_vertices} * 2);
  std::vector<double> frequency(a->num_vertices), phase(a->num_vertices);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (uint32_t v = 0; v < a->num_vertices; ++v) {
    rest[2 * v] = double(v % cols) / (cols - 1) - 0.5 + jitter(rng);
    rest[2 * v + 1] = double(v / cols) / (rows - 1) - 0.5 + jitter(rng);
    frequency[v] = 1.0 + 3.0 * unit(rng);  // per-vertex detail: a slowly decaying spectrum
    phase[v] = 2.0 * kPi * unit(rng);
  }
  const uint32_t frames = a->num_frames;
  a->positions.resize(size_t{frames} * a->num_vertices * 3);
  for (uint32_t f = 0; f < frames; ++f) {
    const double t = double(f) / frames;
    const double angle = 0.8 * std::sin(2.0 * kPi * t);
    for (uint32_t v = 0; v < a->num_vertices; ++v) {
      const double x = rest[2 * v], y = rest[2 * v + 1];
      const double z = 0.2 * std::sin(6.0 * x + 4.0 * kPi * t) * std::cos(3.0 * y - 2.0 * kPi * t) +
                       0.05 * std::sin(17.0 * x * y + 6.0 * kPi * t) +
                       0.004 * std::sin(2.0 * kPi * frequency[v] * t + phase[v]);
      const double twist = angle * (y + 0.5);
      float* p = a->frame(f) + size_t{v} * 3;
      p[0] = float(std::cos(twist) * x - std::sin(twist) * z + 0.3 * t);
      p[1] = float(y);
      p[2] = float(std::sin(twist) * x + std::cos(twist) * z);
    }
  }
}

}  // namespace

AnimatedMesh WavingGrid(GridWave wave, uint32_t cols, uint32_t rows, uint32_t frames,
                        uint32_t seed) {
  AnimatedMesh a;
  a.num_vertices = cols * rows;
  a.num_frames = frames;
  a.triangles = Grid(cols - 1, rows - 1, GridDiagonal::kFalling).triangles;
  if (wave == GridWave::kRipple) {
    AddRipple(cols, rows, seed, &a);
  } else {
    AddTwisting(cols, rows, seed, &a);
  }
  return a;
}

}  // namespace ddc::testing
