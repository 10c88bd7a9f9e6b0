// SPDX-License-Identifier: Apache-2.0
// Every bad input of the reader and the writer: a non-OK status, a message naming the file
// (and the line, for text parse errors), and for the writer: nothing left on disk.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

namespace fs = std::filesystem;
using mesh::test::Exists;
using mesh::test::ListDir;
using mesh::test::TempDir;
using mesh::test::WriteFile;

const char kTriangle[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// The status has this code and its message holds every one of the pieces.
void ExpectError(const Status& status, StatusCode code, std::initializer_list<std::string> pieces) {
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.code(), code) << status.ToString();
  for (const std::string& piece : pieces) {
    EXPECT_NE(status.message().find(piece), std::string::npos)
        << "message lacks '" << piece << "': " << status.message();
  }
}

Status ReadFolderStatus(const std::string& dir, unsigned threads = 0) {
  ReadOptions options;
  options.threads = threads;
  return ReadAnimationFolder(dir, options).status();
}

// One OBJ file with this content in a fresh folder; returns the folder read's status.
Status ReadObjText(const TempDir& dir, const std::string& text) {
  WriteFile(dir.Sub("seq/frame.obj"), text);
  return ReadFolderStatus(dir.Sub("seq"));
}

// ---- folder level ----------------------------------------------------------------------------

TEST(BadInputTest, MissingFolderIsAnIoError) {
  TempDir dir;
  ExpectError(ReadFolderStatus(dir.Sub("nope")), StatusCode::kIoError,
              {dir.Sub("nope"), "does not exist"});
}

TEST(BadInputTest, FileInsteadOfFolderIsAnIoError) {
  TempDir dir;
  WriteFile(dir.Sub("a.obj"), kTriangle);
  ExpectError(ReadFolderStatus(dir.Sub("a.obj")), StatusCode::kIoError, {"a.obj", "not a folder"});
}

TEST(BadInputTest, EmptyFolderIsRejected) {
  TempDir dir;
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument, {dir.path(), "empty"});
}

TEST(BadInputTest, FolderWithoutMeshFilesIsRejected) {
  TempDir dir;
  WriteFile(dir.Sub("readme.txt"), "hello");
  WriteFile(dir.Sub("scene.mtl"), "newmtl red\n");
  WriteFile(dir.Sub(".hidden.obj"), kTriangle);  // hidden files are not frames
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {dir.path(), "no mesh files"});
}

TEST(BadInputTest, MixedExtensionsAreRejected) {
  TempDir dir;
  WriteFile(dir.Sub("1.obj"), kTriangle);
  WriteFile(dir.Sub("2.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {"mixed", "1.obj", "2.off"});
}

TEST(BadInputTest, UnreadableFramesAreIoErrorsNamingTheFile) {
  TempDir dir;
  WriteFile(dir.Sub("dangling/1.obj"), kTriangle);
  fs::create_symlink(dir.Sub("does-not-exist.obj"), dir.Sub("dangling/2.obj"));
  ExpectError(ReadFolderStatus(dir.Sub("dangling")), StatusCode::kIoError,
              {"frame 1", "2.obj", "cannot open"});

  WriteFile(dir.Sub("folder/1.obj"), kTriangle);
  fs::create_directory(dir.Sub("folder/2.obj"));
  ExpectError(ReadFolderStatus(dir.Sub("folder")), StatusCode::kIoError, {"2.obj", "cannot read"});
}

TEST(BadInputTest, FileWithoutReadPermissionIsAnIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop reads";
  TempDir dir;
  WriteFile(dir.Sub("1.obj"), kTriangle);
  WriteFile(dir.Sub("2.obj"), kTriangle);
  fs::permissions(dir.Sub("2.obj"), fs::perms::none);
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kIoError, {"2.obj", "cannot open"});
}

// ---- parse errors: file and line -------------------------------------------------------------

TEST(BadInputTest, ObjParseErrorsNameFileAndLine) {
  TempDir dir;
  ExpectError(ReadObjText(dir, "v 0 0 0\n# c\nv 1 x 0\n"), StatusCode::kInvalidArgument,
              {"frame.obj:3:", "expected a number", "'x'"});
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 1 0\n"), StatusCode::kInvalidArgument,
              {"frame.obj:2:", "3 coordinates"});
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"), StatusCode::kInvalidArgument,
              {"frame.obj:4:", "at least 3"});
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
              StatusCode::kInvalidArgument, {"frame.obj:4:", "index 0"});
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 b 2\n"),
              StatusCode::kInvalidArgument, {"frame.obj:4:", "vertex index", "'b'"});
  ExpectError(ReadObjText(dir, "v 0 0 0\nf -2 1 1\n"), StatusCode::kInvalidArgument,
              {"frame.obj:2:", "relative vertex index -2"});
  ExpectError(ReadObjText(dir, "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3x\r\n"),
              StatusCode::kInvalidArgument, {"frame.obj:4:", "malformed"});
}

