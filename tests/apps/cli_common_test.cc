// SPDX-License-Identifier: Apache-2.0
// apps/cli/ (ddc_cli_common): the one StatusCode -> exit code table (including the codes no
// command line can provoke on purpose), atomic file and folder writes, the JSON writer, terminal-
// safe text and the decoder limits.
#include "apps/cli/decode_limits.h"
#include "apps/cli/display_text.h"
#include "apps/cli/exit_codes.h"
#include "apps/cli/files.h"
#include "apps/cli/json.h"
#include "apps/cli/safe_output.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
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
  for (Phase p : {Phase::kUsage, Phase::kReadInput, Phase::kReadStream, Phase::kProcess, Phase::kWriteOutput}) {
    for (StatusCode c : {StatusCode::kTruncated, StatusCode::kCorruptData, StatusCode::kUnsupportedVersion,
                         StatusCode::kLimitExceeded}) {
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

class AtomicWriteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/ddc-cli-common-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    DIR* d = ::opendir(dir_.c_str());
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name != "." && name != "..") out.push_back(name);
    }
    ::closedir(d);
    return out;
  }
  std::string Read(const std::string& path) const {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string dir_;
};

TEST_F(AtomicWriteTest, WritesRefusesAnExistingFileAndReplacesItOnlyWithForce) {
  const std::string path = dir_ + "/out.ddm";
  ASSERT_TRUE(WriteFileAtomically(path, {1, 2, 3}, false).ok());
  EXPECT_EQ(Read(path), std::string("\x01\x02\x03"));
  const Status refused = WriteFileAtomically(path, {9}, false);
  EXPECT_EQ(refused.code(), StatusCode::kIoError);
  EXPECT_NE(refused.message().find("exists"), std::string::npos);
  EXPECT_EQ(Read(path), std::string("\x01\x02\x03"));
  EXPECT_EQ(CheckOutputFile(path, false).code(), StatusCode::kIoError);
  EXPECT_TRUE(CheckOutputFile(path, true).ok());
  ASSERT_TRUE(WriteFileAtomically(path, {9}, true).ok());
  EXPECT_EQ(Read(path), std::string("\x09"));
  EXPECT_EQ(Entries(), std::vector<std::string>{"out.ddm"});  // no temporary left
  struct stat st;
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);  // a normal file's mode, not mkstemp's 0600
}

TEST_F(AtomicWriteTest, FailuresLeaveNothing) {
  EXPECT_EQ(WriteFileAtomically(dir_ + "/no/such/folder/out.ddm", {1}, true).code(), StatusCode::kIoError);
  EXPECT_EQ(WriteFileAtomically(dir_, {1}, true).code(), StatusCode::kIoError);  // a folder
  EXPECT_EQ(WriteFileAtomically("", {1}, true).code(), StatusCode::kIoError);
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicWriteTest, ReadsWholeFilesAndNamesTheMissingOnes) {
  const std::string path = dir_ + "/in.bin";
  std::vector<uint8_t> bytes(200000);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 7);
  ASSERT_TRUE(WriteFileAtomically(path, bytes, false).ok());
  const Result<std::vector<uint8_t>> read = ReadFileBytes(path);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read.value(), bytes);
  const Result<std::vector<uint8_t>> missing = ReadFileBytes(dir_ + "/missing");
  EXPECT_EQ(missing.status().code(), StatusCode::kIoError);
  EXPECT_NE(missing.status().message().find("missing"), std::string::npos);
  EXPECT_EQ(ReadFileBytes(dir_).status().code(), StatusCode::kInvalidArgument);
}

TEST_F(AtomicWriteTest, FolderWriteCreatesRefusesAndReplacesWhole) {
  const std::string out = dir_ + "/frames";
  int calls = 0;
  auto writer = [&](const std::string& temp) -> Status {
    ++calls;
    EXPECT_NE(temp, out);
    EXPECT_FALSE(PathExists(temp));
    if (::mkdir(temp.c_str(), 0777) != 0) return Status(StatusCode::kIoError, "mkdir");
    std::ofstream(temp + "/f" + std::to_string(calls)) << calls;
    return OkStatus();
  };
  ASSERT_TRUE(WriteFolderAtomically(out, false, writer).ok());
  EXPECT_TRUE(IsRegularFile(out + "/f1"));
  const Status refused = WriteFolderAtomically(out, false, writer);
  EXPECT_EQ(refused.code(), StatusCode::kIoError);
  EXPECT_NE(refused.message().find("not empty (use --force"), std::string::npos)
      << refused.message();
  EXPECT_EQ(calls, 1);  // refused before writing
  ASSERT_TRUE(WriteFolderAtomically(out, true, writer).ok());
  EXPECT_FALSE(PathExists(out + "/f1"));  // the old folder is gone whole
  EXPECT_TRUE(IsRegularFile(out + "/f2"));
  EXPECT_EQ(Entries(), std::vector<std::string>{"frames"});  // no temporary, no old copy
  // An empty folder is not refused.
  ASSERT_EQ(::mkdir((dir_ + "/empty").c_str(), 0777), 0);
  EXPECT_TRUE(WriteFolderAtomically(dir_ + "/empty", false, writer).ok());
  EXPECT_TRUE(IsRegularFile(dir_ + "/empty/f3"));
}

