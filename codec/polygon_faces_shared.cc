// SPDX-License-Identifier: Apache-2.0
#include "codec/polygon_faces_shared.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace ddc::codec {
namespace {

uint32_t FindRoot(std::vector<uint32_t>* parent, uint32_t x) {
  while ((*parent)[x] != x) {
    (*parent)[x] = (*parent)[(*parent)[x]];
    x = (*parent)[x];
  }
  return x;
}

bool Contains(const uint32_t* triangle, uint32_t v) {
  return triangle[0] == v || triangle[1] == v || triangle[2] == v;
}

// One group's fan: fills slot_triangle / slot_rotation (slot i - 1 holds the triangle
// (apex, c_i, c_(i+1))) and the corners, or returns false when the group is not a fan polygon.
struct Fan {
  std::vector<uint32_t> slot_triangle;
  std::vector<uint8_t> slot_rotation;
};

bool BuildFan(const std::vector<uint32_t>& triangles, const CodedEdges& edges,
              const std::vector<uint8_t>& flags, const std::vector<uint32_t>& group, Fan* fan) {
  const size_t k = group.size();
  const uint32_t* first = &triangles[3 * size_t{group[0]}];
  uint32_t apex = 0;
  bool found = false;
  for (int c = 0; c < 3 && !found; ++c) {
    found = std::all_of(group.begin(), group.end(),
                        [&](uint32_t t) { return Contains(&triangles[3 * size_t{t}], first[c]); });
    if (found) apex = first[c];
  }
  if (!found) return false;
  // The unflagged corner edges: the boundary, as (from, to).
  std::vector<std::pair<uint32_t, uint32_t>> boundary;
  for (const uint32_t t : group) {
    for (uint32_t e = 0; e < 3; ++e) {
      const uint32_t corner_edge = 3 * t + e;
      const uint32_t coded = edges.coded_edge_of[corner_edge];
      if (coded != CodedEdges::kNotCoded && flags[coded] != 0) continue;
      boundary.emplace_back(CornerEdgeFrom(triangles, corner_edge),
                            CornerEdgeTo(triangles, corner_edge));
    }
  }
  const size_t n = k + 2;
  if (boundary.size() != n) return false;
  std::sort(boundary.begin(), boundary.end());
  for (size_t i = 1; i < n; ++i) {
    if (boundary[i].first == boundary[i - 1].first) return false;  // two ways on
  }
  auto next_of = [&](uint32_t v, uint32_t* next) {
    const auto it = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(v, 0u));
    if (it == boundary.end() || it->first != v) return false;
    *next = it->second;
    return true;
  };
  // The cycle from the apex; its positions, sorted by vertex for lookup.
  std::vector<std::pair<uint32_t, uint32_t>> position;  // (vertex, index in the cycle)
  position.reserve(n);
  uint32_t v = apex;
  for (size_t i = 0; i < n; ++i) {
    position.emplace_back(v, static_cast<uint32_t>(i));
    if (!next_of(v, &v)) return false;
  }
  if (v != apex) return false;
  std::sort(position.begin(), position.end());
  for (size_t i = 1; i < n; ++i) {
    if (position[i].first == position[i - 1].first) return false;  // not simple
  }
  auto index_of = [&](uint32_t vertex) {
    const auto it = std::lower_bound(position.begin(), position.end(), std::make_pair(vertex, 0u));
    return it->second;  // every triangle vertex is on the cycle: checked by the boundary count
  };
  fan->slot_triangle.assign(k, ~0u);
  fan->slot_rotation.assign(k, 0);
  for (const uint32_t t : group) {
    const uint32_t* tri = &triangles[3 * size_t{t}];
    const uint8_t r = tri[0] == apex ? 0 : tri[1] == apex ? 1 : 2;
    const uint32_t x = tri[(r + 1) % 3];
    const uint32_t y = tri[(r + 2) % 3];
    const auto px = std::lower_bound(position.begin(), position.end(), std::make_pair(x, 0u));
    const auto py = std::lower_bound(position.begin(), position.end(), std::make_pair(y, 0u));
    if (px == position.end() || px->first != x || py == position.end() || py->first != y) {
      return false;
    }
    const uint32_t slot = index_of(x);
    if (slot == 0 || index_of(y) != slot + 1 || slot > k || fan->slot_triangle[slot - 1] != ~0u) {
      return false;
    }
    fan->slot_triangle[slot - 1] = t;
    fan->slot_rotation[slot - 1] = r;
  }
  return true;
}

}  // namespace

