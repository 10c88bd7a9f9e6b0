// SPDX-License-Identifier: Apache-2.0
#include "mesh/topology_report.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace ddc::mesh {
namespace {

// Union-find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(uint32_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  uint32_t Find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void Union(uint32_t a, uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<uint32_t> parent_;
  std::vector<uint32_t> size_;
};

}  // namespace

void AnalyzeTopology(uint32_t num_vertices, const uint32_t* triangles, size_t num_triangles,
                     const float* positions, MeshReport* report) {
  report->num_vertices = num_vertices;
  report->num_triangles = num_triangles;

  DisjointSets sets(num_vertices);
  std::vector<bool> referenced(num_vertices, false);
  std::vector<uint64_t>
      edges;  // (min << 32) | max, one per triangle side between distinct vertices
  edges.reserve(num_triangles * 3);
  uint64_t degenerate = 0;
  for (size_t t = 0; t < num_triangles; ++t) {
    const uint32_t* tri = triangles + 3 * t;
    for (int k = 0; k < 3; ++k) {
      referenced[tri[k]] = true;
      const uint32_t a = tri[k];
      const uint32_t b = tri[(k + 1) % 3];
      sets.Union(a, b);
      if (a != b) edges.push_back((uint64_t{std::min(a, b)} << 32) | std::max(a, b));
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++degenerate;
      continue;
    }
    // Zero area: the cross product of two sides, in double, is exactly zero.
    const float* p0 = positions + 3 * size_t{tri[0]};
    const float* p1 = positions + 3 * size_t{tri[1]};
    const float* p2 = positions + 3 * size_t{tri[2]};
    const double u[3] = {double{p1[0]} - p0[0], double{p1[1]} - p0[1], double{p1[2]} - p0[2]};
    const double v[3] = {double{p2[0]} - p0[0], double{p2[1]} - p0[1], double{p2[2]} - p0[2]};
    const double cx = u[1] * v[2] - u[2] * v[1];
    const double cy = u[2] * v[0] - u[0] * v[2];
    const double cz = u[0] * v[1] - u[1] * v[0];
    if (cx == 0.0 && cy == 0.0 && cz == 0.0) ++degenerate;
  }
  report->num_degenerate_triangles = degenerate;

  uint32_t components = 0;
  uint32_t unreferenced = 0;
  for (uint32_t v = 0; v < num_vertices; ++v) {
    if (!referenced[v]) {
      ++unreferenced;
    } else if (sets.Find(v) == v) {
      ++components;
    }
  }
  report->num_components = components;
  report->num_unreferenced_vertices = unreferenced;

  std::sort(edges.begin(), edges.end());
  uint64_t num_edges = 0;
  uint64_t boundary = 0;
  uint64_t non_manifold = 0;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    ++num_edges;
    if (j - i == 1) ++boundary;
    if (j - i > 2) ++non_manifold;
    i = j;
  }
  report->num_edges = num_edges;
  report->num_boundary_edges = boundary;
  report->num_non_manifold_edges = non_manifold;
}

}  // namespace ddc::mesh
