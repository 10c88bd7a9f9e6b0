// SPDX-License-Identifier: Apache-2.0
// SelectAnchors (grid and heap) picks exactly the anchors of the plain farthest-point sampling
// it replaced (issue 18): the anchors are in every stream, so any difference changes bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "codec/anchor_selection_encoder.h"

namespace ddc::codec {
namespace {

// The straightforward selection, O(V) per anchor: one anchor per component (the vertex nearest
// the centroid), then the first index of the largest distance to the anchors, the lowest
// unused coincident vertex when every distance is 0.
std::vector<uint32_t> ReferenceAnchors(const Eigen::MatrixXd& positions,
                                       const std::vector<uint32_t>& component_of_vertex,
                                       uint32_t num_components, uint32_t requested) {
  const auto n = static_cast<uint32_t>(positions.rows());
  std::vector<uint32_t> anchors;
  if (n == 0) return anchors;
  const uint32_t target = std::min(n, std::max(requested, num_components));
  Eigen::MatrixXd centroid = Eigen::MatrixXd::Zero(num_components, 3);
  std::vector<uint32_t> count(num_components, 0);
  for (uint32_t v = 0; v < n; ++v) {
    centroid.row(component_of_vertex[v]) += positions.row(v);
    ++count[component_of_vertex[v]];
  }
  std::vector<uint32_t> nearest(num_components, n);
  std::vector<double> best(num_components, std::numeric_limits<double>::infinity());
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t c = component_of_vertex[v];
    const double d = (positions.row(v) - centroid.row(c) / count[c]).squaredNorm();
    if (d < best[c]) {
      best[c] = d;
      nearest[c] = v;
    }
  }
  for (uint32_t c = 0; c < num_components; ++c) {
    if (nearest[c] < n) anchors.push_back(nearest[c]);
  }
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  auto relax = [&](uint32_t a) {
    for (uint32_t v = 0; v < n; ++v) {
      distance[v] = std::min(distance[v], (positions.row(v) - positions.row(a)).squaredNorm());
    }
  };
  for (uint32_t a : anchors) relax(a);
  while (anchors.size() < target) {
    uint32_t farthest = 0;
    for (uint32_t v = 1; v < n; ++v) {
      if (distance[v] > distance[farthest]) farthest = v;
    }
    if (distance[farthest] <= 0.0) {
      for (uint32_t v = 0; v < n; ++v) {
        if (distance[v] == 0.0 && std::find(anchors.begin(), anchors.end(), v) == anchors.end()) {
          farthest = v;
          break;
        }
      }
    }
    anchors.push_back(farthest);
    relax(farthest);
    distance[farthest] = -1.0;
  }
  std::sort(anchors.begin(), anchors.end());
  return anchors;
}

struct PointSet {
  Eigen::MatrixXd positions;
  std::vector<uint32_t> components;
  uint32_t num_components = 1;
};

PointSet OneComponent(Eigen::MatrixXd positions) {
  PointSet set;
  set.components.assign(static_cast<size_t>(positions.rows()), 0);
  set.positions = std::move(positions);
  return set;
}

PointSet RandomCube(uint32_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd p(n, 3);
  for (uint32_t v = 0; v < n; ++v) p.row(v) << u(rng), u(rng), u(rng);
  return OneComponent(std::move(p));
}

// Requested counts from one anchor to more than there are vertices.
std::vector<uint32_t> Requests(uint32_t n) { return {0, 1, 2, 7, n / 50, n / 10, n / 2, n, n + 5}; }

void ExpectSameAnchors(const PointSet& set, const char* what) {
  for (const uint32_t requested : Requests(static_cast<uint32_t>(set.positions.rows()))) {
    EXPECT_EQ(SelectAnchors(set.positions, set.components, set.num_components, requested),
              ReferenceAnchors(set.positions, set.components, set.num_components, requested))
        << what << ", requested " << requested;
  }
}

TEST(AnchorSelectionTest, RandomPointsMatchTheReference) {
  for (uint32_t seed = 1; seed <= 4; ++seed) ExpectSameAnchors(RandomCube(1500, seed), "cube");
}

TEST(AnchorSelectionTest, ManyCoincidentPointsMatchTheReference) {
  // 40 distinct places for 1200 points: the sampling runs out of distinct ones and falls back
  // to the lowest unused coincident index.
  std::mt19937 rng(7);
  const PointSet places = RandomCube(40, 11);
  std::uniform_int_distribution<int> pick(0, 39);
  Eigen::MatrixXd p(1200, 3);
  for (int v = 0; v < 1200; ++v) p.row(v) = places.positions.row(pick(rng));
  ExpectSameAnchors(OneComponent(p), "40 places");
  ExpectSameAnchors(OneComponent(Eigen::MatrixXd::Constant(300, 3, 2.5)), "one place");
}

TEST(AnchorSelectionTest, SeveralComponentsMatchTheReference) {
  // Clusters far apart, with interleaved indices, and a component id per cluster.
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 0.3);
  PointSet set;
  set.num_components = 9;
  set.positions.resize(1800, 3);
  set.components.resize(1800);
  for (uint32_t v = 0; v < 1800; ++v) {
    const uint32_t c = (v * 7 + v / 13) % set.num_components;
    set.components[v] = c;
    set.positions.row(v) << 5.0 * c + g(rng), g(rng) * (1 + c % 3), 0.1 * g(rng);
  }
  ExpectSameAnchors(set, "clusters");
  // A component id no vertex has: it gets no anchor, as before.
  set.num_components = 10;
  ExpectSameAnchors(set, "clusters and an empty component");
}

