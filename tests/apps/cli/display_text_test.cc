// SPDX-License-Identifier: Apache-2.0
// apps/cli/display_text: stream text shown, never obeyed, by a terminal.
#include "apps/cli/display_text.h"

#include <gtest/gtest.h>

#include <string>

namespace ddc::cli {
namespace {

TEST(CliDisplayTextTest, ShowsControlCharactersAndNonUtf8BytesEscaped) {
  EXPECT_EQ(DisplayText("plain na\xc3\xafve \xe2\x82\xac"), "plain na\xc3\xafve \xe2\x82\xac");
  EXPECT_EQ(DisplayText("\x1b]0;owned\x07"), "\\x1b]0;owned\\x07");
  EXPECT_EQ(DisplayText(std::string("a\0b\n\x7f", 5)), "a\\x00b\\x0a\\x7f");
  EXPECT_EQ(DisplayText("\xc2\x9b"
                        "31m"),
            "\\xc2\\x9b31m");  // C1 CSI, two bytes in UTF-8
  EXPECT_EQ(DisplayText("caf\xe9 \xff"), "caf\\xe9 \\xff");
  EXPECT_EQ(DisplayText("back\\slash"), "back\\\\slash");  // so that "\x1b" cannot be faked
}

}  // namespace
}  // namespace ddc::cli
