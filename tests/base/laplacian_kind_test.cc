// SPDX-License-Identifier: Apache-2.0
// The one name table of ddcodec/laplacian_kind.h: names round-trip, the stream kinds keep the
// values docs/FORMAT.md pins, and a restricted parse names what it accepts.
#include "ddcodec/laplacian_kind.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace ddc {
namespace {

bool OnlyTutte(LaplacianKind kind) { return kind == LaplacianKind::kTutte; }

TEST(LaplacianKindTest, EveryNameRoundTrips) {
  std::set<std::string> names;
  for (LaplacianKind kind : kAllLaplacianKinds) {
    const std::string name = LaplacianKindName(kind);
    EXPECT_NE(name, "unknown");
    EXPECT_TRUE(names.insert(name).second) << name << " names two kinds";
    const Result<LaplacianKind> parsed = ParseLaplacianKind(name);
    ASSERT_TRUE(parsed.ok()) << name << ": " << parsed.status().ToString();
    EXPECT_EQ(parsed.value(), kind) << name;
  }
  EXPECT_EQ(names.size(), 10u);
}

TEST(LaplacianKindTest, StreamKindsKeepTheirValuesAndNames) {
  // docs/FORMAT.md, header flags bits 8..15.
  const char* const stream_names[] = {"dd",    "dd-asym",  "mv-average", "cotan-average",
                                      "tutte", "kirchhoff"};
  for (int value = 0; value < 6; ++value) {
    const auto kind = static_cast<LaplacianKind>(value);
    EXPECT_TRUE(IsStreamLaplacian(kind)) << value;
    EXPECT_STREQ(LaplacianKindName(kind), stream_names[value]);
  }
  for (LaplacianKind kind : {LaplacianKind::kCotan, LaplacianKind::kCotanArea,
                             LaplacianKind::kSymCotan, LaplacianKind::kMeanValue}) {
    EXPECT_FALSE(IsStreamLaplacian(kind)) << LaplacianKindName(kind);
  }
  EXPECT_EQ(LaplacianKindNames(IsStreamLaplacian),
            "dd, dd-asym, mv-average, cotan-average, tutte, kirchhoff");
}

TEST(LaplacianKindTest, OlderNamesAreAliases) {
  EXPECT_EQ(ParseLaplacianKind("dd-symmetric").value(), LaplacianKind::kDd);
  EXPECT_EQ(ParseLaplacianKind("dd-asymmetric").value(), LaplacianKind::kDdAsymmetric);
  EXPECT_STREQ(LaplacianKindName(LaplacianKind::kDd), "dd");
}

TEST(LaplacianKindTest, UnknownNamesAndValuesAreRefused) {
  const Result<LaplacianKind> unknown = ParseLaplacianKind("umbrella");
  ASSERT_EQ(unknown.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(unknown.status().message().find("unknown Laplacian kind 'umbrella'"),
            std::string::npos);
  EXPECT_NE(unknown.status().message().find(LaplacianKindNames([](LaplacianKind) { return true; })),
            std::string::npos)
      << unknown.status().message();
  EXPECT_STREQ(LaplacianKindName(static_cast<LaplacianKind>(200)), "unknown");
  EXPECT_FALSE(IsStreamLaplacian(static_cast<LaplacianKind>(200)));
  for (LaplacianKind kind : kAllLaplacianKinds) EXPECT_TRUE(IsKnownLaplacian(kind));
  for (int value : {10, 11, 42, 200, 255}) {
    EXPECT_FALSE(IsKnownLaplacian(static_cast<LaplacianKind>(value))) << value;
  }
}

TEST(LaplacianKindTest, RestrictedParseNamesWhatItAccepts) {
  EXPECT_EQ(ParseLaplacianKind("tutte", OnlyTutte).value(), LaplacianKind::kTutte);
  const Result<LaplacianKind> refused = ParseLaplacianKind("cotan", OnlyTutte);
  ASSERT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find("'cotan' cannot be used here (valid: tutte)"),
            std::string::npos)
      << refused.status().message();
  const Result<LaplacianKind> unknown = ParseLaplacianKind("cube", OnlyTutte);
  ASSERT_EQ(unknown.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(unknown.status().message().find("(valid: tutte)"), std::string::npos);
}

TEST(LaplacianKindTest, SymmetricKinds) {
  for (LaplacianKind kind : kAllLaplacianKinds) {
    const bool expected = kind == LaplacianKind::kKirchhoff || kind == LaplacianKind::kSymCotan ||
                          kind == LaplacianKind::kDd;
    EXPECT_EQ(IsSymmetricLaplacian(kind), expected) << LaplacianKindName(kind);
  }
}

}  // namespace
}  // namespace ddc
