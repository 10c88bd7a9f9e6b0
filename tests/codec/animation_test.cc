// SPDX-License-Identifier: Apache-2.0
// ValidateAnimation on meshes and on views (the same rules and messages, plus null arrays),
// ViewOf, and that AnimatedMesh arguments keep choosing the AnimatedMesh overloads.
#include "ddcodec/animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/rate_control.h"

namespace ddc {
namespace {

AnimatedMesh TwoFrameTriangle() {
  AnimatedMesh a;
  a.num_vertices = 3;
  a.num_frames = 2;
  a.triangles = {0, 1, 2};
  a.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0,   // frame 0
                 0, 0, 1, 1, 0, 1, 0, 1, 1};  // frame 1
  return a;
}

TEST(ValidateAnimationTest, AcceptsConsistentAnimation) {
  EXPECT_TRUE(ValidateAnimation(TwoFrameTriangle()).ok());
}

TEST(ValidateAnimationTest, NamesFrameAndVertexOfNaN) {
  AnimatedMesh a = TwoFrameTriangle();
  a.frame(1)[2 * 3 + 1] = std::numeric_limits<float>::quiet_NaN();
  const Status s = ValidateAnimation(a);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "frame 1, vertex 2: coordinate is NaN");
}

TEST(ValidateAnimationTest, RejectsOutOfRangeIndexAndSizeMismatch) {
  AnimatedMesh a = TwoFrameTriangle();
  a.triangles[2] = 3;
  EXPECT_NE(ValidateAnimation(a).message().find("vertex index 3 out of range"), std::string::npos);
  a = TwoFrameTriangle();
  a.positions.pop_back();
  EXPECT_EQ(ValidateAnimation(a).code(), StatusCode::kInvalidArgument);
  a = TwoFrameTriangle();
  a.frame_names = {"only-one"};
  EXPECT_EQ(ValidateAnimation(a).code(), StatusCode::kInvalidArgument);
  a = TwoFrameTriangle();
  a.triangles.clear();
  EXPECT_EQ(ValidateAnimation(a).message(), "animation has no triangles");
}

// A view never comes from an AnimatedMesh implicitly (ViewOf is the only way), so overload
// resolution on an AnimatedMesh argument cannot be ambiguous or pick the view.
static_assert(!std::is_convertible_v<AnimatedMesh, AnimationView>);
static_assert(std::is_same_v<decltype(Encode(std::declval<const AnimatedMesh&>(), {})),
                             Result<EncodedStream>>);
static_assert(std::is_same_v<decltype(CompareAnimations(std::declval<const AnimatedMesh&>(),
                                                        std::declval<const AnimatedMesh&>(), {})),
                             Result<QualityReport>>);
static_assert(std::is_same_v<decltype(EncodeToTarget(std::declval<const AnimatedMesh&>(), {}, {})),
                             Result<RateControlResult>>);
// A braced mesh with its vectors cannot be a view (a vector is no pointer), so it picks the
// AnimatedMesh overload too. (An empty `{}` matches both aggregates: ambiguous, a compile error.)
static_assert(std::is_same_v<decltype(ValidateAnimation({3u, 1u, {0, 1, 2}, {0.f}})), Status>);

TEST(AnimationViewTest, ViewOfPointsAtTheMeshArrays) {
  const AnimatedMesh a = TwoFrameTriangle();
  const AnimationView view = ViewOf(a);
  EXPECT_EQ(view.num_vertices, 3u);
  EXPECT_EQ(view.num_frames, 2u);
  EXPECT_EQ(view.num_triangles, 1u);
  EXPECT_EQ(view.triangles, a.triangles.data());
  EXPECT_EQ(view.positions, a.positions.data());
  EXPECT_EQ(view.frame_names, &a.frame_names);
  EXPECT_EQ(view.frame_times, &a.frame_times);
  EXPECT_EQ(view.frame(1), a.frame(1));
}

