// SPDX-License-Identifier: Apache-2.0
// Encode and EncodeToTarget on views give the bytes of the AnimatedMesh overloads, including
// for a view into part of a larger caller buffer (frames 10..19 of 30, as numpy slicing gives).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"
#include "ddcodec/rate_control.h"
#include "tests/support/procedural_fixture.h"

namespace ddc {
namespace {

using ddc::testing::Procedural;

// An AnimatedMesh holding frames [first, first + count) of `whole`, as a caller would copy them.
AnimatedMesh FramesOf(const AnimatedMesh& whole, uint32_t first, uint32_t count) {
  AnimatedMesh part;
  part.num_vertices = whole.num_vertices;
  part.num_frames = count;
  part.triangles = whole.triangles;
  part.positions.assign(whole.frame(first),
                        whole.frame(first) + size_t{count} * whole.num_vertices * 3);
  return part;
}

std::vector<uint8_t> BytesOrDie(Result<EncodedStream> stream) {
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  return stream.ok() ? std::move(stream).value().bytes : std::vector<uint8_t>();
}

TEST(EncodeViewTest, SameBytesAsTheMesh) {
  const AnimatedMesh tube = Procedural(ProceduralKind::kTube, 20, 10, /*seed=*/5);
  for (const LaplacianKind kind : {LaplacianKind::kDd, LaplacianKind::kMeanValueAverage}) {
    for (const OrderMode keep_order : {OrderMode::kAll, OrderMode::kVertices, OrderMode::kNone}) {
      EncoderOptions options;
      options.laplacian = kind;
      options.keep_order = keep_order;
      const std::vector<uint8_t> from_view = BytesOrDie(Encode(ViewOf(tube), options));
      ASSERT_FALSE(from_view.empty());
      EXPECT_EQ(from_view, BytesOrDie(Encode(tube, options)))
          << LaplacianKindName(kind) << " keep order " << OrderModeName(keep_order);
      EXPECT_EQ(from_view, BytesOrDie(Encode(AnimatedMesh(tube), options)));
    }
  }
}

TEST(EncodeViewTest, FrameNamesComeThroughTheView) {
  AnimatedMesh cloth = Procedural(ProceduralKind::kCloth, 6, 6, /*seed=*/5);
  for (uint32_t f = 0; f < cloth.num_frames; ++f)
    cloth.frame_names.push_back("f" + std::to_string(f));
  const std::vector<uint8_t> named = BytesOrDie(Encode(ViewOf(cloth), EncoderOptions()));
  EXPECT_EQ(named, BytesOrDie(Encode(cloth, EncoderOptions())));
  AnimationView unnamed = ViewOf(cloth);
  unnamed.frame_names = nullptr;
  cloth.frame_names.clear();
  EXPECT_EQ(BytesOrDie(Encode(unnamed, EncoderOptions())),
            BytesOrDie(Encode(cloth, EncoderOptions())));
  EXPECT_NE(named, BytesOrDie(Encode(unnamed, EncoderOptions())));
}

TEST(EncodeViewTest, ViewIntoALargerBufferEncodesLikeAMeshOfThoseFrames) {
  const AnimatedMesh whole = Procedural(ProceduralKind::kTwoComponent, 30, 9, /*seed=*/5);
  // Triangles from a buffer of their own too, as a caller's separate faces array would be.
  const std::vector<uint32_t> faces = whole.triangles;
  AnimationView middle;
  middle.num_vertices = whole.num_vertices;
  middle.num_frames = 10;
  middle.triangles = faces.data();
  middle.num_triangles = faces.size() / 3;
  middle.positions = whole.frame(10);
  EXPECT_EQ(BytesOrDie(Encode(middle, EncoderOptions())),
            BytesOrDie(Encode(FramesOf(whole, 10, 10), EncoderOptions())));
}

TEST(EncodeViewTest, EncodeToTargetGivesTheMeshResult) {
  const AnimatedMesh tube = Procedural(ProceduralKind::kTube, 24, 10, /*seed=*/5);
  RateControlOptions rc;
  rc.target = RateMeasure::kBpfv;
  rc.value = 3.0;
  rc.effort = 0;
  const Result<RateControlResult> from_mesh = EncodeToTarget(tube, EncoderOptions(), rc);
  const Result<RateControlResult> from_view = EncodeToTarget(ViewOf(tube), EncoderOptions(), rc);
  ASSERT_TRUE(from_mesh.ok()) << from_mesh.status().ToString();
  ASSERT_TRUE(from_view.ok()) << from_view.status().ToString();
  EXPECT_EQ(from_view.value().stream.bytes, from_mesh.value().stream.bytes);
  EXPECT_EQ(from_view.value().trials.size(), from_mesh.value().trials.size());
  EXPECT_EQ(from_view.value().quality.kg, from_mesh.value().quality.kg);
  EXPECT_EQ(from_view.value().quality.sted, from_mesh.value().quality.sted);

  // A STED target decodes and compares on every trial: through the view as well.
  rc.target = RateMeasure::kSted;
  rc.value = 0.05;
  const AnimatedMesh part = FramesOf(tube, 4, 12);
  AnimationView middle = ViewOf(tube);
  middle.num_frames = 12;
  middle.positions = tube.frame(4);
  const Result<RateControlResult> sted_mesh = EncodeToTarget(part, EncoderOptions(), rc);
  const Result<RateControlResult> sted_view = EncodeToTarget(middle, EncoderOptions(), rc);
  ASSERT_TRUE(sted_mesh.ok()) << sted_mesh.status().ToString();
  ASSERT_TRUE(sted_view.ok()) << sted_view.status().ToString();
  EXPECT_EQ(sted_view.value().stream.bytes, sted_mesh.value().stream.bytes);
  EXPECT_EQ(sted_view.value().quality.sted, sted_mesh.value().quality.sted);
}

}  // namespace
}  // namespace ddc
