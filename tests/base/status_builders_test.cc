// SPDX-License-Identifier: Apache-2.0
#include "base/status_builders.h"

#include <gtest/gtest.h>

namespace ddc {
namespace {

TEST(StatusBuildersTest, EachBuilderGivesItsCodeAndKeepsTheMessage) {
  const Status invalid = InvalidArgument("frame 3: coordinate is NaN");
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(invalid.message(), "frame 3: coordinate is NaN");
  EXPECT_EQ(IoError("cannot write x").code(), StatusCode::kIoError);
  EXPECT_EQ(NumericalFailure("not positive").code(), StatusCode::kNumericalFailure);
  const Status oom = OutOfMemory("out of memory while encoding");
  EXPECT_EQ(oom.code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(oom.ToString(), "RESOURCE_EXHAUSTED: out of memory while encoding");
}

TEST(StatusBuildersTest, AnEmptyMessageIsStillAnError) {
  EXPECT_FALSE(InvalidArgument("").ok());
  EXPECT_EQ(InvalidArgument("").ToString(), "INVALID_ARGUMENT");
}

}  // namespace
}  // namespace ddc
