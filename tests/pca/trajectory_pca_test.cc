// SPDX-License-Identifier: Apache-2.0
#include "pca/trajectory_pca.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <tuple>

#include "pca/trajectory_layout.h"
#include "tests/pca/pca_test_util.h"
#include "tests/support/test_meshes.h"

namespace ddc::pca {
namespace {

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;
using testing::MakeLowRankTrajectories;

const char* RouteName(PcaRoute route) {
  switch (route) {
    case PcaRoute::kAuto:
      return "auto";
    case PcaRoute::kAutocorrelation:
      return "autocorrelation";
    case PcaRoute::kGram:
      return "gram";
    case PcaRoute::kThinSvd:
      return "thin-svd";
  }
  return "?";
}

PcaResult PcaOrDie(const Eigen::MatrixXd& t, PcaRoute route, RankChoice rank,
                   unsigned threads = 0) {
  PcaOptions options;
  options.route = route;
  options.rank = rank;
  options.threads = threads;
  Result<PcaResult> result = ComputePca(t, options);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return std::move(result).value();
}

double OrthonormalityError(const Eigen::MatrixXd& b) {
  return (b.transpose() * b - Eigen::MatrixXd::Identity(b.cols(), b.cols())).norm();
}

TEST(TrajectoryLayoutTest, RowIsXThenYThenZThirdsInFrameOrder) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 4, 3, 5, 1);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  ASSERT_EQ(t.rows(), 12);
  ASSERT_EQ(t.cols(), 15);
  for (uint32_t f = 0; f < 5; ++f) {
    for (uint32_t v = 0; v < 12; ++v) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(t(v, k * 5 + f), double(a.frame(f)[v * 3 + k])) << f << " " << v << " " << k;
      }
    }
  }
  const std::vector<float> back = TrajectoriesToPositions(t, 5).value();
  EXPECT_EQ(back, a.positions);
}

