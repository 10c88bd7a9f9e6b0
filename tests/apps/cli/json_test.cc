// SPDX-License-Identifier: Apache-2.0
// apps/cli/json: escaping, non-finite numbers, and valid UTF-8 whatever the bytes.
#include "apps/cli/json.h"

#include <gtest/gtest.h>

#include <string>

namespace ddc::cli {
namespace {

TEST(CliJsonTest, EscapesStringsAndWritesNonFiniteNumbersAsNull) {
  Json j;
  j.BeginObject().String("a\"b", "line\nbreak\\").Number("n", 1.5).Number("inf", 1.0 / 0.0);
  j.Integer("i", 42).Bool("t", true).BeginArray("v").Number(2).String("s").EndArray().EndObject();
  EXPECT_EQ(j.str(),
            "{\"a\\\"b\":\"line\\u000abreak\\\\\",\"n\":1.5,\"inf\":null,\"i\":42,"
            "\"t\":true,\"v\":[2,\"s\"]}");
}

TEST(CliJsonTest, OutputIsValidUtf8WhateverTheBytes) {
  // Keys and values from a stream's metadata: NUL inside a key and a value, ESC, DEL, a C1
  // control (U+009B, CSI), Latin-1 bytes, a stray continuation byte, an overlong '/', a
  // surrogate, a sequence cut short; valid multi-byte UTF-8 passes unchanged.
  Json j;
  j.BeginObject();
  j.String(std::string("k\0ey", 4), std::string("v\0al", 4));
  j.String("esc", "\x1b]0;t\x07\x7f");
  j.String("c1",
           "\xc2\x9b"
           "1m");
  j.String("bad", "\xe9\x80 \xc0\xaf \xed\xa0\x80 \xe2\x82");
  j.String("good", "\xc3\xaf\xe2\x82\xac\xf0\x9f\x98\x80");
  j.EndObject();
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_EQ(
      j.str(),
      "{\"k\\u0000ey\":\"v\\u0000al\",\"esc\":\"\\u001b]0;t\\u0007\\u007f\",\"c1\":\"\\u009b1m\","
      "\"bad\":\"" +
          fffd + fffd + " " + fffd + fffd + " " + fffd + fffd + fffd + " " + fffd + fffd +
          "\",\"good\":\"\xc3\xaf\xe2\x82\xac\xf0\x9f\x98\x80\"}");
}

}  // namespace
}  // namespace ddc::cli
