// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "bitstream/byte_io.h"
#include "ddcodec/animation_io.h"
#include "pca/basis_decoder.h"
#include "pca/basis_encoder.h"
#include "pca/basis_shared.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"
#include "tests/pca/pca_test_util.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_paths.h"

namespace ddc::pca {
namespace {

constexpr uint32_t kHeadMagic = 0xDDC0FFEE;  // sentinels prove the decoder consumed
constexpr uint32_t kTailMagic = 0x5EA1ED00;  // exactly what was written

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;

struct Fixture {
  Eigen::MatrixXd trajectories;
  uint32_t num_frames = 0;
  PcaResult pca;
};

Fixture MakeFixture(uint32_t rows, uint32_t cols, uint32_t frames, int rank, uint32_t seed) {
  Fixture f;
  f.num_frames = frames;
  f.trajectories =
      BuildTrajectoryMatrix(WavingGrid(GridWave::kTwisting, cols, rows, frames, seed)).value();
  PcaOptions options;
  options.rank = RankChoice::Explicit(rank);
  f.pca = ComputePca(f.trajectories, options).value();
  return f;
}

std::vector<uint8_t> EncodeOrDie(const QuantizedBasis& q, PredictionChoice choice,
                                 BasisCodingStats* stats = nullptr) {
  bitstream::ByteWriter out;
  Result<BasisCodingStats> s = EncodeBasis(q, BasisEncoderOptions{choice}, &out);
  EXPECT_TRUE(s.ok()) << s.status().ToString();
  if (stats != nullptr && s.ok()) *stats = s.value();
  return out.Take();
}

TEST(QuantizeBasisTest, ScalesAndRoundsAsDocumented) {
  Eigen::VectorXd mean(6);
  mean << 0.0, 1.25, -1.25, 3.0, 1e3, -7.4;
  Eigen::MatrixXd basis(6, 2);
  basis << 1.0, -1.0, 0.5, 0.0, -0.25, 1e-9, 0.3, -0.3, 0.0, 0.1, 0.7071, -0.7071;
  const QuantizedBasis q = QuantizeBasis(mean, basis, 8, 0.5).value();  // S = 127
  EXPECT_EQ(q.layout.num_frames, 2u);
  EXPECT_EQ(q.layout.rank, 2u);
  EXPECT_EQ(BasisScale(8), 127);
  // round(μ / h) = {0, 3 | -3, 6 | 2000, -15} (halves away from zero), less each third's origin
  // round(centroid / h) = round(1.25), round(1.75), round(992.6).
  EXPECT_EQ(q.layout.mean_origin, (std::array<int64_t, 3>{1, 2, 993}));
  EXPECT_EQ(q.mean, (std::vector<int32_t>{-1, 2, -5, 4, 1007, -1008}));
  EXPECT_EQ(q.vector(0)[0], 127);
  EXPECT_EQ(q.vector(1)[0], -127);
  EXPECT_EQ(q.vector(0)[1], 64);  // round(63.5)
  EXPECT_EQ(q.vector(0)[2], -32);
  EXPECT_EQ(q.vector(1)[5], -90);  // round(-89.80)
  const Eigen::MatrixXd b = DequantizeBasis(q);
  EXPECT_LE((b - basis).cwiseAbs().maxCoeff(), 0.5 / 127 + 1e-15);
  EXPECT_EQ(b(0, 0), 1.0);
  const Eigen::VectorXd m = DequantizeMean(q);
  EXPECT_LE((m - mean).cwiseAbs().maxCoeff(), 0.25 + 1e-12);
  EXPECT_EQ(m[4], 1000.0);
}

TEST(QuantizeBasisTest, RejectsWhatCannotBeQuantized) {
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(6);
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(6, 1);
  EXPECT_TRUE(QuantizeBasis(mean, basis, 16, 1e-3).ok());
  EXPECT_EQ(QuantizeBasis(mean, basis, 1, 1e-3).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(QuantizeBasis(mean, basis, 25, 1e-3).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(QuantizeBasis(mean, basis, 16, 0.0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(QuantizeBasis(mean.head(5), basis, 16, 1e-3).status().code(),
            StatusCode::kInvalidArgument);
  basis(2, 0) = 1.01;  // not from an orthonormal basis
  EXPECT_EQ(QuantizeBasis(mean, basis, 16, 1e-3).status().code(), StatusCode::kInvalidArgument);
  basis(2, 0) = 0.0;
  Eigen::VectorXd far = mean;
  far[1] = 1e6;  // moves 1e9 steps: more than kMaxMeanMagnitude from its centroid
  EXPECT_EQ(QuantizeBasis(far, basis, 16, 1e-3).status().code(), StatusCode::kInvalidArgument);
  // A coarser step that MeanStepForMotion finds fits it, to within half a step.
  const double step = MeanStepForMotion(far, 1e-3);
  EXPECT_GT(step, 1e-3);
  const Result<QuantizedBasis> fitted = QuantizeBasis(far, basis, 16, step);
  ASSERT_TRUE(fitted.ok()) << fitted.status().ToString();
  EXPECT_LE((DequantizeMean(fitted.value()) - far).cwiseAbs().maxCoeff(), 0.5 * step * (1 + 1e-12));
  EXPECT_EQ(MeanStepForMotion(mean, 1e-3), 1e-3);  // already fits: unchanged
}

TEST(QuantizeBasisTest, FarFromTheOriginQuantizesAsFinelyAsAtIt) {
  // The same motion 10^7 steps away: the origin takes the offset, the integers stay small.
  Eigen::VectorXd near(6);
  near << 0.1, -0.2, 0.3, 0.25, -0.05, 0.0;
  const Eigen::VectorXd far = near.array() + 1e4;
  const Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(6, 1);
  const QuantizedBasis qn = QuantizeBasis(near, basis, 16, 1e-3).value();
  const QuantizedBasis qf = QuantizeBasis(far, basis, 16, 1e-3).value();
  EXPECT_EQ(qf.layout.mean_origin[0], qn.layout.mean_origin[0] + 10000000);
  for (int32_t v : qf.mean) EXPECT_LE(std::abs(v), 300);
  EXPECT_LE((DequantizeMean(qf) - far).cwiseAbs().maxCoeff(), 0.5e-3 + 1e-9);
  // Beyond 2^52 steps from the origin there is no exact integer grid left.
  const Eigen::VectorXd beyond = near.array() + 1e13;
  EXPECT_EQ(QuantizeBasis(beyond, basis, 16, 1e-3).status().code(), StatusCode::kInvalidArgument);
}

TEST(DefaultMeanStepTest, IsFirstFrameDiagonalOver65536) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(2, 6);  // F = 2
  t(1, 0) = 3.0;                                    // x extent 3 in frame 0
  t(1, 2) = 4.0;                                    // y extent 4
  t(1, 1) = 100.0;                                  // frame 1: ignored
  EXPECT_DOUBLE_EQ(DefaultMeanStep(t, 2), 5.0 / 65536.0);
  EXPECT_DOUBLE_EQ(DefaultMeanStep(Eigen::MatrixXd::Zero(2, 6), 2), 1.0 / 65536.0);
}

TEST(TemporalPredictionTest, UndoInvertsEveryOrderAndThirdsStayApart) {
  constexpr uint32_t kFrames = 9;
  std::mt19937 rng(77);
  std::uniform_int_distribution<int32_t> dist(-32767, 32767);
  std::vector<int32_t> values(3 * kFrames);
  for (int32_t& v : values) v = dist(rng);
  for (int o = 0; o < kNumTemporalPredictions; ++o) {
    const auto order = static_cast<TemporalPrediction>(o);
    std::vector<int32_t> residuals(values.size()), back(values.size());
    PredictResiduals(values.data(), kFrames, order, residuals.data());
    ASSERT_TRUE(UndoPrediction(residuals.data(), kFrames, order, 32767, back.data()).ok());
    EXPECT_EQ(back, values) << "order " << o;
    // Each third starts afresh: its first residual is its first value.
    for (int k = 0; k < 3; ++k) EXPECT_EQ(residuals[k * kFrames], values[k * kFrames]);
  }
  // Second order: e_1 = s_1 − s_0, e_f = s_f − 2 s_{f−1} + s_{f−2}.
  std::vector<int32_t> r(values.size());
  PredictResiduals(values.data(), kFrames, TemporalPrediction::kSecondOrder, r.data());
  EXPECT_EQ(r[1], values[1] - values[0]);
  EXPECT_EQ(r[kFrames + 4], values[kFrames + 4] - 2 * values[kFrames + 3] + values[kFrames + 2]);
  // A linear ramp has zero second-order residuals after the first two.
  std::vector<int32_t> ramp(3 * kFrames);
  for (uint32_t i = 0; i < ramp.size(); ++i) ramp[i] = 5 + 3 * int32_t(i % kFrames);
  PredictResiduals(ramp.data(), kFrames, TemporalPrediction::kSecondOrder, r.data());
  for (uint32_t f = 2; f < kFrames; ++f) EXPECT_EQ(r[2 * kFrames + f], 0);
}

TEST(TemporalPredictionTest, UndoRejectsValuesOutOfRange) {
  const std::vector<int32_t> residuals = {100, 100, 100};  // F = 1
  std::vector<int32_t> values(3);
  EXPECT_TRUE(
      UndoPrediction(residuals.data(), 1, TemporalPrediction::kNone, 100, values.data()).ok());
  const std::vector<int32_t> huge = {0, 2147483647, 2147483647, 0, 0, 0};  // F = 2
  std::vector<int32_t> out(6);
  EXPECT_EQ(
      UndoPrediction(huge.data(), 2, TemporalPrediction::kFirstOrder, 1 << 20, out.data()).code(),
      StatusCode::kCorruptData);
}

TEST(BasisCodingTest, RoundTripsBitExactlyBetweenSentinels) {
  const Fixture f = MakeFixture(10, 12, 30, 9, 5);
  for (int bits : {2, 8, 16, 18, 24}) {
    const QuantizedBasis q =
        QuantizeBasis(f.pca.mean, f.pca.basis, bits, DefaultMeanStep(f.trajectories, f.num_frames))
            .value();
    for (PredictionChoice choice :
         {PredictionChoice::kBest, PredictionChoice::kNone, PredictionChoice::kFirstOrder,
          PredictionChoice::kSecondOrder}) {
      bitstream::ByteWriter out;
      out.WriteU32(kHeadMagic);
      const BasisCodingStats stats = EncodeBasis(q, {choice}, &out).value();
      out.WriteU32(kTailMagic);
      EXPECT_EQ(stats.total_bytes() + 8, out.size());
      EXPECT_EQ(stats.orders.size(), 9u);

      bitstream::ByteReader in(out.data(), out.size());
      ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
      const Result<QuantizedBasis> decoded = DecodeBasis(&in, q.layout);
      ASSERT_TRUE(decoded.ok()) << decoded.status().ToString() << " bits " << bits;
      EXPECT_EQ(decoded.value().mean, q.mean);
      EXPECT_EQ(decoded.value().basis, q.basis) << "bits " << bits << " choice " << int(choice);
      EXPECT_EQ(in.ReadU32().value(), kTailMagic);
      EXPECT_TRUE(in.AtEnd());
    }
  }
}

TEST(BasisCodingTest, RoundTripsExtremeValues) {
  constexpr uint32_t kFrames = 7;
  for (int bits : {kMinBasisBits, kMaxBasisBits}) {
    QuantizedBasis q;
    q.layout = BasisLayout{kFrames, 2, bits, 1e-3};
    const int32_t s = BasisScale(bits);
    q.mean.resize(3 * kFrames);
    q.basis.resize(2 * 3 * kFrames);
    for (size_t i = 0; i < q.mean.size(); ++i) q.mean[i] = (i % 2 ? 1 : -1) * kMaxMeanMagnitude;
    for (size_t i = 0; i < q.basis.size(); ++i)
      q.basis[i] = (i % 2 ? s : -s);  // residuals up to 4S
    for (PredictionChoice choice :
         {PredictionChoice::kNone, PredictionChoice::kSecondOrder, PredictionChoice::kBest}) {
      const std::vector<uint8_t> bytes = EncodeOrDie(q, choice);
      bitstream::ByteReader in(bytes.data(), bytes.size());
      const QuantizedBasis d = DecodeBasis(&in, q.layout).value();
      EXPECT_EQ(d.mean, q.mean);
      EXPECT_EQ(d.basis, q.basis);
      EXPECT_TRUE(in.AtEnd());
    }
  }
}

TEST(BasisCodingTest, RankZeroCodesOnlyTheMean) {
  const Fixture f = MakeFixture(5, 5, 6, 0, 1);
  const QuantizedBasis q = QuantizeBasis(f.pca.mean, f.pca.basis, 16, 1e-4).value();
  BasisCodingStats stats;
  const std::vector<uint8_t> bytes = EncodeOrDie(q, PredictionChoice::kBest, &stats);
  EXPECT_EQ(stats.basis_bytes, 4u);  // an empty range-coded stream
  bitstream::ByteReader in(bytes.data(), bytes.size());
  const QuantizedBasis d = DecodeBasis(&in, q.layout).value();
  EXPECT_EQ(d.mean, q.mean);
  EXPECT_TRUE(d.basis.empty());
  EXPECT_EQ(stats.BitsPerBasisValue(q.layout), 0.0);
}

TEST(BasisCodingTest, EveryTruncationFailsCleanly) {
  const Fixture f = MakeFixture(6, 6, 10, 4, 2);
  const QuantizedBasis q = QuantizeBasis(f.pca.mean, f.pca.basis, 12, 1e-4).value();
  const std::vector<uint8_t> bytes = EncodeOrDie(q, PredictionChoice::kBest);
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);  // ASan sees overreads
    bitstream::ByteReader in(prefix.data(), prefix.size());
    const Result<QuantizedBasis> d = DecodeBasis(&in, q.layout);
    ASSERT_FALSE(d.ok()) << n << "-byte prefix of " << bytes.size() << " decoded";
    EXPECT_EQ(d.status().code(), StatusCode::kTruncated) << n << ": " << d.status().ToString();
  }
}

TEST(BasisCodingTest, CorruptedBytesNeverCrashAndDecodeInRange) {
  const Fixture f = MakeFixture(6, 6, 10, 4, 2);
  const QuantizedBasis q = QuantizeBasis(f.pca.mean, f.pca.basis, 12, 1e-4).value();
  const std::vector<uint8_t> bytes = EncodeOrDie(q, PredictionChoice::kBest);
  std::mt19937 rng(4242);
  int rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> corrupt = bytes;
    corrupt[rng() % corrupt.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
    bitstream::ByteReader in(corrupt.data(), corrupt.size());
    const Result<QuantizedBasis> d = DecodeBasis(&in, q.layout);
    if (!d.ok()) {
      ++rejected;
      continue;
    }
    for (int32_t v : d.value().basis) ASSERT_LE(std::abs(v), BasisScale(12));
    for (int32_t v : d.value().mean) ASSERT_LE(std::abs(v), kMaxMeanMagnitude);
  }
  EXPECT_GT(rejected, 0);  // some flips must be detectable (e.g. out-of-range values)
}

TEST(BasisCodingTest, DecoderRejectsInvalidLayouts) {
  const std::vector<uint8_t> bytes(64, 0);
  for (const BasisLayout& layout :
       {BasisLayout{0, 1, 16, 1e-3}, BasisLayout{4, 13, 16, 1e-3}, BasisLayout{4, 2, 1, 1e-3},
        BasisLayout{4, 2, 25, 1e-3}, BasisLayout{4, 2, 16, 0.0},
        BasisLayout{4, 2, 16, std::nan("")}, BasisLayout{1u << 20, 3u << 20, 16, 1e-3}}) {
    bitstream::ByteReader in(bytes.data(), bytes.size());
    EXPECT_EQ(DecodeBasis(&in, layout).status().code(), StatusCode::kInvalidArgument);
  }
  QuantizedBasis mismatched;
  mismatched.layout = BasisLayout{4, 1, 16, 1e-3};
  mismatched.mean.resize(12);
  mismatched.basis.resize(11);
  bitstream::ByteWriter out;
  EXPECT_EQ(EncodeBasis(mismatched, {}, &out).status().code(), StatusCode::kInvalidArgument);
}

TEST(BasisCodingTest, SmoothVectorsChoosePredictionAndBestIsNoWorse) {
  const Fixture f = MakeFixture(12, 12, 60, 12, 3);
  QuantizedBasis q = QuantizeBasis(f.pca.mean, f.pca.basis, 16, 1e-4).value();
  // Replace the last vector by white noise: prediction would double its variance.
  std::mt19937 rng(9);
  std::uniform_int_distribution<int32_t> noise(-3000, 3000);
  int32_t* last = q.basis.data() + 11 * 180;
  for (int i = 0; i < 180; ++i) last[i] = noise(rng);
  BasisCodingStats best, none, first, second;
  EncodeOrDie(q, PredictionChoice::kBest, &best);
  EncodeOrDie(q, PredictionChoice::kNone, &none);
  EncodeOrDie(q, PredictionChoice::kFirstOrder, &first);
  EncodeOrDie(q, PredictionChoice::kSecondOrder, &second);
  EXPECT_NE(best.orders[0], TemporalPrediction::kNone);  // the smoothest principal trajectory
  EXPECT_NE(best.mean_order, TemporalPrediction::kNone);
  EXPECT_EQ(best.orders[11], TemporalPrediction::kNone);
  EXPECT_EQ(none.order_counts[0], 12);
  EXPECT_EQ(second.order_counts[2], 12);
  for (const BasisCodingStats* forced : {&none, &first, &second}) {
    EXPECT_LE(best.basis_bytes, forced->basis_bytes);
  }
  EXPECT_LT(best.basis_bytes, none.basis_bytes * 0.9);
  EXPECT_GT(best.order_bits, 0.0);
}

TEST(BasisCodingTest, EncodingIsDeterministic) {
  const Fixture f = MakeFixture(8, 8, 20, 6, 4);
  const QuantizedBasis q = QuantizeBasis(f.pca.mean, f.pca.basis, 16, 1e-4).value();
  EXPECT_EQ(EncodeOrDie(q, PredictionChoice::kBest), EncodeOrDie(q, PredictionChoice::kBest));
}

// The encoder's C is computed against the dequantized mean and basis, so the decoder, which has
// only those, reconstructs exactly what the encoder evaluated.
TEST(BasisCodingTest, CoefficientsAgainstDequantizedBasisAgreeOnBothSides) {
  const Fixture f = MakeFixture(12, 12, 30, 10, 6);
  const QuantizedBasis q =
      QuantizeBasis(f.pca.mean, f.pca.basis, 10, DefaultMeanStep(f.trajectories, f.num_frames))
          .value();
  const Eigen::VectorXd mean_hat = DequantizeMean(q);
  const Eigen::MatrixXd basis_hat = DequantizeBasis(q);
  const Eigen::MatrixXd c = ProjectOnBasis(f.trajectories, mean_hat, basis_hat).value();

  const std::vector<uint8_t> bytes = EncodeOrDie(q, PredictionChoice::kBest);
  bitstream::ByteReader in(bytes.data(), bytes.size());
  const QuantizedBasis d = DecodeBasis(&in, q.layout).value();
  EXPECT_TRUE(DequantizeBasis(d) == basis_hat);  // bit-identical doubles
  EXPECT_TRUE(DequantizeMean(d) == mean_hat);

  const double kg_exact =
      KgError(f.trajectories, ReconstructTrajectories(f.pca.mean, f.pca.basis, f.pca.coefficients));
  const double kg_ls = KgError(f.trajectories, ReconstructTrajectories(mean_hat, basis_hat, c));
  // Naive: the unquantized C on the quantized basis.
  const double kg_naive =
      KgError(f.trajectories, ReconstructTrajectories(mean_hat, basis_hat, f.pca.coefficients));
  EXPECT_LE(kg_ls, kg_naive);
  EXPECT_LT(kg_ls, kg_exact * 1.5 + 0.05);
}

// Real data: predicted basis coding against the same integers coded without prediction.
class BasisCodingDatasetTest : public ::testing::TestWithParam<const char*> {};

TEST_P(BasisCodingDatasetTest, PredictionSavesAtLeastEightPercentAt18Bits) {
  const std::string name = GetParam();
  const auto dir = ddc::testing::UnpackedSequenceDir(name);
  if (!dir) GTEST_SKIP() << ddc::testing::MissingSequenceMessage(name);
  const AnimatedMesh a = ReadAnimationFolder(*dir).value().animation;
  const Eigen::MatrixXd t = BuildTrajectoryMatrix(a).value();
  PcaOptions options;
  options.rank = RankChoice::Explicit(55);
  const PcaResult pca = ComputePca(t, options).value();
  const QuantizedBasis q =
      QuantizeBasis(pca.mean, pca.basis, 18, DefaultMeanStep(t, a.num_frames)).value();
  BasisCodingStats predicted, plain;
  const std::vector<uint8_t> bytes = EncodeOrDie(q, PredictionChoice::kBest, &predicted);
  EncodeOrDie(q, PredictionChoice::kNone, &plain);
  const double with = predicted.BitsPerBasisValue(q.layout);
  const double without = plain.BitsPerBasisValue(q.layout);
  RecordProperty("bits_per_basis_value_predicted", std::to_string(with));
  RecordProperty("bits_per_basis_value_unpredicted", std::to_string(without));
  EXPECT_LE(with, 0.92 * without) << name << ": " << with << " vs " << without << " bits/value";
  bitstream::ByteReader in(bytes.data(), bytes.size());
  const QuantizedBasis d = DecodeBasis(&in, q.layout).value();
  EXPECT_EQ(d.basis, q.basis);
  EXPECT_EQ(d.mean, q.mean);
}

INSTANTIATE_TEST_SUITE_P(Sequences, BasisCodingDatasetTest,
                         ::testing::Values("samba", "chickenCrossing"));

}  // namespace
}  // namespace ddc::pca
