// SPDX-License-Identifier: Apache-2.0
// apps/cli/exit_codes: the one StatusCode -> exit code table, including the codes no command
// line can provoke on purpose, against docs/ERRORS.md.
#include "apps/cli/exit_codes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace ddc::cli {
namespace {

ExitCode Code(StatusCode code, Phase phase) { return ExitCodeFor(Status(code, "x"), phase); }

TEST(CliExitCodeTest, MapsEveryStatusCodeInEveryPhase) {
  EXPECT_EQ(ExitCodeFor(OkStatus(), Phase::kProcess), ExitCode::kOk);
  for (Phase p : {Phase::kUsage, Phase::kReadInput, Phase::kReadStream, Phase::kProcess,
                  Phase::kWriteOutput}) {
    for (StatusCode c : {StatusCode::kTruncated, StatusCode::kCorruptData,
                         StatusCode::kUnsupportedVersion, StatusCode::kLimitExceeded}) {
      EXPECT_EQ(Code(c, p), ExitCode::kCorruptStream);
    }
    EXPECT_EQ(Code(StatusCode::kNumericalFailure, p), ExitCode::kCodecFailure);
    EXPECT_EQ(Code(StatusCode::kResourceExhausted, p), ExitCode::kCodecFailure);
    EXPECT_EQ(Code(StatusCode::kInternal, p), ExitCode::kInternal);
  }
  EXPECT_EQ(Code(StatusCode::kInvalidArgument, Phase::kUsage), ExitCode::kUsage);
  EXPECT_EQ(Code(StatusCode::kInvalidArgument, Phase::kReadStream), ExitCode::kUsage);
  EXPECT_EQ(Code(StatusCode::kInvalidArgument, Phase::kReadInput), ExitCode::kInput);
  EXPECT_EQ(Code(StatusCode::kInvalidArgument, Phase::kProcess), ExitCode::kInput);
  EXPECT_EQ(Code(StatusCode::kInvalidArgument, Phase::kWriteOutput), ExitCode::kOutput);
  EXPECT_EQ(Code(StatusCode::kIoError, Phase::kReadInput), ExitCode::kInput);
  EXPECT_EQ(Code(StatusCode::kIoError, Phase::kReadStream), ExitCode::kInput);
  EXPECT_EQ(Code(StatusCode::kIoError, Phase::kWriteOutput), ExitCode::kOutput);
  EXPECT_EQ(Code(static_cast<StatusCode>(999), Phase::kProcess), ExitCode::kInternal);
  // The help text lists every code.
  const std::string help = ExitCodeHelp();
  for (int code = 0; code <= 7; ++code) {
    EXPECT_NE(help.find("  " + std::to_string(code) + "  "), std::string::npos) << code;
  }
}

// Splits a Markdown table row "| a | b |" into its trimmed cells.
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line.substr(1));
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const size_t b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

std::string Unquote(const std::string& s) {  // "`kOk`" -> "kOk"
  return s.size() >= 2 && s.front() == '`' && s.back() == '`' ? s.substr(1, s.size() - 2) : s;
}

// docs/ERRORS.md's status-code table is the code's: value, name and the exit code per phase.
TEST(CliErrorCatalogueTest, DocumentedTableMatchesTheCode) {
  const std::string path = ddc::testing::TestDataDir() + "/../docs/ERRORS.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  const Phase phases[] = {Phase::kUsage, Phase::kReadInput, Phase::kReadStream, Phase::kProcess,
                          Phase::kWriteOutput};
  std::vector<bool> seen;
  std::vector<int> documented_exit_codes;
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line;
    if (line.rfind("| `k", 0) == 0) {
      const std::vector<std::string> c = Cells(line);
      ASSERT_EQ(c.size(), 9u) << line;
      const int value = std::stoi(c[1]);
      ASSERT_GE(value, 0);
      const auto code = static_cast<StatusCode>(value);
      EXPECT_STREQ(StatusCodeName(code), Unquote(c[2]).c_str()) << line;
      EXPECT_NE(Unquote(c[2]), "UNKNOWN") << line;
      if (seen.size() <= static_cast<size_t>(value)) seen.resize(value + 1, false);
      EXPECT_FALSE(seen[value]) << "listed twice: " << line;
      seen[value] = true;
      for (int p = 0; p < 5; ++p) {
        EXPECT_EQ(static_cast<int>(ExitCodeFor(Status(code, "x"), phases[p])), std::stoi(c[4 + p]))
            << Unquote(c[0]) << " in phase column " << p;
      }
    } else if (section == "## Exit codes (all tools)" && line.size() > 4 && line[0] == '|' &&
               line[2] >= '0' && line[2] <= '9' && line[3] == ' ') {
      documented_exit_codes.push_back(line[2] - '0');  // "| 4 | output error | ..."
    }
  }
  // Every StatusCode is listed: the values are 0..N-1 and value N has no name.
  ASSERT_FALSE(seen.empty());
  for (size_t v = 0; v < seen.size(); ++v)
    EXPECT_TRUE(seen[v]) << "StatusCode " << v << " not listed";
  EXPECT_STREQ(StatusCodeName(static_cast<StatusCode>(seen.size())), "UNKNOWN")
      << "StatusCode " << seen.size() << " exists but docs/ERRORS.md does not list it";
  // The exit-code table lists 0..7 once each, as ExitCodeHelp does.
  std::vector<int> expected_codes;
  for (int code = 0; code <= static_cast<int>(ExitCode::kInternal); ++code)
    expected_codes.push_back(code);
  EXPECT_EQ(documented_exit_codes, expected_codes);
}

}  // namespace
}  // namespace ddc::cli
