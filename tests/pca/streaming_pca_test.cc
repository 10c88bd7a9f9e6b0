// SPDX-License-Identifier: Apache-2.0
#include "pca/streaming_pca.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "ddcodec/animation_io.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"
#include "tests/pca/pca_test_util.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_paths.h"

namespace ddc::pca {
namespace {

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;
using testing::MakeLowRankTrajectories;

// An AnimatedMesh from a trajectory matrix (triangles are irrelevant to PCA).
AnimatedMesh AnimationFromTrajectories(const Eigen::MatrixXd& t, uint32_t num_frames) {
  AnimatedMesh a;
  a.num_vertices = static_cast<uint32_t>(t.rows());
  a.num_frames = num_frames;
  a.triangles = {0, 1, 2};
  a.positions = TrajectoriesToPositions(t, num_frames).value();
  return a;
}

// Records the order in which frames are requested, and can fail on request.
class RecordingSource final : public FrameSource {
 public:
  explicit RecordingSource(const AnimatedMesh& a) : inner_(a), animation_(a) {}
  uint32_t num_vertices() const override { return animation_.num_vertices; }
  uint32_t num_frames() const override { return animation_.num_frames; }
  Status ReadFrame(uint32_t f, float* out) override {
    requests.push_back(f);
    if (fail_at >= 0 && requests.size() == static_cast<size_t>(fail_at)) {
      return Status(StatusCode::kIoError, "disk on fire");
    }
    return inner_.ReadFrame(f, out);
  }
  std::vector<uint32_t> requests;
  int fail_at = -1;

 private:
  AnimatedMeshFrameSource inner_;
  const AnimatedMesh& animation_;
};

double RetainedEnergy(const PcaResult& pca) { return pca.coefficients.squaredNorm(); }

TEST(StreamingPcaTest, RecoversRankRDataExactly) {
  constexpr int kFrames = 13, kRank = 4;
  const Eigen::MatrixXd t = MakeLowRankTrajectories(120, kFrames, kRank, 31);
  const AnimatedMesh a = AnimationFromTrajectories(t, kFrames);
  const Eigen::MatrixXd tf = BuildTrajectoryMatrix(a).value();  // float-rounded input
  AnimatedMeshFrameSource source(a);
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(kRank);
  options.oversampling = 3;
  options.frames_per_block = 4;  // 13 frames: a short last block
  const PcaResult pca = ComputeStreamingPca(source, options).value();
  ASSERT_EQ(pca.rank(), kRank);
  EXPECT_LT((pca.basis.transpose() * pca.basis - Eigen::MatrixXd::Identity(kRank, kRank)).norm(),
            1e-10);
  const PcaResult exact =
      ComputePca(tf, PcaOptions{PcaRoute::kAuto, RankChoice::Explicit(kRank), 0}).value();
  EXPECT_LT((pca.mean - exact.mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(pca.total_energy, exact.total_energy, 1e-9 * exact.total_energy);
  const Eigen::MatrixXd rebuilt = ReconstructTrajectories(pca.mean, pca.basis, pca.coefficients);
  // Float rounding of the input adds a tiny full-rank part; the rank-4 structure is recovered.
  EXPECT_LT(KgError(tf, rebuilt), 1e-4);
  EXPECT_LT((pca.basis - exact.basis).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(StreamingPcaTest, MatchesExactEnergyOnSmoothAnimation) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 30, 30, 60, 8);  // V = 900, 3F = 180
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  constexpr int kRank = 20;
  const PcaResult exact =
      ComputePca(t, PcaOptions{PcaRoute::kAuto, RankChoice::Explicit(kRank), 0}).value();
  AnimatedMeshFrameSource source(a);
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(kRank);
  StreamingPcaStats stats;
  const PcaResult pca = ComputeStreamingPca(source, options, &stats).value();
  EXPECT_EQ(stats.passes, 2 * options.power_iterations + 3);
  EXPECT_EQ(stats.sketch_size, kRank + options.oversampling);
  const double exact_retained = RetainedEnergy(exact);
  const double retained = RetainedEnergy(pca);
  EXPECT_LE(retained, exact_retained * (1 + 1e-12));
  EXPECT_GE(retained, exact_retained * (1 - 1e-3));
  // Residual energy (what the codec actually pays for) within 10 %.
  EXPECT_LT(pca.total_energy - retained, 1.1 * (exact.total_energy - exact_retained));
  // The spectrum estimates are lower bounds of the exact eigenvalues.
  for (int i = 0; i < kRank; ++i) EXPECT_LE(pca.spectrum[i], exact.spectrum[i] * (1 + 1e-9)) << i;
}

TEST(StreamingPcaTest, ReadsFramesInOrderPassByPass) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 8, 8, 10, 1);
  RecordingSource source(a);
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(5);
  options.power_iterations = 2;
  StreamingPcaStats stats;
  ASSERT_TRUE(ComputeStreamingPca(source, options, &stats).ok());
  ASSERT_EQ(stats.passes, 2 * 2 + 3);
  ASSERT_EQ(source.requests.size(), size_t{10} * stats.passes);
  for (size_t i = 0; i < source.requests.size(); ++i) EXPECT_EQ(source.requests[i], i % 10);
}

TEST(StreamingPcaTest, IsDeterministicAndBitIdenticalWithOneAndTwoThreads) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 12, 12, 20, 3);
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(8);
  options.threads = 1;
  AnimatedMeshFrameSource s1(a), s2(a), s3(a);
  const PcaResult one = ComputeStreamingPca(s1, options).value();
  options.threads = 2;
  const PcaResult two = ComputeStreamingPca(s2, options).value();
  EXPECT_TRUE(one.basis == two.basis);
  EXPECT_TRUE(one.coefficients == two.coefficients);
  options.seed = 99;  // another seed: another sketch, nearly the same subspace
  const PcaResult other = ComputeStreamingPca(s3, options).value();
  EXPECT_FALSE(other.basis == one.basis);
  EXPECT_NEAR(RetainedEnergy(other), RetainedEnergy(one), 1e-4 * one.total_energy);
}