TEST(AnchorSelectionTest, LatticesWithTiesMatchTheReference) {
  // Integer lattices: many exactly equal distances, so the lowest-index rule decides.
  Eigen::MatrixXd cube(8 * 8 * 8, 3);
  Eigen::MatrixXd sheet(40 * 25, 3);
  Eigen::MatrixXd line(500, 3);
  int i = 0;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) cube.row(i++) << x, y, z;
  i = 0;
  for (int y = 0; y < 25; ++y)
    for (int x = 0; x < 40; ++x) sheet.row(i++) << 0.5 * x, 0.25 * y, 0.0;
  for (int v = 0; v < 500; ++v) line.row(v) << 0.0, 3.0 * v, 0.0;
  ExpectSameAnchors(OneComponent(cube), "cube lattice");
  ExpectSameAnchors(OneComponent(sheet), "sheet lattice");
  ExpectSameAnchors(OneComponent(line), "line");
}

TEST(AnchorSelectionTest, FarFromTheOriginAndTinySpreadsMatchTheReference) {
  // Coordinates of 1e7 with differences near their rounding: the grid's margins must still
  // find every vertex the anchor brings closer.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> ulps(-3, 3);
  Eigen::MatrixXd p(800, 3);
  for (int v = 0; v < 800; ++v) {
    for (int k = 0; k < 3; ++k) p(v, k) = 1e7 + ulps(rng) * 2e-9 * (k + 1);
  }
  ExpectSameAnchors(OneComponent(p), "ulps apart");
  PointSet far = RandomCube(900, 9);
  far.positions.array() += 1e7;
  ExpectSameAnchors(far, "far cube");
}

TEST(AnchorSelectionTest, EdgeCases) {
  EXPECT_TRUE(SelectAnchors(Eigen::MatrixXd(0, 3), {}, 0, 5).empty());
  EXPECT_EQ(SelectAnchors(Eigen::MatrixXd::Zero(1, 3), {0}, 1, 5), std::vector<uint32_t>{0});
  // More components than requested: one each, nothing more.
  PointSet set = RandomCube(50, 4);
  set.num_components = 50;
  for (uint32_t v = 0; v < 50; ++v) set.components[v] = v;
  std::vector<uint32_t> all(50);
  for (uint32_t v = 0; v < 50; ++v) all[v] = v;
  EXPECT_EQ(SelectAnchors(set.positions, set.components, 50, 3), all);
}

}  // namespace
}  // namespace ddc::codec
