// SPDX-License-Identifier: Apache-2.0
// Round trips on the five shared sequences (../shared/datasets; skipped visibly when absent).
// The first frames only, so the suite stays fast, also under the sanitizers.
#include <gtest/gtest.h>

#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "tests/support/test_paths.h"

namespace ddc {
namespace {

constexpr uint32_t kFrames = 12;

AnimatedMesh FirstFrames(AnimatedMesh animation, uint32_t frames) {
  animation.num_frames = std::min(animation.num_frames, frames);
  animation.positions.resize(size_t{animation.num_frames} * animation.num_vertices * 3);
  if (!animation.frame_names.empty()) animation.frame_names.resize(animation.num_frames);
  return animation;
}

class CodecDatasetTest : public ::testing::TestWithParam<const char*> {};

TEST_P(CodecDatasetTest, EveryKindRoundTripsAndFullRankIsNearlyLossless) {
  const auto dir = ddc::testing::UnpackedSequenceDir(GetParam());
  if (!dir) GTEST_SKIP() << ddc::testing::MissingSequenceMessage(GetParam());
  const auto read = ReadAnimationFolder(*dir);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh animation = FirstFrames(read.value().animation, kFrames);
  for (LaplacianKind kind :
       {LaplacianKind::kDd, LaplacianKind::kDdAsymmetric, LaplacianKind::kMeanValueAverage,
        LaplacianKind::kCotanAverage, LaplacianKind::kTutte, LaplacianKind::kKirchhoff}) {
    SCOPED_TRACE(LaplacianKindName(kind));
    EncoderOptions options;
    options.laplacian = kind;
    options.basis_size = 3 * kFrames;  // full rank
    options.basis_bits = 24;
    options.delta_bits = 22;
    options.weight_bits = 16;
    options.average_frame_bits = 20;
    const auto stream = Encode(animation, options);
    ASSERT_TRUE(stream.ok()) << stream.status().ToString();
    const auto decoded = Decode(stream.value().bytes.data(), stream.value().bytes.size());
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    // The default order mode keeps the vertices; the faces come in the coder's order.
    ASSERT_EQ(options.keep_order, OrderMode::kVertices);
    ASSERT_FALSE(FindUnmatchedTriangle(decoded.value().triangles.data(),
                                       decoded.value().num_triangles(), animation.triangles.data(),
                                       animation.num_triangles())
                     .found);
    EXPECT_EQ(decoded.value().frame_names, animation.frame_names);
    const auto quality = CompareAnimations(animation, decoded.value());
    ASSERT_TRUE(quality.ok()) << quality.status().ToString();
    EXPECT_LT(quality.value().kg, 0.01);
    EXPECT_NEAR(stream.value().stats.kg, quality.value().kg, 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedSequences, CodecDatasetTest,
                         ::testing::Values("chickenCrossing", "pcow", "pdance", "samba",
                                           "horse-gallop"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) c = (c == '-') ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace ddc
