// SPDX-License-Identifier: Apache-2.0
// apps/cli/safe_output and files: atomic file and folder writes that refuse, replace only with
// force and leave nothing behind on failure; whole-file reads.
#include "apps/cli/safe_output.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "apps/cli/files.h"

namespace ddc::cli {
namespace {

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
  EXPECT_EQ(WriteFileAtomically(dir_ + "/no/such/folder/out.ddm", {1}, true).code(),
            StatusCode::kIoError);
  EXPECT_EQ(WriteFileAtomically(dir_, {1}, true).code(), StatusCode::kIoError);  // a folder
  EXPECT_EQ(WriteFileAtomically("", {1}, true).code(), StatusCode::kIoError);
  EXPECT_TRUE(Entries().empty());
}

// Writes `text` into each temporary, as dddec's cache + base mesh writer does.
std::function<Status(const std::vector<std::string>&)> WriteEach(const std::string& text) {
  return [text](const std::vector<std::string>& temps) {
    for (const std::string& temp : temps) std::ofstream(temp, std::ios::binary) << text;
    return OkStatus();
  };
}

TEST_F(AtomicWriteTest, FileSetIsWrittenWholeRefusedWhenAnyExistsAndReplacedWithForce) {
  const std::vector<std::string> paths = {dir_ + "/out.pc2", dir_ + "/out.obj"};
  ASSERT_TRUE(WriteFilesAtomically(paths, false, WriteEach("one")).ok());
  EXPECT_EQ(Read(paths[0]), "one");
  EXPECT_EQ(Read(paths[1]), "one");
  EXPECT_EQ(Entries().size(), 2u);  // the two files, no hidden holder left
  ::unlink(paths[0].c_str());
  // One of the set exists: refused before writing, nothing created.
  const Status refused = WriteFilesAtomically(paths, false, WriteEach("two"));
  EXPECT_EQ(refused.code(), StatusCode::kIoError);
  EXPECT_NE(refused.message().find("out.obj exists"), std::string::npos) << refused.ToString();
  EXPECT_EQ(Entries(), std::vector<std::string>{"out.obj"});
  ASSERT_TRUE(WriteFilesAtomically(paths, true, WriteEach("three")).ok());
  EXPECT_EQ(Read(paths[0]), "three");
  EXPECT_EQ(Read(paths[1]), "three");
  EXPECT_EQ(Entries().size(), 2u);
}

TEST_F(AtomicWriteTest, FailedFileSetWriteLeavesNothing) {
  const std::vector<std::string> paths = {dir_ + "/a.pc2", dir_ + "/a.obj"};
  const Status failed = WriteFilesAtomically(paths, false, [](const std::vector<std::string>& t) {
    std::ofstream(t[0]) << "half";
    return Status(StatusCode::kCorruptData, "stream broke");
  });
  EXPECT_EQ(failed.code(), StatusCode::kCorruptData);
  EXPECT_TRUE(Entries().empty());
  // A writer that forgets a file is a bug, reported, and leaves nothing either.
  const Status forgot = WriteFilesAtomically(paths, false, [](const std::vector<std::string>& t) {
    std::ofstream(t[0]) << "only one";
    return OkStatus();
  });
  EXPECT_EQ(forgot.code(), StatusCode::kInternal);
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

}  // namespace
}  // namespace ddc::cli