TEST(TrajectoryLayoutTest, RejectsInconsistentSizes) {
  AnimatedMesh a = WavingGrid(GridWave::kTwisting, 3, 3, 2, 1);
  a.positions.pop_back();
  EXPECT_EQ(BuildTrajectoryMatrix(a).status().code(), StatusCode::kInvalidArgument);
  a.num_frames = 0;
  EXPECT_EQ(BuildTrajectoryMatrix(a).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(TrajectoriesToPositions(Eigen::MatrixXd::Zero(4, 7), 2).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(TrajectoryLayoutTest, KgErrorIsRelativeToPerFrameCentroid) {
  const Eigen::MatrixXd t = MakeLowRankTrajectories(40, 6, 3, 7);
  EXPECT_EQ(KgError(t, t), 0.0);
  // Reconstructing every vertex by the centroid is exactly 100 %.
  Eigen::MatrixXd centroid = t;
  centroid.rowwise() = t.colwise().mean();
  EXPECT_NEAR(KgError(t, centroid), 100.0, 1e-9);
}

// (V, F, route): both shapes (3F <= V and V < 3F) through every route.
class ComputePcaRouteTest : public ::testing::TestWithParam<std::tuple<int, int, PcaRoute>> {};

TEST(TrajectoryLayoutTest, KgErrorOfModelMatchesTheMaterializedReconstruction) {
  // 70 frames = 210 columns: several 64-column blocks and a partial last one.
  const Eigen::MatrixXd t = testing::RandomMatrix(40, 210, 5);
  const Result<PcaResult> pca = ComputePca(t, {PcaRoute::kAuto, RankChoice::Explicit(7), 1});
  ASSERT_TRUE(pca.ok()) << pca.status().ToString();
  const PcaResult& p = pca.value();
  const double materialized = KgError(t, ReconstructTrajectories(p.mean, p.basis, p.coefficients));
  EXPECT_GT(materialized, 1.0);
  EXPECT_NEAR(KgErrorOfModel(t, p.mean, p.basis, p.coefficients), materialized,
              1e-9 * materialized);
}

TEST_P(ComputePcaRouteTest, RecoversRankRDataExactly) {
  const auto [num_vertices, num_frames, route] = GetParam();
  constexpr int kRank = 5;
  const Eigen::MatrixXd t = MakeLowRankTrajectories(num_vertices, num_frames, kRank, 11);
  const PcaResult pca = PcaOrDie(t, route, RankChoice::Explicit(kRank));
  ASSERT_EQ(pca.rank(), kRank);
  EXPECT_EQ(pca.mean.size(), 3 * num_frames);
  EXPECT_EQ(pca.coefficients.rows(), num_vertices);
  EXPECT_EQ(pca.spectrum.size(), std::min(num_vertices, 3 * num_frames));
  const Eigen::MatrixXd rebuilt = ReconstructTrajectories(pca.mean, pca.basis, pca.coefficients);
  EXPECT_LT((rebuilt - t).norm(), 1e-10 * t.norm()) << RouteName(route);
  EXPECT_LT(KgError(t, rebuilt), 1e-9);
  EXPECT_LT(pca.spectrum.tail(pca.spectrum.size() - kRank).sum(), 1e-12 * pca.total_energy);
  EXPECT_NEAR(pca.spectrum.sum(), pca.total_energy, 1e-10 * pca.total_energy);
  EXPECT_LT(OrthonormalityError(pca.basis), 1e-10);
}

TEST_P(ComputePcaRouteTest, BasisIsOrthonormalAndErrorDecreasesToZeroAtFullRank) {
  const auto [num_vertices, num_frames, route] = GetParam();
  const Eigen::MatrixXd t = MakeLowRankTrajectories(num_vertices, num_frames, 8, 23) +
                            0.01 * testing::RandomMatrix(num_vertices, 3 * num_frames, 24);
  const int full = static_cast<int>(std::min(num_vertices, 3 * num_frames));
  const PcaResult pca = PcaOrDie(t, route, RankChoice::Explicit(full));
  EXPECT_LT(OrthonormalityError(pca.basis), 1e-10) << RouteName(route);
  for (Eigen::Index i = 1; i < pca.spectrum.size(); ++i) {
    ASSERT_LE(pca.spectrum[i], pca.spectrum[i - 1]);
  }
  double previous = std::numeric_limits<double>::infinity();
  for (int r = 0; r <= full; ++r) {
    const Eigen::MatrixXd rebuilt =
        ReconstructTrajectories(pca.mean, pca.basis.leftCols(r), pca.coefficients.leftCols(r));
    const double kg = KgError(t, rebuilt);
    ASSERT_LE(kg, previous + 1e-9) << "rank " << r;
    // The spectrum predicts the true error.
    ASSERT_NEAR(kg, PcaKgError(pca.spectrum, pca.total_energy, r), 1e-5) << "rank " << r;
    previous = kg;
  }
  EXPECT_LT(previous, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ComputePcaRouteTest,
                         ::testing::Combine(::testing::Values(30, 200), ::testing::Values(4, 20),
                                            ::testing::Values(PcaRoute::kAuto,
                                                              PcaRoute::kAutocorrelation,
                                                              PcaRoute::kGram, PcaRoute::kThinSvd)),
                         [](const auto& param_info) {
                           return "V" + std::to_string(std::get<0>(param_info.param)) + "_F" +
                                  std::to_string(std::get<1>(param_info.param)) + "_" +
                                  [](PcaRoute r) {
                                    std::string s = RouteName(r);
                                    for (char& c : s) c = (c == '-') ? '_' : c;
                                    return s;
                                  }(std::get<2>(param_info.param));
                         });

TEST(ComputePcaTest, ExactRoutesAgree) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 10, 12, 30, 3);  // V = 120 > 3F = 90
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  constexpr int kRank = 12;
  const PcaResult auto_pca = PcaOrDie(t, PcaRoute::kAuto, RankChoice::Explicit(kRank));
  EXPECT_EQ(auto_pca.route, PcaRoute::kAutocorrelation);
  const PcaResult gram = PcaOrDie(t, PcaRoute::kGram, RankChoice::Explicit(kRank));
  const PcaResult svd = PcaOrDie(t, PcaRoute::kThinSvd, RankChoice::Explicit(kRank));
  for (const PcaResult* other : {&gram, &svd}) {
    EXPECT_LT((other->spectrum.head(kRank) - auto_pca.spectrum.head(kRank)).norm(),
              1e-9 * auto_pca.spectrum[0]);
    // Same sign convention, well separated eigenvalues: the same vectors.
    EXPECT_LT((other->basis - auto_pca.basis).cwiseAbs().maxCoeff(), 1e-6)
        << RouteName(other->route);
    EXPECT_LT((other->coefficients - auto_pca.coefficients).cwiseAbs().maxCoeff(), 1e-6);
  }
  // V < 3F picks the Gram route.
  const AnimatedMesh wide = WavingGrid(GridWave::kTwisting, 6, 5, 40, 3);
  EXPECT_EQ(
      PcaOrDie(BuildTrajectoryMatrix(wide).value(), PcaRoute::kAuto, RankChoice::Explicit(3)).route,
      PcaRoute::kGram);
}

TEST(ComputePcaTest, IsBitIdenticalWithOneAndTwoThreads) {
  const Eigen::MatrixXd t =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, 15, 20, 25, 5)).value();
  for (PcaRoute route : {PcaRoute::kAutocorrelation, PcaRoute::kGram}) {
    const PcaResult one = PcaOrDie(t, route, RankChoice::Explicit(10), 1);
    const PcaResult two = PcaOrDie(t, route, RankChoice::Explicit(10), 2);
    EXPECT_TRUE(one.basis == two.basis) << RouteName(route);
    EXPECT_TRUE(one.coefficients == two.coefficients);
    EXPECT_TRUE(one.spectrum == two.spectrum);
  }
}

