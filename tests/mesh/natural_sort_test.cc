// SPDX-License-Identifier: Apache-2.0
#include "base/natural_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc::mesh {
namespace {

using base::NaturalCompare;

TEST(NaturalSortTest, ComparesDigitRunsByValue) {
  EXPECT_LT(NaturalCompare("2", "10"), 0);
  EXPECT_GT(NaturalCompare("10", "2"), 0);
  EXPECT_LT(NaturalCompare("frame9", "frame10"), 0);
  EXPECT_LT(NaturalCompare("a2b10", "a10b2"), 0);
  EXPECT_LT(NaturalCompare("a", "a0"), 0);
  EXPECT_LT(NaturalCompare("abc", "abd"), 0);
  EXPECT_EQ(NaturalCompare("mesh_0007", "mesh_0007"), 0);
  // Longer than any integer type: still by value.
  EXPECT_LT(NaturalCompare("99999999999999999999999", "100000000000000000000000"), 0);
}

TEST(NaturalSortTest, BreaksZeroPaddingTiesBytewise) {
  EXPECT_NE(NaturalCompare("01", "1"), 0);
  EXPECT_LT(NaturalCompare("01", "1"), 0);
  EXPECT_GT(NaturalCompare("1", "01"), 0);
  EXPECT_LT(NaturalCompare("01", "2"), 0);  // value first, padding only breaks ties
}

TEST(NaturalSortTest, SortsTypicalFrameNames) {
  std::vector<std::string> names = {"10", "1", "100", "2", "9", "11"};
  std::sort(names.begin(), names.end(), NaturalLess);
  EXPECT_EQ(names, (std::vector<std::string>{"1", "2", "9", "10", "11", "100"}));
  std::vector<std::string> padded = {"mesh_0010", "mesh_0002", "mesh_0000", "mesh_0001"};
  std::sort(padded.begin(), padded.end(), NaturalLess);
  EXPECT_EQ(padded, (std::vector<std::string>{"mesh_0000", "mesh_0001", "mesh_0002", "mesh_0010"}));
}

TEST(NaturalSortTest, IsAStrictTotalOrder) {
  // Antisymmetry and transitivity on random names built from a small alphabet.
  std::mt19937 rng(2024);
  const std::string alphabet = "0019a_b.";
  std::vector<std::string> names(300);
  for (std::string& name : names) {
    const int length = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < length; ++i) name += alphabet[rng() % alphabet.size()];
  }
  for (const std::string& a : names) {
    for (const std::string& b : names) {
      const int ab = NaturalCompare(a, b);
      const int ba = NaturalCompare(b, a);
      ASSERT_EQ(ab == 0, a == b) << a << " vs " << b;
      ASSERT_EQ(ab<0, ba> 0) << a << " vs " << b;
    }
  }
  for (int trial = 0; trial < 200000; ++trial) {
    const std::string& a = names[rng() % names.size()];
    const std::string& b = names[rng() % names.size()];
    const std::string& c = names[rng() % names.size()];
    if (NaturalCompare(a, b) < 0 && NaturalCompare(b, c) < 0) {
      ASSERT_LT(NaturalCompare(a, c), 0) << a << " < " << b << " < " << c;
    }
  }
}

TEST(NaturalSortTest, ReaderOrdersFramesNaturally) {
  // Frame k is the square lifted to z = k; files named without padding.
  test::TempDir dir;
  for (int k : {10, 2, 1, 20, 3}) {
    const std::string z = std::to_string(k);
    test::WriteFile(dir.Sub(std::to_string(k) + ".obj"),
                    "v 0 0 " + z + "\nv 1 0 " + z + "\nv 0 1 " + z + "\nf 1 2 3\n");
  }
  const Result<AnimationReadResult> read = ReadAnimationFolder(dir.path());
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(a.frame_names, (std::vector<std::string>{"1", "2", "3", "10", "20"}));
  const float expected_z[] = {1, 2, 3, 10, 20};
  for (uint32_t f = 0; f < a.num_frames; ++f) EXPECT_EQ(a.frame(f)[2], expected_z[f]) << f;
}

}  // namespace
}  // namespace ddc::mesh
