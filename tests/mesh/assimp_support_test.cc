// SPDX-License-Identifier: Apache-2.0
// HasAssimpSupport and IsAssimpPath in every build; without Assimp (DDC_WITH_ASSIMP=OFF),
// ReadAssimpAnimation explains instead of reading. DDC_TEST_WITH_ASSIMP is set by
// tests/mesh/CMakeLists.txt from the option.
#include <gtest/gtest.h>

#include <string>

#include "ddcodec/animation_io.h"

namespace ddc {
namespace {

TEST(AssimpSupport, MatchesTheBuildOption) {
  EXPECT_EQ(HasAssimpSupport(), DDC_TEST_WITH_ASSIMP != 0);
  // The routing does not depend on the option: without Assimp the reader says why.
  EXPECT_TRUE(IsAssimpPath("walk.fbx"));
  EXPECT_FALSE(IsAssimpPath("walk.glb"));
  if (HasAssimpSupport()) return;
  auto r = ReadAssimpAnimation("walk.fbx");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("walk.fbx: this ddcodec was built without Assimp"),
            std::string::npos)
      << r.status().message();
}

}  // namespace
}  // namespace ddc
