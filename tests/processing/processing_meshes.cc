// SPDX-License-Identifier: Apache-2.0
#include "tests/processing/processing_meshes.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace ddc::processing::testing {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TriangleMesh PolarDisk(uint32_t rings, uint32_t sectors) {
  TriangleMesh mesh;
  mesh.num_vertices = 1 + rings * sectors;
  mesh.positions = {0.0, 0.0, 0.0};
  for (uint32_t k = 1; k <= rings; ++k) {
    const double offset = (k % 2) * 0.5;
    for (uint32_t s = 0; s < sectors; ++s) {
      const double angle = 2.0 * kPi * (s + offset) / sectors;
      const double r = static_cast<double>(k) / rings;
      mesh.positions.insert(mesh.positions.end(), {r * std::cos(angle), r * std::sin(angle), 0.0});
    }
  }
  auto ring = [&](uint32_t k, uint32_t s) { return 1 + (k - 1) * sectors + s % sectors; };
  for (uint32_t s = 0; s < sectors; ++s) {
    mesh.triangles.insert(mesh.triangles.end(), {0, ring(1, s), ring(1, s + 1)});
  }
  for (uint32_t k = 1; k < rings; ++k) {
    // Ring k+1 is turned by half a sector relative to ring k (one way or the other).
    const bool outer_ahead = (k + 1) % 2 == 1;
    for (uint32_t s = 0; s < sectors; ++s) {
      const uint32_t a = ring(k, s), b = ring(k, s + 1);
      const uint32_t c = ring(k + 1, s), d = ring(k + 1, s + 1);
      if (outer_ahead) {  // outer s sits between inner s and s+1
        mesh.triangles.insert(mesh.triangles.end(), {a, c, b, b, c, d});
      } else {  // outer s+1 sits between inner s and s+1
        mesh.triangles.insert(mesh.triangles.end(), {a, d, b, a, c, d});
      }
    }
  }
  return mesh;
}

void AddBumps(TriangleMesh* mesh, double amplitude) {
  for (uint32_t v = 0; v < mesh->num_vertices; ++v) {
    const double x = mesh->positions[3 * v], y = mesh->positions[3 * v + 1];
    mesh->positions[3 * v + 2] +=
        amplitude * (std::sin(3.0 * x) * std::cos(2.0 * y) + 0.5 * std::cos(1.3 * x + 0.7 * y));
  }
}

void AddNoise(TriangleMesh* mesh, double amplitude, uint32_t seed, bool z_only) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (uint32_t v = 0; v < mesh->num_vertices; ++v) {
    for (int k = z_only ? 2 : 0; k < 3; ++k) mesh->positions[3 * v + k] += u(rng);
  }
}

TriangleMesh Submesh(const TriangleMesh& mesh, const std::vector<bool>& keep) {
  std::vector<uint32_t> id(mesh.num_vertices, UINT32_MAX);
  TriangleMesh out;
  for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
    const uint32_t a = mesh.triangles[t], b = mesh.triangles[t + 1], c = mesh.triangles[t + 2];
    if (!keep[a] || !keep[b] || !keep[c]) continue;
    for (uint32_t v : {a, b, c}) {
      if (id[v] == UINT32_MAX) {
        id[v] = out.num_vertices++;
        for (int k = 0; k < 3; ++k) out.positions.push_back(mesh.positions[3 * v + k]);
      }
      out.triangles.push_back(id[v]);
    }
  }
  return out;
}

TriangleMesh Flipped(TriangleMesh mesh) {
  for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
    std::swap(mesh.triangles[t + 1], mesh.triangles[t + 2]);
  }
  return mesh;
}

double Volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  const auto& p = mesh.positions;
  for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
    const double* a = &p[3 * mesh.triangles[t]];
    const double* b = &p[3 * mesh.triangles[t + 1]];
    const double* c = &p[3 * mesh.triangles[t + 2]];
    volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return volume / 6.0;
}

double MaxDifference(const TriangleMesh& a, const TriangleMesh& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.positions.size() && i < b.positions.size(); ++i) {
    d = std::max(d, std::abs(a.positions[i] - b.positions[i]));
  }
  return d;
}

double HeightVariance(const TriangleMesh& mesh) {
  double sum = 0.0, sum2 = 0.0;
  for (uint32_t v = 0; v < mesh.num_vertices; ++v) {
    const double z = mesh.positions[3 * v + 2];
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / mesh.num_vertices;
  return sum2 / mesh.num_vertices - mean * mean;
}

}  // namespace ddc::processing::testing
