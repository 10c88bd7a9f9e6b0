// SPDX-License-Identifier: Apache-2.0
// The five shared sequences (archives in ../shared/datasets) read with the vertex, triangle and
// frame counts their distribution documents (restated in the tests below); chicken has 41
// components. Skips visibly when they are absent.
#include <gtest/gtest.h>

#include <string>

#include "ddcodec/animation_io.h"
#include "tests/support/test_paths.h"

namespace ddc {
namespace {

struct Sequence {
  const char* name;
  uint32_t vertices;
  uint64_t triangles;
  uint32_t frames;
  const char* first_frame;
  const char* last_frame;
  uint32_t components;  // 0: not asserted
};

void CheckSequence(const Sequence& s) {
  const auto dir = testing::UnpackedSequenceDir(s.name);
  if (!dir) GTEST_SKIP() << testing::MissingSequenceMessage(s.name);
  const Result<AnimationReadResult> read = ReadAnimationFolder(*dir);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  const MeshReport& r = read.value().report;
  EXPECT_EQ(a.num_vertices, s.vertices);
  EXPECT_EQ(a.num_triangles(), s.triangles);
  EXPECT_EQ(a.num_frames, s.frames);
  EXPECT_EQ(r.num_vertices, s.vertices);
  EXPECT_EQ(r.num_triangles, s.triangles);
  EXPECT_EQ(r.num_frames, s.frames);
  ASSERT_EQ(a.frame_names.size(), s.frames);
  EXPECT_EQ(a.frame_names.front(), s.first_frame);
  EXPECT_EQ(a.frame_names.back(), s.last_frame);
  EXPECT_GE(r.num_components, 1u);
  if (s.components != 0) {
    EXPECT_EQ(r.num_components, s.components);
  }
  EXPECT_TRUE(ValidateAnimation(a).ok());
  std::printf(
      "%s: V=%u T=%llu F=%u components=%u boundary=%llu non-manifold=%llu degenerate=%llu\n",
      s.name, r.num_vertices, static_cast<unsigned long long>(r.num_triangles), r.num_frames,
      r.num_components, static_cast<unsigned long long>(r.num_boundary_edges),
      static_cast<unsigned long long>(r.num_non_manifold_edges),
      static_cast<unsigned long long>(r.num_degenerate_triangles));
}

TEST(DatasetTest, ReadsChickenCrossingWith41Components) {
  CheckSequence({"chickenCrossing", 3030, 5664, 400, "1", "400", 41});
}
TEST(DatasetTest, ReadsPcow) { CheckSequence({"pcow", 2904, 5804, 204, "1", "204", 0}); }
TEST(DatasetTest, ReadsPdance) { CheckSequence({"pdance", 7061, 14118, 201, "1", "201", 0}); }
TEST(DatasetTest, ReadsSamba) {
  CheckSequence({"samba", 9971, 19938, 175, "mesh_0000", "mesh_0174", 0});
}
TEST(DatasetTest, ReadsHorseGallop) {
  CheckSequence({"horse-gallop", 8431, 16843, 48, "0001", "0048", 0});
}

}  // namespace
}  // namespace ddc