TEST(BadInputTest, PlyParseErrorsNameFileAndLineOrByte) {
  TempDir dir;
  WriteFile(dir.Sub("a/x.ply"), "plx\n");
  ExpectError(ReadFolderStatus(dir.Sub("a")), StatusCode::kInvalidArgument,
              {"x.ply:1:", "not a PLY"});
  WriteFile(dir.Sub("b/x.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty flot x\nend_header\n");
  ExpectError(ReadFolderStatus(dir.Sub("b")), StatusCode::kInvalidArgument, {"x.ply:4:", "flot"});
  WriteFile(dir.Sub("c/x.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 zero\n3 0 1 2\n");
  ExpectError(ReadFolderStatus(dir.Sub("c")), StatusCode::kInvalidArgument,
              {"x.ply:12:", "'zero'"});
  // Binary data cut short: named by file and byte offset.
  std::string truncated =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  truncated += std::string(36, '\0');           // 3 vertices
  truncated += std::string("\x03\x00\x00", 3);  // the face list is cut short
  WriteFile(dir.Sub("d/x.ply"), truncated);
  ExpectError(ReadFolderStatus(dir.Sub("d")), StatusCode::kInvalidArgument,
              {"x.ply", "end of data", "byte"});
  // A header asking for far more items than the file holds is refused before allocating.
  WriteFile(dir.Sub("e/x.ply"),
            "ply\nformat binary_big_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n");
  ExpectError(ReadFolderStatus(dir.Sub("e")), StatusCode::kInvalidArgument,
              {"x.ply", "4000000000"});
}

TEST(BadInputTest, OffParseErrorsNameFileAndLine) {
  TempDir dir;
  WriteFile(dir.Sub("a/x.off"), "OFF\n# counts\nthree 1 0\n");
  ExpectError(ReadFolderStatus(dir.Sub("a")), StatusCode::kInvalidArgument,
              {"x.off:3:", "vertex count"});
  WriteFile(dir.Sub("b/x.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  ExpectError(ReadFolderStatus(dir.Sub("b")), StatusCode::kInvalidArgument, {"x.off", "vertices"});
  WriteFile(dir.Sub("c/x.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  ExpectError(ReadFolderStatus(dir.Sub("c")), StatusCode::kInvalidArgument,
              {"x.off:6:", "at least 3"});
  WriteFile(dir.Sub("d/x.ply"), "");  // an empty file is a parse error too
  ExpectError(ReadFolderStatus(dir.Sub("d")), StatusCode::kInvalidArgument, {"x.ply"});
}

// ---- content errors --------------------------------------------------------------------------

TEST(BadInputTest, NanAndInfiniteCoordinatesNameFileAndLine) {
  TempDir dir;
  ExpectError(ReadObjText(dir, "v 0 0 0\nv nan 0 0\n"), StatusCode::kInvalidArgument,
              {"frame.obj:2:", "NaN"});
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 0 0 0\nv 0 -inf 0\n"), StatusCode::kInvalidArgument,
              {"frame.obj:3:", "infinite"});
  ExpectError(ReadObjText(dir, "v 0 0 1e39\n"), StatusCode::kInvalidArgument,
              {"frame.obj:1:", "float32 range"});
  WriteFile(dir.Sub("off/x.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 NaN\n3 0 1 2\n");
  ExpectError(ReadFolderStatus(dir.Sub("off")), StatusCode::kInvalidArgument, {"x.off:5:", "NaN"});
  // Binary PLY: the bit pattern of a NaN.
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  char bytes[12] = {};
  std::memcpy(bytes + 4, &nan, 4);
  ply.append(bytes, 12);
  WriteFile(dir.Sub("ply/x.ply"), ply);
  ExpectError(ReadFolderStatus(dir.Sub("ply")), StatusCode::kInvalidArgument, {"x.ply", "NaN"});
}

TEST(BadInputTest, IndexOutOfRangeNamesFileAndLine) {
  TempDir dir;
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n"),
              StatusCode::kInvalidArgument,
              {"frame.obj:5:", "vertex index 9", "out of range", "3 vertices"});
  WriteFile(dir.Sub("off/x.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  ExpectError(ReadFolderStatus(dir.Sub("off")), StatusCode::kInvalidArgument,
              {"x.off:6:", "vertex index 3", "out of range"});
}

TEST(BadInputTest, ZeroFacesAndZeroVerticesAreRejected) {
  TempDir dir;
  ExpectError(ReadObjText(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), StatusCode::kInvalidArgument,
              {"frame.obj", "no faces"});
  ExpectError(ReadObjText(dir, "# nothing here\n"), StatusCode::kInvalidArgument,
              {"frame.obj", "no vertices"});
  WriteFile(dir.Sub("off/x.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  ExpectError(ReadFolderStatus(dir.Sub("off")), StatusCode::kInvalidArgument,
              {"x.off", "no faces"});
}

TEST(BadInputTest, VertexCountMismatchNamesTheFrameAndBothCounts) {
  TempDir dir;
  WriteFile(dir.Sub("0.obj"), kTriangle);
  WriteFile(dir.Sub("1.obj"), kTriangle);
  WriteFile(dir.Sub("2.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\n");
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {"frame 2", "2.obj has 4 vertices", "frame 0 (0.obj) has 3"});
}

TEST(BadInputTest, FaceListMismatchNamesTheFrameAndTheFace) {
  TempDir dir;
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  WriteFile(dir.Sub("a1.obj"), vertices + "f 1 2 3\nf 2 4 3\n");
  WriteFile(dir.Sub("a2.obj"), vertices + "f 1 2 3\nf 2 4 3\n");
  WriteFile(dir.Sub("a3.obj"), vertices + "f 1 2 3\nf 4 2 3\n");  // same triangle, other order
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {"frame 2", "a3.obj:6:", "face 1", "[3 1 2]", "frame 0 has [1 3 2]"});
}

TEST(BadInputTest, FaceCountMismatchNamesTheFrame) {
  TempDir dir;
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  WriteFile(dir.Sub("1.obj"), vertices + "f 1 2 3\nf 2 4 3\n");
  WriteFile(dir.Sub("2.obj"), vertices + "f 1 2 3\n");
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {"frame 1", "2.obj", "1 faces, frame 0 has 2"});
  WriteFile(dir.Sub("3.obj"), vertices + "f 1 2 3\nf 2 4 3\nf 1 2 4\n");
  fs::remove(dir.Sub("2.obj"));
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {"frame 1", "3.obj:7:", "more faces than frame 0"});
}

TEST(BadInputTest, TinyFramesAfterALargeFirstFrameAreRefusedBeforeAllocating) {
  TempDir dir;
  std::string big;
  for (int v = 0; v < 2000; ++v) big += "v 0 0 0\n";
  big += "f 1 2 3\n";
  WriteFile(dir.Sub("f000.obj"), big);
  for (int f = 1; f < 100; ++f)
    WriteFile(dir.Sub("f" + std::to_string(1000 + f) + ".obj"), kTriangle);
  ExpectError(ReadFolderStatus(dir.path()), StatusCode::kInvalidArgument,
              {"frame 1:", "f1001.obj has 32 bytes", "2000 vertices"});
}

TEST(BadInputTest, ReportsTheLowestBadFrameWhateverTheThreadCount) {
  TempDir dir;
  for (int f = 0; f < 12; ++f) {
    const bool bad = f == 4 || f == 9;
    WriteFile(dir.Sub("m" + std::to_string(f) + ".obj"), bad ? "v 0 0 0\nv 1 0 0\n" : kTriangle);
  }
  for (unsigned threads : {1u, 2u, 4u}) {
    ExpectError(ReadFolderStatus(dir.path(), threads), StatusCode::kInvalidArgument,
                {"frame 4:", "m4.obj has 2 vertices"});
  }
}

// ---- writer: errors leave nothing behind -----------------------------------------------------

// Writes and expects failure with code and pieces, and that the parent folder is unchanged.
void ExpectWriteFails(const AnimatedMesh& animation, const std::string& parent,
                      const std::string& target, StatusCode code,
                      std::initializer_list<std::string> pieces, const WriteOptions& options = {}) {
  const std::vector<std::string> before = ListDir(parent);
  ExpectError(WriteAnimationFolder(animation, target, MeshFormat::kObj, options), code, pieces);
  EXPECT_EQ(ListDir(parent), before) << "the failed write left something in " << parent;
}

TEST(BadInputTest, WriterRejectsInvalidAnimationsWithoutWriting) {
  TempDir dir;
  AnimatedMesh bad_index = mesh::test::TwoTriangleAnimation();
  bad_index.triangles[5] = 4;
  ExpectWriteFails(bad_index, dir.path(), dir.Sub("out"), StatusCode::kInvalidArgument,
                   {"triangle 1", "out of range"});
  AnimatedMesh nan = mesh::test::TwoTriangleAnimation();
  nan.positions[13] = std::numeric_limits<float>::quiet_NaN();
  ExpectWriteFails(nan, dir.path(), dir.Sub("out"), StatusCode::kInvalidArgument,
                   {"frame 1", "NaN"});
  AnimatedMesh empty;
  ExpectWriteFails(empty, dir.path(), dir.Sub("out"), StatusCode::kInvalidArgument,
                   {"no vertices"});
  EXPECT_FALSE(Exists(dir.Sub("out")));
}

TEST(BadInputTest, WriterRejectsBadFrameNamesWithoutWriting) {
  TempDir dir;
  AnimatedMesh a = mesh::test::TwoTriangleAnimation();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"a", "x/y"}, "'/'"},
      {{"", "b"}, "empty name"},
      {{".hidden", "b"}, "starts with '.'"},
      {{"b", "a"}, "natural order"},
      {{"f10", "f9"}, "natural order"},
      {{"same", "same"}, "natural order"},
      {{"a"}, "1 frame names for 2 frames"},
  };
  for (const auto& [names, piece] : cases) {
    a.frame_names = names;
    ExpectWriteFails(a, dir.path(), dir.Sub("out"), StatusCode::kInvalidArgument, {piece});
  }
  EXPECT_FALSE(Exists(dir.Sub("out")));
}

