// SPDX-License-Identifier: Apache-2.0
#include "base/bounding_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace ddc {
namespace {

TEST(BoundingBoxTest, DiagonalOfABox) {
  const std::vector<float> xyz = {0, 0, 0, 3, 0, 0, 0, 4, 0, 1, 1, 12};
  EXPECT_EQ(BoundingBoxDiagonal(xyz.data(), 4), 13.0);  // sqrt(9 + 16 + 144)
}

TEST(BoundingBoxTest, OnlyIncludedPointsCount) {
  const std::vector<float> xyz = {0, 0, 0, 1000, 1000, 1000, 3, 4, 0};
  const std::vector<uint8_t> include = {1, 0, 1};
  EXPECT_EQ(BoundingBoxDiagonal(xyz.data(), 3, include.data()), 5.0);
  const std::vector<uint8_t> none = {0, 0, 0};
  EXPECT_EQ(BoundingBoxDiagonal(xyz.data(), 3, none.data()), 0.0);
  EXPECT_EQ(BoundingBoxDiagonal(xyz.data(), 0), 0.0);
}

// The encoder's steps derive from this value, so its rounding is pinned: the extents are
// computed in double from the floats and summed as (dx² + dy²) + dz².
TEST(BoundingBoxTest, SumsTheSquaredExtentsInAFixedOrder) {
  const std::vector<float> xyz = {-0.1f, 0.3f, 1e-3f, 0.7f, -2.9f, 5.5f, 0.2f, 0.1f, -1.25f};
  const double dx = double{0.7f} - double{-0.1f};
  const double dy = double{0.3f} - double{-2.9f};
  const double dz = double{5.5f} - double{-1.25f};
  const double expected = std::sqrt(dx * dx + dy * dy + dz * dz);
  EXPECT_EQ(BoundingBoxDiagonal(xyz.data(), 3), expected);
}

}  // namespace
}  // namespace ddc
