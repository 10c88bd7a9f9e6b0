// SPDX-License-Identifier: Apache-2.0
#include "codec/anchor_selection_encoder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "codec/point_grid_encoder.h"

namespace ddc::codec {
namespace {

// The one expression every distance of the selection is computed with: the farthest point
// depends on exact comparisons of these doubles, so they must not vary with the code path.
double SquaredDistance(const Eigen::MatrixXd& positions, uint32_t v, uint32_t w) {
  return (positions.row(v) - positions.row(w)).squaredNorm();
}

// A vertex and its distance to the anchors when it was pushed: an upper bound of the current
// one, since distances only fall.
struct Candidate {
  double distance;
  uint32_t vertex;
};

// Heap order: the farthest on top, the lowest index first among equal distances (the tie rule
// of a first-index argmax). A function object, so that the heap operations inline it.
struct Nearer {
  bool operator()(const Candidate& a, const Candidate& b) const {
    return a.distance < b.distance || (a.distance == b.distance && a.vertex > b.vertex);
  }
};

// One anchor per component: the vertex nearest the component's centroid.
std::vector<uint32_t> ComponentAnchors(const Eigen::MatrixXd& positions,
                                       const std::vector<uint32_t>& component_of_vertex,
                                       uint32_t num_components) {
  const auto num_vertices = static_cast<uint32_t>(positions.rows());
  Eigen::MatrixXd centroid = Eigen::MatrixXd::Zero(num_components, 3);
  std::vector<uint32_t> count(num_components, 0);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    centroid.row(component_of_vertex[v]) += positions.row(v);
    ++count[component_of_vertex[v]];
  }
  std::vector<uint32_t> nearest(num_components, num_vertices);
  std::vector<double> nearest_distance(num_components, std::numeric_limits<double>::infinity());
  for (uint32_t v = 0; v < num_vertices; ++v) {
    const uint32_t c = component_of_vertex[v];
    const double d = (positions.row(v) - centroid.row(c) / count[c]).squaredNorm();
    if (d < nearest_distance[c]) {
      nearest_distance[c] = d;
      nearest[c] = v;
    }
  }
  std::vector<uint32_t> anchors;
  for (uint32_t c = 0; c < num_components; ++c) {
    if (nearest[c] < num_vertices) anchors.push_back(nearest[c]);
  }
  return anchors;
}

// Farthest-point sampling state: each vertex's squared distance to the nearest anchor (-1 once
// it is an anchor chosen by the sampling) and a max-heap of one candidate per vertex whose
// distance bounds the vertex's from above. A relaxation leaves the heap alone; a top whose
// distance fell since is re-inserted at its current one. Once the top is current no vertex
// can be farther (every entry bounds its vertex), and equal distances order by index.
class FarthestPointSampler {
 public:
  FarthestPointSampler(const Eigen::MatrixXd& positions, const std::vector<uint32_t>& anchors)
      : positions_(positions),
        grid_(positions),
        distance_(static_cast<size_t>(positions.rows()), std::numeric_limits<double>::infinity()),
        is_anchor_(distance_.size(), 0) {
    // Every vertex against every component anchor: these come first and have no radius yet.
    for (const uint32_t a : anchors) {
      is_anchor_[a] = 1;
      for (uint32_t v = 0; v < distance_.size(); ++v) {
        distance_[v] = std::min(distance_[v], SquaredDistance(positions_, v, a));
      }
    }
    heap_.reserve(distance_.size());
    for (uint32_t v = 0; v < distance_.size(); ++v) heap_.push_back({distance_[v], v});
    std::make_heap(heap_.begin(), heap_.end(), Nearer());
  }

  // The next anchor: the vertex farthest from all anchors (lowest index on ties); once every
  // vertex left coincides with an anchor, the lowest index not yet taken.
  uint32_t Next() {
    while (heap_.front().distance != distance_[heap_.front().vertex]) RefreshTop();
    if (heap_.front().distance <= 0.0) return NextCoincident();
    const Candidate farthest = heap_.front();
    PopTop();
    is_anchor_[farthest.vertex] = 1;
    Relax(farthest.vertex, std::sqrt(farthest.distance));
    distance_[farthest.vertex] = -1.0;
    return farthest.vertex;
  }

 private:
  // Lowers the distances `anchor` brings closer. Every other vertex is at most `radius` (the
  // anchor's own distance, it being the farthest) from the anchors so far, so only vertices
  // within `radius` of it can get closer.
  void Relax(uint32_t anchor, double radius) {
    grid_.ForEachPointNear(positions_.row(anchor).transpose(), radius, [&](uint32_t v) {
      distance_[v] = std::min(distance_[v], SquaredDistance(positions_, v, anchor));
    });
  }

  // The top's distance fell since it was pushed: back in at the current one, or out for good
  // once it is an anchor.
  void RefreshTop() {
    const uint32_t vertex = heap_.front().vertex;
    PopTop();
    if (distance_[vertex] < 0.0) return;
    heap_.push_back({distance_[vertex], vertex});
    std::push_heap(heap_.begin(), heap_.end(), Nearer());
  }

  uint32_t NextCoincident() {
    while (distance_[next_coincident_] != 0.0 || is_anchor_[next_coincident_] != 0) {
      ++next_coincident_;
    }
    const uint32_t vertex = next_coincident_;
    is_anchor_[vertex] = 1;
    distance_[vertex] = -1.0;
    return vertex;
  }

  void PopTop() {
    std::pop_heap(heap_.begin(), heap_.end(), Nearer());
    heap_.pop_back();
  }

  const Eigen::MatrixXd& positions_;
  const PointGrid grid_;
  std::vector<double> distance_;
  std::vector<uint8_t> is_anchor_;
  std::vector<Candidate> heap_;
  uint32_t next_coincident_ = 0;  // every lower vertex is an anchor or apart from all anchors
};

}  // namespace

std::vector<uint32_t> SelectAnchors(const Eigen::MatrixXd& positions,
                                    const std::vector<uint32_t>& component_of_vertex,
                                    uint32_t num_components, uint32_t requested) {
  const auto num_vertices = static_cast<uint32_t>(positions.rows());
  if (num_vertices == 0) return {};
  const uint32_t target = std::min(num_vertices, std::max(requested, num_components));
  std::vector<uint32_t> anchors = ComponentAnchors(positions, component_of_vertex, num_components);
  if (anchors.size() < target) {
    FarthestPointSampler sampler(positions, anchors);
    while (anchors.size() < target) anchors.push_back(sampler.Next());
  }
  std::sort(anchors.begin(), anchors.end());
  return anchors;
}

}  // namespace ddc::codec