TEST(ComputePcaTest, WithoutCoefficientsTheBasisAndSpectrumAreUnchanged) {
  const Eigen::MatrixXd t =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, 15, 20, 25, 5)).value();
  PcaOptions options;
  options.rank = RankChoice::Explicit(7);
  const PcaResult full = ComputePca(t, options).value();
  options.compute_coefficients = false;
  const PcaResult lean = ComputePca(t, options).value();
  EXPECT_EQ(full.coefficients.cols(), 7);
  EXPECT_EQ(lean.coefficients.size(), 0);
  EXPECT_EQ(lean.mean, full.mean);
  EXPECT_EQ(lean.basis, full.basis);
  EXPECT_EQ(lean.spectrum, full.spectrum);
  EXPECT_EQ(lean.total_energy, full.total_energy);
}

TEST(ComputePcaTest, SignConventionMakesLargestEntryPositive) {
  const Eigen::MatrixXd t =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, 8, 8, 10, 9)).value();
  const PcaResult pca = PcaOrDie(t, PcaRoute::kAuto, RankChoice::Explicit(6));
  for (Eigen::Index j = 0; j < pca.basis.cols(); ++j) {
    const double largest = pca.basis.col(j).cwiseAbs().maxCoeff();
    Eigen::Index first = 0;  // first entry within the tie tolerance of the largest magnitude
    while (std::abs(pca.basis(first, j)) < largest * (1.0 - 1e-6)) ++first;
    EXPECT_GT(pca.basis(first, j), 0.0) << "column " << j;
  }
}

TEST(ComputePcaTest, RejectsBadInput) {
  Eigen::MatrixXd t = MakeLowRankTrajectories(10, 3, 2, 1);
  EXPECT_EQ(ComputePca(Eigen::MatrixXd()).status().code(), StatusCode::kInvalidArgument);
  PcaOptions options;
  options.rank = RankChoice::Explicit(10);  // min(V, 3F) = 9
  EXPECT_EQ(ComputePca(t, options).status().code(), StatusCode::kInvalidArgument);
  options.rank = RankChoice::Explicit(-1);
  EXPECT_EQ(ComputePca(t, options).status().code(), StatusCode::kInvalidArgument);
  options.rank = RankChoice::EnergyFraction(1.5);
  EXPECT_EQ(ComputePca(t, options).status().code(), StatusCode::kInvalidArgument);
  options.rank = RankChoice::TargetKg(-1.0);
  EXPECT_EQ(ComputePca(t, options).status().code(), StatusCode::kInvalidArgument);
  t(3, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ComputePca(t).status().code(), StatusCode::kInvalidArgument);
}

TEST(ComputePcaTest, RankZeroKeepsOnlyTheMean) {
  const Eigen::MatrixXd t = MakeLowRankTrajectories(10, 3, 2, 1);
  const PcaResult pca = PcaOrDie(t, PcaRoute::kAuto, RankChoice::Explicit(0));
  EXPECT_EQ(pca.basis.cols(), 0);
  EXPECT_EQ(pca.coefficients.cols(), 0);
  EXPECT_NEAR(KgError(t, ReconstructTrajectories(pca.mean, pca.basis, pca.coefficients)), 100.0,
              1e-9);
}