TEST(BadInputTest, WriterRefusesExistingTargetsWithoutTouchingThem) {
  TempDir dir;
  const AnimatedMesh a = mesh::test::TwoTriangleAnimation();
  WriteFile(dir.Sub("full/keep.obj"), kTriangle);
  ExpectWriteFails(a, dir.path(), dir.Sub("full"), StatusCode::kIoError, {"full", "not empty"});
  EXPECT_EQ(ListDir(dir.Sub("full")), std::vector<std::string>{"keep.obj"});
  WriteFile(dir.Sub("plain"), "a file");
  WriteOptions overwrite;
  overwrite.overwrite = true;
  ExpectWriteFails(a, dir.path(), dir.Sub("plain"), StatusCode::kIoError, {"plain", "not a folder"},
                   overwrite);
  ExpectWriteFails(a, dir.path(), dir.Sub("plain/sub/out"), StatusCode::kIoError, {"plain"});
}

TEST(BadInputTest, WriterFailingMidwayLeavesNothing) {
  // A file size limit makes every write beyond 2 KB fail (EFBIG), also for root.
  ProceduralOptions options;
  options.frames = 6;
  const auto made = MakeProceduralAnimation(ProceduralKind::kSphere, options);
  ASSERT_TRUE(made.ok());
  TempDir dir;
  struct rlimit old_limit;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  struct rlimit small = old_limit;
  small.rlim_cur = 2048;
  void (*old_handler)(int) = ::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  WriteOptions write_options;
  write_options.threads = 2;
  const Status status = WriteAnimationFolder(made.value(), dir.Sub("new/parents/out"),
                                             MeshFormat::kObj, write_options);
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::signal(SIGXFSZ, old_handler);
  ExpectError(status, StatusCode::kIoError, {"cannot write", ".obj"});
  EXPECT_EQ(ListDir(dir.path()), std::vector<std::string>{}) << "temporary folder or parents left";
}

}  // namespace
}  // namespace ddc
