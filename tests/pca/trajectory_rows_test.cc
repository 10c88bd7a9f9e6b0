// SPDX-License-Identifier: Apache-2.0
#include "pca/trajectory_rows.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <numeric>
#include <vector>

#include "pca/basis_encoder.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"
#include "tests/pca/pca_test_util.h"
#include "tests/support/test_meshes.h"

namespace ddc::pca {
namespace {

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;

// A permutation of 0..n-1 that moves every element (reversal with a rotation).
std::vector<uint32_t> ScrambledOrder(uint32_t n) {
  std::vector<uint32_t> order(n);
  for (uint32_t i = 0; i < n; ++i) order[i] = (n - 1 - i + 3) % n;
  return order;
}

TEST(TrajectoryRowsTest, AnimationRowsEqualTheTrajectoryMatrixRows) {
  const AnimatedMesh a =
      WavingGrid(GridWave::kTwisting, 30, 40, 7, 2);  // V = 1200 > one 1024-row block
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  const TrajectoryRows rows = TrajectoryRows::OfAnimation(a).value();
  ASSERT_EQ(rows.rows(), t.rows());
  ASSERT_EQ(rows.cols(), t.cols());
  Eigen::MatrixXd block;
  rows.Gather(1000, 150, &block);
  EXPECT_EQ(block, t.middleRows(1000, 150));
  Eigen::VectorXd column;
  rows.GatherColumn(t.cols() - 1, &column);
  EXPECT_EQ(column, t.col(t.cols() - 1));
  EXPECT_EQ(rows.Materialize().value(), t);
}

TEST(TrajectoryRowsTest, OrderPicksInputVertexPerRow) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 5, 6, 4, 1);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  const std::vector<uint32_t> order = ScrambledOrder(a.num_vertices);
  const TrajectoryRows rows = TrajectoryRows::OfAnimation(a, order).value();
  const Eigen::MatrixXd whole = rows.Materialize().value();
  for (uint32_t v = 0; v < a.num_vertices; ++v) EXPECT_EQ(whole.row(v), t.row(order[v])) << v;
}

TEST(TrajectoryRowsTest, RejectsBadOrdersAndSizes) {
  AnimatedMesh a = WavingGrid(GridWave::kTwisting, 3, 3, 2, 1);
  EXPECT_EQ(TrajectoryRows::OfAnimation(a, {0, 1}).status().code(), StatusCode::kInvalidArgument);
  std::vector<uint32_t> repeated(a.num_vertices, 0);
  EXPECT_EQ(TrajectoryRows::OfAnimation(a, repeated).status().code(), StatusCode::kInvalidArgument);
  std::vector<uint32_t> out_of_range(a.num_vertices);
  std::iota(out_of_range.begin(), out_of_range.end(), 1u);
  EXPECT_EQ(TrajectoryRows::OfAnimation(a, out_of_range).status().code(),
            StatusCode::kInvalidArgument);
  a.positions.pop_back();
  EXPECT_EQ(TrajectoryRows::OfAnimation(a).status().code(), StatusCode::kInvalidArgument);
}

// The encoder runs on animation rows, tests and benches on matrices: both must give the same
// bits, or the streams would depend on the caller.
TEST(TrajectoryRowsTest, PcaProjectionAndErrorAreBitIdenticalForBothSources) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 25, 45, 12, 4);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  const TrajectoryRows rows = TrajectoryRows::OfAnimation(a).value();
  PcaOptions options;
  options.rank = RankChoice::Explicit(6);
  const PcaResult from_matrix = ComputePca(t, options).value();
  const PcaResult from_rows = ComputePca(rows, options).value();
  EXPECT_EQ(from_matrix.mean, from_rows.mean);
  EXPECT_EQ(from_matrix.basis, from_rows.basis);
  EXPECT_EQ(from_matrix.spectrum, from_rows.spectrum);
  EXPECT_EQ(from_matrix.total_energy, from_rows.total_energy);
  const Eigen::MatrixXd c_matrix = ProjectOnBasis(t, from_matrix.mean, from_matrix.basis).value();
  const Eigen::MatrixXd c_rows = ProjectOnBasis(rows, from_rows.mean, from_rows.basis).value();
  EXPECT_EQ(c_matrix, c_rows);
  const double kg = KgErrorOfModel(t, from_matrix.mean, from_matrix.basis, c_matrix);
  EXPECT_EQ(kg, KgErrorOfModel(rows, from_rows.mean, from_rows.basis, c_rows));
  EXPECT_GT(kg, 0.0);
  EXPECT_EQ(DefaultMeanStep(t, a.num_frames), DefaultMeanStep(rows));
}

TEST(TrajectoryRowsTest, MeanTrajectoryIsTheColumnMeanAndFlagsNonFiniteValues) {
  AnimatedMesh a = WavingGrid(GridWave::kTwisting, 7, 8, 5, 3);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  bool finite = false;
  const Eigen::VectorXd mean = MeanTrajectory(TrajectoryRows::OfAnimation(a).value(), &finite);
  EXPECT_TRUE(finite);
  EXPECT_LT((mean - t.colwise().mean().transpose()).cwiseAbs().maxCoeff(), 1e-12);
  a.positions[17] = std::numeric_limits<float>::quiet_NaN();
  MeanTrajectory(TrajectoryRows::OfAnimation(a).value(), &finite);
  EXPECT_FALSE(finite);
  EXPECT_EQ(ComputePca(TrajectoryRows::OfAnimation(a).value()).status().code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ddc::pca