CodedEdges FindCodedEdges(const std::vector<uint32_t>& triangles) {
  const auto num_corner_edges = static_cast<uint32_t>(triangles.size());
  // (undirected key, corner edge), sorted: equal keys are adjacent, in corner-edge order.
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  keyed.reserve(num_corner_edges);
  for (uint32_t i = 0; i < num_corner_edges; ++i) {
    const uint32_t a = CornerEdgeFrom(triangles, i);
    const uint32_t b = CornerEdgeTo(triangles, i);
    if (a == b) continue;  // a degenerate triangle's collapsed side is never coded
    keyed.emplace_back(EdgeKey(a, b), i);
  }
  std::sort(keyed.begin(), keyed.end());
  CodedEdges edges;
  edges.coded_edge_of.assign(num_corner_edges, CodedEdges::kNotCoded);
  std::vector<std::pair<uint32_t, uint32_t>> pairs;  // (first, second) corner edges
  for (size_t i = 0; i < keyed.size();) {
    size_t j = i + 1;
    while (j < keyed.size() && keyed[j].first == keyed[i].first) ++j;
    if (j - i == 2) {
      const uint32_t p = keyed[i].second;
      const uint32_t q = keyed[i + 1].second;
      if (CornerEdgeFrom(triangles, p) == CornerEdgeTo(triangles, q)) pairs.emplace_back(p, q);
    }
    i = j;
  }
  std::sort(pairs.begin(), pairs.end());
  edges.first.reserve(pairs.size());
  edges.second.reserve(pairs.size());
  for (const auto& [p, q] : pairs) {
    const auto index = static_cast<uint32_t>(edges.first.size());
    edges.coded_edge_of[p] = index;
    edges.coded_edge_of[q] = index;
    edges.first.push_back(p);
    edges.second.push_back(q);
  }
  return edges;
}

PolygonFaces LoneTriangleFaces(const std::vector<uint32_t>& triangles) {
  const auto num_triangles = static_cast<uint32_t>(triangles.size() / 3);
  PolygonFaces faces;
  faces.sizes.assign(num_triangles, 3);
  faces.triangles = triangles;
  faces.source.resize(num_triangles);
  std::iota(faces.source.begin(), faces.source.end(), 0u);
  faces.rotation.assign(num_triangles, 0);
  faces.face_of_triangle = faces.source;
  return faces;
}

PolygonFaces BuildPolygonFaces(const std::vector<uint32_t>& triangles, const CodedEdges& edges,
                               const std::vector<uint8_t>& flags) {
  const auto num_triangles = static_cast<uint32_t>(triangles.size() / 3);
  std::vector<uint32_t> parent(num_triangles);
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t i = 0; i < edges.first.size(); ++i) {
    if (flags[i] == 0) continue;
    const uint32_t a = FindRoot(&parent, edges.first[i] / 3);
    const uint32_t b = FindRoot(&parent, edges.second[i] / 3);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  // Groups numbered by their first triangle; members in increasing order (counting sort).
  std::vector<uint32_t> group_of(num_triangles);
  std::vector<uint32_t> group_id(num_triangles, ~0u);
  uint32_t num_groups = 0;
  for (uint32_t t = 0; t < num_triangles; ++t) {
    const uint32_t root = FindRoot(&parent, t);
    if (group_id[root] == ~0u) group_id[root] = num_groups++;
    group_of[t] = group_id[root];
  }
  std::vector<uint32_t> group_start(num_groups + 1, 0);
  for (uint32_t t = 0; t < num_triangles; ++t) ++group_start[group_of[t] + 1];
  for (uint32_t g = 0; g < num_groups; ++g) group_start[g + 1] += group_start[g];
  std::vector<uint32_t> members(num_triangles);
  {
    std::vector<uint32_t> fill(group_start.begin(), group_start.end() - 1);
    for (uint32_t t = 0; t < num_triangles; ++t) members[fill[group_of[t]]++] = t;
  }

  PolygonFaces faces;
  faces.triangles.reserve(triangles.size());
  faces.source.reserve(num_triangles);
  faces.rotation.reserve(num_triangles);
  faces.face_of_triangle.assign(num_triangles, 0);
  auto emit = [&](uint32_t t, uint8_t r) {
    for (uint32_t c = 0; c < 3; ++c)
      faces.triangles.push_back(triangles[3 * size_t{t} + (c + r) % 3]);
    faces.source.push_back(t);
    faces.rotation.push_back(r);
  };
  auto emit_lone = [&](uint32_t t) {
    faces.face_of_triangle[t] = static_cast<uint32_t>(faces.sizes.size());
    faces.sizes.push_back(3);
    emit(t, 0);
  };
  Fan fan;
  std::vector<uint32_t> group;
  for (uint32_t g = 0; g < num_groups; ++g) {
    group.assign(members.begin() + group_start[g], members.begin() + group_start[g + 1]);
    if (group.size() == 1) {
      emit_lone(group[0]);
      continue;
    }
    if (!BuildFan(triangles, edges, flags, group, &fan)) {
      for (const uint32_t t : group) emit_lone(t);
      faces.invalid_groups.push_back(group);
      continue;
    }
    const auto face = static_cast<uint32_t>(faces.sizes.size());
    faces.sizes.push_back(static_cast<uint32_t>(group.size() + 2));
    faces.has_polygons = true;
    for (size_t s = 0; s < group.size(); ++s) {
      faces.face_of_triangle[fan.slot_triangle[s]] = face;
      emit(fan.slot_triangle[s], fan.slot_rotation[s]);
    }
  }
  return faces;
}

}  // namespace ddc::codec