TEST(ChooseRankTest, EnergyFractionAndTargetKgPickTheSmallestSufficientRank) {
  Eigen::VectorXd spectrum(5);
  spectrum << 50.0, 30.0, 15.0, 4.0, 1.0;  // total 100
  const double total = 100.0;
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 0.0), 0);
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 0.5), 1);
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 0.8), 2);
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 0.81), 3);
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 0.99), 4);
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 1.0), 5);
  EXPECT_EQ(RankForEnergyFraction(spectrum, total, 0.99, /*max_rank=*/3), 3);
  // KG(r) = 100·sqrt(residual / total): residuals 100, 50, 20, 5, 1, 0.
  const std::vector<double> kg = PcaKgErrorPerRank(spectrum, total);
  ASSERT_EQ(kg.size(), 6u);
  EXPECT_DOUBLE_EQ(kg[0], 100.0);
  EXPECT_DOUBLE_EQ(kg[2], 100.0 * std::sqrt(0.2));
  EXPECT_DOUBLE_EQ(kg[5], 0.0);
  EXPECT_DOUBLE_EQ(PcaKgError(spectrum, total, 3), 100.0 * std::sqrt(0.05));
  EXPECT_EQ(RankForTargetKg(spectrum, total, 100.0 * std::sqrt(0.05)), 3);
  EXPECT_EQ(RankForTargetKg(spectrum, total, 100.0 * std::sqrt(0.05) - 1e-9), 4);
  EXPECT_EQ(RankForTargetKg(spectrum, total, 0.0), 5);
  EXPECT_EQ(RankForTargetKg(spectrum, total, 0.0, /*max_rank=*/2), 2);
  EXPECT_DOUBLE_EQ(RetainedEnergyFraction(spectrum, total, 2), 0.8);
  EXPECT_DOUBLE_EQ(ResidualEnergy(spectrum, total, 9), 0.0);  // clamped r
  EXPECT_EQ(ChooseRank(RankChoice::EnergyFraction(0.9), spectrum, total), 3);
  EXPECT_EQ(ChooseRank(RankChoice::TargetKg(50.0), spectrum, total), 2);
  EXPECT_EQ(ChooseRank(RankChoice::Explicit(4), spectrum, total), 4);
}

TEST(ChooseRankTest, ComputePcaHonoursTargetKgOnRealisticData) {
  const Eigen::MatrixXd t =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, 15, 15, 40, 2)).value();
  for (double target : {5.0, 1.0, 0.1}) {
    const PcaResult pca = PcaOrDie(t, PcaRoute::kAuto, RankChoice::TargetKg(target));
    const double kg = KgError(t, ReconstructTrajectories(pca.mean, pca.basis, pca.coefficients));
    EXPECT_LE(kg, target + 1e-9) << "target " << target;
    ASSERT_GT(pca.rank(), 0);
    const Eigen::MatrixXd fewer = ReconstructTrajectories(
        pca.mean, pca.basis.leftCols(pca.rank() - 1), pca.coefficients.leftCols(pca.rank() - 1));
    EXPECT_GT(KgError(t, fewer), target) << "rank " << pca.rank() << " is not the smallest";
  }
}

TEST(ProjectOnBasisTest, EqualsCoefficientsForOrthonormalBasis) {
  const Eigen::MatrixXd t =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, 10, 10, 12, 4)).value();
  const PcaResult pca = PcaOrDie(t, PcaRoute::kAuto, RankChoice::Explicit(7));
  const Eigen::MatrixXd c = ProjectOnBasis(t, pca.mean, pca.basis).value();
  EXPECT_LT((c - pca.coefficients).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ProjectOnBasisTest, IsTheLeastSquaresFitForAPerturbedBasis) {
  const Eigen::MatrixXd t =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, 10, 10, 12, 4)).value();
  const PcaResult pca = PcaOrDie(t, PcaRoute::kAuto, RankChoice::Explicit(7));
  // A non-orthonormal basis and a mean that is not the centroid, as after quantization.
  const Eigen::MatrixXd basis = pca.basis + 0.01 * testing::RandomMatrix(36, 7, 5);
  const Eigen::VectorXd mean = pca.mean + 0.001 * testing::RandomMatrix(36, 1, 6);
  const Eigen::MatrixXd c = ProjectOnBasis(t, mean, basis).value();
  // Normal equations: the residual is orthogonal to every basis column.
  const Eigen::MatrixXd residual = (t.rowwise() - mean.transpose()) - c * basis.transpose();
  EXPECT_LT((residual * basis).cwiseAbs().maxCoeff(), 1e-10 * t.cwiseAbs().maxCoeff());
  // And projecting with the plain transpose would be worse.
  const Eigen::MatrixXd naive = (t.rowwise() - mean.transpose()) * basis;
  const Eigen::MatrixXd naive_residual =
      (t.rowwise() - mean.transpose()) - naive * basis.transpose();
  EXPECT_LT(residual.norm(), naive_residual.norm());
}

TEST(ProjectOnBasisTest, RejectsDependentColumnsAndBadSizes) {
  const Eigen::MatrixXd t = MakeLowRankTrajectories(10, 3, 2, 1);
  const Eigen::VectorXd mean = t.colwise().mean().transpose();
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(9, 2);
  basis(0, 0) = 1.0;  // second column is zero
  EXPECT_EQ(ProjectOnBasis(t, mean, basis).status().code(), StatusCode::kNumericalFailure);
  EXPECT_EQ(ProjectOnBasis(t, mean.head(8), basis).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ddc::pca
