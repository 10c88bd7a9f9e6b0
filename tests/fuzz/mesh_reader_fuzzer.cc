// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the OBJ, PLY and OFF readers on hostile files.
// Input layout: byte 0 picks the format (byte % 3: OBJ, PLY, OFF) and, with bit 7 set, the
// folder reader too; the rest is the file. Two parts run:
//   1. the in-memory parser (mesh/mesh_parsers.h) in store mode, then again in compare mode
//      against its own faces: the second pass must succeed with equal positions
//      and the same face count (the parsers are deterministic and a file matches itself);
//   2. (bit 7) ReadAnimationFolder on a per-process temporary folder holding the file split at
//      the first "\n--\n" into frames 0 and 1 (one frame if absent): on success the animation
//      must pass ValidateAnimation and frame 0 must equal part 1's positions.
// ASan/UBSan and libFuzzer's -malloc_limit_mb check the rest (no overread, no allocation sized
// from a header count the file cannot back).
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/animation_io.h"
#include "mesh/mesh_parsers.h"

namespace {

using ddc::mesh::FaceList;
using ddc::mesh::FaceSink;
using ddc::mesh::ParsedFileInfo;

using ParseFn = ddc::Status (*)(const char*, size_t, const std::string&, std::vector<float>*,
                                FaceSink*, ParsedFileInfo*);
constexpr ParseFn kParsers[3] = {ddc::mesh::ParseObj, ddc::mesh::ParsePly, ddc::mesh::ParseOff};
constexpr const char* kExtensions[3] = {".obj", ".ply", ".off"};

void WriteFile(const std::filesystem::path& path, const char* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  if (!out) std::abort();  // the fuzzer's own environment is broken
}

const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ddc-mesh-fuzz-" + std::to_string(getpid()));
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const int format = data[0] % 3;
  const bool folder = (data[0] & 0x80) != 0;
  // The parsers need a readable NUL after the file (FileBuffer's sentinel).
  std::vector<char> file(reinterpret_cast<const char*>(data) + 1,
                         reinterpret_cast<const char*>(data) + size);
  const size_t file_size = file.size();
  file.push_back('\0');

  FaceList faces;
  std::vector<float> positions;
  ParsedFileInfo info;
  FaceSink store = FaceSink::Storing(&faces);
  const ddc::Status first =
      kParsers[format](file.data(), file_size, "fuzz", &positions, &store, &info);
  if (first.ok()) {
    if (positions.size() % 3 != 0 || store.count() != faces.size()) std::abort();
    std::vector<float> again;
    ParsedFileInfo info_again;
    FaceSink compare = FaceSink::Comparing(&faces);
    const ddc::Status second =
        kParsers[format](file.data(), file_size, "fuzz", &again, &compare, &info_again);
    if (!second.ok() || !compare.CountMismatch().empty() || again != positions ||
        info_again.format != info.format) {
      std::abort();
    }
  }
  if (!folder) return 0;

  namespace fs = std::filesystem;
  const fs::path& dir = ScratchDir();
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  const char* split = static_cast<const char*>(memmem(file.data(), file_size, "\n--\n", 4));
  const size_t size0 = split == nullptr ? file_size : static_cast<size_t>(split - file.data()) + 1;
  WriteFile(dir / (std::string("0") + kExtensions[format]), file.data(), size0);
  if (split != nullptr) {
    WriteFile(dir / (std::string("1") + kExtensions[format]), split + 4, file_size - size0 - 3);
  }
  ddc::ReadOptions options;
  options.threads = 1;
  const ddc::Result<ddc::AnimationReadResult> read =
      ddc::ReadAnimationFolder(dir.string(), options);
  fs::remove_all(dir, ec);
  if (!read.ok()) return 0;
  const ddc::AnimatedMesh& animation = read.value().animation;
  if (!ddc::ValidateAnimation(animation).ok()) std::abort();
  if (animation.num_frames != (split == nullptr ? 1u : 2u)) std::abort();
  // Frame 0 is the file's first part, which part 1 parsed whole only when there is no split.
  if (split == nullptr && (!first.ok() || positions.size() != size_t{animation.num_vertices} * 3 ||
                           !std::equal(positions.begin(), positions.end(), animation.frame(0)))) {
    std::abort();
  }
  return 0;
}
