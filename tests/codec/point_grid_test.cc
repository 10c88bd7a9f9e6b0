// SPDX-License-Identifier: Apache-2.0
// PointGrid::ForEachPointNear visits every point within the radius, those exactly on it
// included, whatever the shape of the set: anchor selection relies on it for exactness.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "codec/point_grid_encoder.h"

namespace ddc::codec {
namespace {

// Queries around every `stride`-th point at several radii; every point whose squared distance
// (the expression anchor selection uses) is at most radius² must be visited exactly once.
void ExpectNoPointMissed(const Eigen::MatrixXd& p, int stride, const std::vector<double>& radii) {
  const PointGrid grid(p);
  std::vector<int> visits(static_cast<size_t>(p.rows()));
  for (Eigen::Index c = 0; c < p.rows(); c += stride) {
    for (const double radius : radii) {
      std::fill(visits.begin(), visits.end(), 0);
      grid.ForEachPointNear(p.row(c).transpose(), radius, [&](uint32_t v) { ++visits[v]; });
      for (Eigen::Index v = 0; v < p.rows(); ++v) {
        ASSERT_LE(visits[static_cast<size_t>(v)], 1) << "point " << v << " visited twice";
        if ((p.row(v) - p.row(c)).squaredNorm() <= radius * radius) {
          ASSERT_EQ(visits[static_cast<size_t>(v)], 1)
              << "point " << v << " missed around " << c << " at radius " << radius;
        }
      }
    }
  }
}

TEST(PointGridTest, LatticeQueriesFindPointsExactlyOnTheRadius) {
  Eigen::MatrixXd p(6 * 7 * 5, 3);
  int i = 0;
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 6; ++x) p.row(i++) << 0.1 * x, 0.1 * y, 0.1 * z;
  ExpectNoPointMissed(p, 3, {0.0, 0.1, 0.2, std::sqrt(0.02), 0.3, 1.0});
}

TEST(PointGridTest, FlatFarAndDegenerateSets) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd sheet(600, 3);
  for (int v = 0; v < 600; ++v) sheet.row(v) << u(rng), u(rng), 0.0;
  ExpectNoPointMissed(sheet, 7, {0.0, 0.01, 0.05, 0.3});
  Eigen::MatrixXd far = sheet.array() + 1e7;
  ExpectNoPointMissed(far, 7, {0.0, 0.01, 0.05, 0.3});
  ExpectNoPointMissed(Eigen::MatrixXd::Constant(20, 3, -4.0), 1, {0.0, 1.0});
  ExpectNoPointMissed(Eigen::MatrixXd::Zero(1, 3), 1, {0.0});
  ExpectNoPointMissed(sheet, 50, {std::numeric_limits<double>::infinity()});
}

}  // namespace
}  // namespace ddc::codec
