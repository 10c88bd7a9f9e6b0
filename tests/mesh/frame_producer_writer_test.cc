// SPDX-License-Identifier: Apache-2.0
// WriteAnimationFolder with frames produced on demand: the same folder as from memory, and
// nothing left behind when the producer fails or produces a non-finite coordinate.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::ListDir;
using mesh::test::TempDir;

AnimatedMesh Tube() {
  ProceduralOptions options;
  options.frames = 9;
  options.seed = 3;
  return MakeProceduralAnimation(ProceduralKind::kTube, options).value();
}

FrameProducer CopyFrom(const AnimatedMesh& animation, std::atomic<int>* calls = nullptr) {
  return [&animation, calls](uint32_t f, float* positions) {
    if (calls != nullptr) ++*calls;
    std::copy_n(animation.frame(f), size_t{animation.num_vertices} * 3, positions);
    return OkStatus();
  };
}

TEST(FrameProducerWriterTest, WritesTheSameFolderAsTheInMemoryOverloadCallingEachFrameOnce) {
  const AnimatedMesh animation = Tube();
  TempDir dir;
  std::atomic<int> calls{0};
  WriteOptions options;
  options.threads = 2;
  ASSERT_TRUE(WriteAnimationFolder(animation.num_vertices, animation.num_frames,
                                   animation.triangles, animation.frame_names, {},
                                   CopyFrom(animation, &calls), dir.Sub("produced"),
                                   MeshFormat::kPlyBinaryLittleEndian, options)
                  .ok());
  EXPECT_EQ(calls.load(), static_cast<int>(animation.num_frames));
  ASSERT_TRUE(
      WriteAnimationFolder(animation, dir.Sub("memory"), MeshFormat::kPlyBinaryLittleEndian).ok());
  EXPECT_EQ(ListDir(dir.Sub("produced")), ListDir(dir.Sub("memory")));
  const Result<AnimationReadResult> back = ReadAnimationFolder(dir.Sub("produced"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back.value().animation.positions, animation.positions);
  EXPECT_EQ(back.value().animation.triangles, animation.triangles);
}

TEST(FrameProducerWriterTest, ProducerErrorAbortsAndLeavesNothing) {
  const AnimatedMesh animation = Tube();
  TempDir dir;
  const FrameProducer failing = [&animation](uint32_t f, float* positions) {
    if (f == 5) return Status(StatusCode::kCorruptData, "frame 5 is damaged");
    std::copy_n(animation.frame(f), size_t{animation.num_vertices} * 3, positions);
    return OkStatus();
  };
  const Status status =
      WriteAnimationFolder(animation.num_vertices, animation.num_frames, animation.triangles, {},
                           {}, failing, dir.Sub("out"), MeshFormat::kObj);
  EXPECT_EQ(status.code(), StatusCode::kCorruptData);
  EXPECT_NE(status.message().find("frame 5 is damaged"), std::string::npos) << status.message();
  EXPECT_TRUE(ListDir(dir.path()).empty());
}

TEST(FrameProducerWriterTest, NonFiniteProducedCoordinateIsRejectedNamingFrameAndVertex) {
  const AnimatedMesh animation = Tube();
  TempDir dir;
  const FrameProducer nan_in_frame_2 = [&animation](uint32_t f, float* positions) {
    std::copy_n(animation.frame(f), size_t{animation.num_vertices} * 3, positions);
    if (f == 2) positions[3 * 4 + 1] = std::numeric_limits<float>::quiet_NaN();
    return OkStatus();
  };
  const Status status =
      WriteAnimationFolder(animation.num_vertices, animation.num_frames, animation.triangles, {},
                           {}, nan_in_frame_2, dir.Sub("out"), MeshFormat::kOff);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("frame 2, vertex 4"), std::string::npos) << status.message();
  EXPECT_TRUE(ListDir(dir.path()).empty());
}

TEST(FrameProducerWriterTest, RejectsBadLayoutsBeforeProducingAnything) {
  const AnimatedMesh animation = Tube();
  TempDir dir;
  std::atomic<int> calls{0};
  const FrameProducer produce = CopyFrom(animation, &calls);
  std::vector<uint32_t> bad_triangles = animation.triangles;
  bad_triangles[4] = animation.num_vertices;  // out of range
  EXPECT_EQ(WriteAnimationFolder(animation.num_vertices, animation.num_frames, bad_triangles, {},
                                 {}, produce, dir.Sub("a"), MeshFormat::kObj)
                .code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(WriteAnimationFolder(animation.num_vertices, animation.num_frames, animation.triangles,
                                 {"only-one-name"}, {}, produce, dir.Sub("b"), MeshFormat::kObj)
                .code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(WriteAnimationFolder(animation.num_vertices, 0, animation.triangles, {}, {}, produce,
                                 dir.Sub("c"), MeshFormat::kObj)
                .code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(calls.load(), 0);
  EXPECT_TRUE(ListDir(dir.path()).empty());
}

}  // namespace
}  // namespace ddc
