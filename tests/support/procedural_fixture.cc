// SPDX-License-Identifier: Apache-2.0
#include "tests/support/procedural_fixture.h"

#include <gtest/gtest.h>

#include <utility>

namespace ddc::testing {

AnimatedMesh Procedural(ProceduralKind kind, uint32_t frames, uint32_t resolution, uint64_t seed) {
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = resolution;
  options.seed = seed;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(kind, options);
  EXPECT_TRUE(animation.ok()) << animation.status().ToString();
  return animation.ok() ? std::move(animation).value() : AnimatedMesh();
}

}  // namespace ddc::testing