TEST_F(AtomicWriteTest, FailedFolderWriteLeavesTheOldOutputAndNothingElse) {
  const std::string out = dir_ + "/frames";
  ASSERT_EQ(::mkdir(out.c_str(), 0777), 0);
  std::ofstream(out + "/old") << "old";
  auto failing = [](const std::string& temp) -> Status {
    ::mkdir(temp.c_str(), 0777);
    std::ofstream(temp + "/half") << "half";
    return Status(StatusCode::kIoError, "cannot write " + temp + "/half: File too large");
  };
  EXPECT_EQ(WriteFolderAtomically(out, true, failing).message(),
            "cannot write " + dir_ + "/.frames.tmp-" + std::to_string(::getpid()) +
                "/frames/half: File too large");
  EXPECT_EQ(Read(out + "/old"), "old");
  EXPECT_EQ(Entries(), std::vector<std::string>{"frames"});
  // Missing parents are created for the write and removed again when it fails.
  EXPECT_FALSE(WriteFolderAtomically(dir_ + "/a/b/frames", false, failing).ok());
  EXPECT_EQ(Entries(), std::vector<std::string>{"frames"});
  // A file in the way, an empty path.
  std::ofstream(dir_ + "/file") << "x";
  EXPECT_NE(WriteFolderAtomically(dir_ + "/file", true, failing).message().find("is not a folder"),
            std::string::npos);
  EXPECT_EQ(CheckOutputFolder("", true).code(), StatusCode::kIoError);
  for (const char* bad : {".", "..", "/", "a/.."}) {
    EXPECT_EQ(CheckOutputFolder(bad, true).code(), StatusCode::kIoError) << bad;
  }
  EXPECT_TRUE(CheckOutputFolder(dir_ + "/x/y/z", false).ok());
  EXPECT_FALSE(CheckOutputFolder(dir_ + "/file/z", false).ok());
}

TEST_F(AtomicWriteTest, RefusesToReplaceANonRegularFile) {
  const std::string fifo = dir_ + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
  const Status s = WriteFileAtomically(fifo, {1}, true);
  EXPECT_NE(s.message().find("is not a regular file"), std::string::npos) << s.message();
  struct stat st;
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(CliJsonTest, EscapesStringsAndWritesNonFiniteNumbersAsNull) {
  Json j;
  j.BeginObject().String("a\"b", "line\nbreak\\").Number("n", 1.5).Number("inf", 1.0 / 0.0);
  j.Integer("i", 42).Bool("t", true).BeginArray("v").Number(2).String("s").EndArray().EndObject();
  EXPECT_EQ(j.str(), "{\"a\\\"b\":\"line\\u000abreak\\\\\",\"n\":1.5,\"inf\":null,\"i\":42,"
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
  j.String("c1", "\xc2\x9b" "1m");
  j.String("bad", "\xe9\x80 \xc0\xaf \xed\xa0\x80 \xe2\x82");
  j.String("good", "\xc3\xaf\xe2\x82\xac\xf0\x9f\x98\x80");
  j.EndObject();
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_EQ(j.str(), "{\"k\\u0000ey\":\"v\\u0000al\",\"esc\":\"\\u001b]0;t\\u0007\\u007f\",\"c1\":\"\\u009b1m\","
                     "\"bad\":\"" + fffd + fffd + " " + fffd + fffd + " " + fffd + fffd + fffd + " " + fffd + fffd +
                     "\",\"good\":\"\xc3\xaf\xe2\x82\xac\xf0\x9f\x98\x80\"}");
}

TEST(CliDisplayTextTest, ShowsControlCharactersAndNonUtf8BytesEscaped) {
  EXPECT_EQ(DisplayText("plain na\xc3\xafve \xe2\x82\xac"), "plain na\xc3\xafve \xe2\x82\xac");
  EXPECT_EQ(DisplayText("\x1b]0;owned\x07"), "\\x1b]0;owned\\x07");
  EXPECT_EQ(DisplayText(std::string("a\0b\n\x7f", 5)), "a\\x00b\\x0a\\x7f");
  EXPECT_EQ(DisplayText("\xc2\x9b" "31m"), "\\xc2\\x9b31m");  // C1 CSI, two bytes in UTF-8
  EXPECT_EQ(DisplayText("caf\xe9 \xff"), "caf\\xe9 \\xff");
  EXPECT_EQ(DisplayText("back\\slash"), "back\\\\slash");  // so that "\x1b" cannot be faked
}

TEST(CliDecodeLimitsTest, OptionsMapToDecoderLimitsAndTheModelCheck) {
  CLI::App app;
  DecodeLimitOptions options;
  AddDecodeLimitOptions(&app, &options);
  const char* argv[] = {"tool", "--max-frames", "100", "--max-memory", "3M"};
  app.parse(5, const_cast<char**>(argv));
  EXPECT_EQ(options.max_frames, 100u);
  EXPECT_EQ(options.max_memory, uint64_t{3} << 20);
  const DecoderLimits limits = ToDecoderLimits(options);
  EXPECT_EQ(limits.max_frames, 100u);
  EXPECT_EQ(limits.max_output_bytes, uint64_t{3} << 20);
  StreamInfo info;
  info.num_vertices = 1000;
  info.num_frames = 100;
  info.basis_size = 400;  // (1000 + 3 x 100) x 400 x 8 bytes = 4.2 MB > 3 MiB
  const Status over = CheckModelMemory(info, options);
  EXPECT_EQ(over.code(), StatusCode::kLimitExceeded);
  EXPECT_NE(WithLimitHint(over).message().find("(raise --max-frames / --max-memory)"), std::string::npos);
  info.basis_size = 100;
  EXPECT_TRUE(CheckModelMemory(info, options).ok());
  EXPECT_EQ(DecodeLimitOptions().max_frames, 65536u);  // the documented defaults
  EXPECT_EQ(DecodeLimitOptions().max_memory, uint64_t{2} << 30);
}

}  // namespace
}  // namespace ddc::cli