TEST(AnimationViewTest, ValidatesLikeTheMesh) {
  AnimatedMesh a = TwoFrameTriangle();
  EXPECT_TRUE(ValidateAnimation(ViewOf(a)).ok());
  a.frame(1)[2 * 3 + 1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(ValidateAnimation(ViewOf(a)).message(), "frame 1, vertex 2: coordinate is NaN");
  EXPECT_EQ(ValidateAnimation(ViewOf(a)).message(), ValidateAnimation(a).message());
  a = TwoFrameTriangle();
  a.triangles[2] = 3;
  EXPECT_EQ(ValidateAnimation(ViewOf(a)).message(), ValidateAnimation(a).message());
  a = TwoFrameTriangle();
  a.frame_names = {"only-one"};
  EXPECT_EQ(ValidateAnimation(ViewOf(a)).message(), "1 frame names for 2 frames");
  AnimationView view = ViewOf(TwoFrameTriangle());
  view.num_vertices = 0;
  EXPECT_EQ(ValidateAnimation(view).message(), "animation has no vertices");
}

TEST(AnimationTest, FrameTimesAreOnePerFrameFiniteAndIncreasing) {
  AnimatedMesh a = TwoFrameTriangle();
  a.frame_times = {0.5, 0.75};
  EXPECT_TRUE(ValidateAnimation(a).ok());
  a.frame_times = {};
  EXPECT_TRUE(ValidateAnimation(a).ok());
  a.frame_times = {0.5};
  EXPECT_EQ(ValidateAnimation(a).message(), "1 frame times for 2 frames");
  a.frame_times = {0.5, 0.5};
  EXPECT_EQ(ValidateAnimation(a).message(),
            "frame 1: time 0.5 s is not after frame 0's 0.5 s (times must increase)");
  a.frame_times = {0.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(ValidateAnimation(a).message(), "frame 1: time is not finite");
  a.frame_times = {std::numeric_limits<double>::quiet_NaN(), 1.0};
  EXPECT_EQ(ValidateAnimation(ViewOf(a)).message(), "frame 0: time is not finite");
  const AnimatedMesh timeless = TwoFrameTriangle();
  AnimationView view = ViewOf(timeless);
  view.frame_times = nullptr;
  EXPECT_TRUE(ValidateAnimation(view).ok());
}

TEST(AnimationViewTest, RejectsNullArraysAndNamesThem) {
  const AnimatedMesh a = TwoFrameTriangle();
  AnimationView view = ViewOf(a);
  view.positions = nullptr;
  Status s = ValidateAnimation(view);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "positions is null for 2 frames x 3 vertices");
  view = ViewOf(a);
  view.triangles = nullptr;
  s = ValidateAnimation(view);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "triangles is null for 1 triangles");
  view = ViewOf(a);
  view.num_triangles = 0;
  EXPECT_EQ(ValidateAnimation(view).message(), "animation has no triangles");
  // The entry points refuse them too, before reading anything.
  view = ViewOf(a);
  view.positions = nullptr;
  EXPECT_EQ(Encode(view, EncoderOptions()).status().message(),
            "positions is null for 2 frames x 3 vertices");
  EXPECT_EQ(CompareAnimations(ViewOf(a), view).status().message(),
            "distorted: positions is null for 2 frames x 3 vertices");
  EXPECT_EQ(EncodeToTarget(view, EncoderOptions(), RateControlOptions()).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(AnimationViewTest, NullFrameNamesMeanNone) {
  const AnimatedMesh a = TwoFrameTriangle();
  AnimationView view = ViewOf(a);
  view.frame_names = nullptr;
  EXPECT_TRUE(ValidateAnimation(view).ok());
}

// The AnimatedMesh overloads still check what only a mesh can get wrong, with today's
// messages, before they look at the mesh through a view.
TEST(AnimationViewTest, MeshOverloadsStillCheckVectorSizes) {
  AnimatedMesh a = TwoFrameTriangle();
  a.positions.pop_back();
  const std::string expected = "positions hold 17 floats, expected frames x vertices x 3 = 18";
  EXPECT_EQ(ValidateAnimation(a).message(), expected);
  EXPECT_EQ(Encode(a, EncoderOptions()).status().message(), expected);
  EXPECT_EQ(CompareAnimations(TwoFrameTriangle(), a).status().message(), "distorted: " + expected);
  EXPECT_EQ(EncodeToTarget(a, EncoderOptions(), RateControlOptions()).status().message(), expected);
  a = TwoFrameTriangle();
  a.triangles.push_back(0);
  EXPECT_EQ(Encode(std::move(a), EncoderOptions()).status().message(),
            "triangle index count 4 is not a multiple of 3");
}

}  // namespace
}  // namespace ddc