TEST(StreamingPcaTest, PropagatesSourceErrorsAndRejectsBadOptions) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 6, 6, 8, 1);
  RecordingSource failing(a);
  failing.fail_at = 20;  // during the third pass
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(4);
  const Result<PcaResult> failed = ComputeStreamingPca(failing, options);
  EXPECT_EQ(failed.status().code(), StatusCode::kIoError);
  EXPECT_EQ(failed.status().message(), "disk on fire");

  AnimatedMeshFrameSource source(a);
  options.rank = RankChoice::Explicit(25);  // min(V, 3F) = 24
  EXPECT_EQ(ComputeStreamingPca(source, options).status().code(), StatusCode::kInvalidArgument);
  options.rank = RankChoice::EnergyFraction(0.99);  // no max_rank
  EXPECT_EQ(ComputeStreamingPca(source, options).status().code(), StatusCode::kInvalidArgument);
  options.rank = RankChoice::Explicit(4);
  options.power_iterations = -1;
  EXPECT_EQ(ComputeStreamingPca(source, options).status().code(), StatusCode::kInvalidArgument);

  AnimatedMesh bad = a;
  bad.frame(5)[7] = std::numeric_limits<float>::infinity();
  AnimatedMeshFrameSource bad_source(bad);
  options.power_iterations = 1;
  EXPECT_EQ(ComputeStreamingPca(bad_source, options).status().code(), StatusCode::kInvalidArgument);
}

TEST(StreamingPcaTest, SearchedRankStaysWithinMaxRankAndReachesTheTarget) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 20, 20, 40, 4);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  AnimatedMeshFrameSource source(a);
  StreamingPcaOptions options;
  options.rank = RankChoice::TargetKg(1.0, /*max_rank=*/40);
  const PcaResult pca = ComputeStreamingPca(source, options).value();
  ASSERT_GT(pca.rank(), 0);
  ASSERT_LE(pca.rank(), 40);
  EXPECT_LE(KgError(t, ReconstructTrajectories(pca.mean, pca.basis, pca.coefficients)), 1.0);
  const int exact_rank =
      ComputePca(t, PcaOptions{PcaRoute::kAuto, RankChoice::TargetKg(1.0), 0}).value().rank();
  EXPECT_GE(pca.rank(), exact_rank);  // the sketch underestimates energy: never a smaller r
  EXPECT_LE(pca.rank(), exact_rank + 2);
}

TEST(StreamingPcaTest, ProjectOnBasisFromSourceMatchesInMemory) {
  const AnimatedMesh a = WavingGrid(GridWave::kTwisting, 10, 10, 14, 6);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  const PcaResult pca =
      ComputePca(t, PcaOptions{PcaRoute::kAuto, RankChoice::Explicit(6), 0}).value();
  const Eigen::MatrixXd basis = pca.basis + 0.01 * testing::RandomMatrix(42, 6, 2);
  const Eigen::VectorXd mean = pca.mean + 0.001 * testing::RandomMatrix(42, 1, 3);
  AnimatedMeshFrameSource source(a);
  const Eigen::MatrixXd streamed = ProjectOnBasis(source, mean, basis).value();
  const Eigen::MatrixXd in_memory = ProjectOnBasis(t, mean, basis).value();
  EXPECT_LT((streamed - in_memory).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(ProjectOnBasis(source, mean.head(41), basis).status().code(),
            StatusCode::kInvalidArgument);
}

// Real data: samba at r = 55 (the thesis's setting). Skips visibly without the shared datasets.
TEST(StreamingPcaDatasetTest, SambaRank55RetainsWithinPointOnePercentOfExact) {
  const auto dir = ddc::testing::UnpackedSequenceDir("samba");
  if (!dir) GTEST_SKIP() << ddc::testing::MissingSequenceMessage("samba");
  const AnimatedMesh a = ReadAnimationFolder(*dir).value().animation;
  ASSERT_EQ(a.num_vertices, 9971u);
  ASSERT_EQ(a.num_frames, 175u);
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  const PcaResult exact =
      ComputePca(t, PcaOptions{PcaRoute::kAuto, RankChoice::Explicit(55), 0}).value();
  AnimatedMeshFrameSource source(a);
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(55);
  const PcaResult pca = ComputeStreamingPca(source, options).value();
  const double exact_retained = RetainedEnergy(exact);
  const double retained = RetainedEnergy(pca);
  EXPECT_GE(retained, exact_retained * (1 - 1e-3));
  EXPECT_LE(retained, exact_retained * (1 + 1e-12));
  // Stronger than the issue asks: the residual energy within 5 % (KG within ~2.5 %).
  EXPECT_LT(pca.total_energy - retained, 1.05 * (exact.total_energy - exact_retained));
}

}  // namespace
}  // namespace ddc::pca
