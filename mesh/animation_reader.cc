// SPDX-License-Identifier: Apache-2.0
// ReadAnimationFolder / ReadMeshFile: list and order the frame files, parse frame 0 (which
// defines the connectivity), then parse the other frames in parallel, comparing their faces
// with frame 0's while they are read and copying positions into the frame-major array.
#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <limits>
#include <new>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "base/mesh_attributes.h"
#include "base/natural_sort.h"
#include "base/parallel.h"
#include "base/status_builders.h"
#include "ddcodec/animation_io.h"
#include "mesh/file_buffer.h"
#include "mesh/mesh_parsers.h"
#include "mesh/topology_report.h"

namespace ddc::mesh {
namespace {

namespace fs = std::filesystem;

enum class FileKind { kObj, kPly, kOff };

bool KindFromExtension(std::string extension, FileKind* kind) {
  for (char& c : extension) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (extension == ".obj") {
    *kind = FileKind::kObj;
  } else if (extension == ".ply") {
    *kind = FileKind::kPly;
  } else if (extension == ".off") {
    *kind = FileKind::kOff;
  } else {
    return false;
  }
  return true;
}

struct FrameFile {
  std::string path;  // as given: dir / file name
  std::string file_name;
  std::string stem;  // file name without the extension: the frame name
};

Status ListFrameFiles(const std::string& dir, std::vector<FrameFile>* files, FileKind* kind) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) {
    return Status(StatusCode::kIoError, "folder " + dir + " does not exist");
  }
  if (!fs::is_directory(status)) {
    return Status(StatusCode::kIoError, dir + " is not a folder");
  }
  fs::directory_iterator it(dir, ec);
  if (ec) return Status(StatusCode::kIoError, "cannot list folder " + dir + ": " + ec.message());
  bool any_entry = false;
  std::string first_name;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const fs::path& entry = it->path();
    std::string name = entry.filename().string();
    if (name.empty() || name[0] == '.') continue;
    any_entry = true;
    FileKind entry_kind;
    const std::string extension = entry.extension().string();
    // Entries with a mesh extension are frames even when they are not regular files (a
    // folder, a dangling link): reading them then fails with a message naming them.
    if (!KindFromExtension(extension, &entry_kind)) continue;
    if (files->empty()) {
      *kind = entry_kind;
      first_name = name;
    } else if (entry_kind != *kind) {
      return Status(StatusCode::kInvalidArgument, "mixed mesh file types in " + dir + ": '" +
                                                      first_name + "' and '" + name +
                                                      "' (all frames must have one extension)");
    }
    files->push_back(FrameFile{(fs::path(dir) / name).string(), name, entry.stem().string()});
  }
  if (ec) return Status(StatusCode::kIoError, "cannot list folder " + dir + ": " + ec.message());
  if (!any_entry) return Status(StatusCode::kInvalidArgument, "folder " + dir + " is empty");
  if (files->empty()) {
    return Status(StatusCode::kInvalidArgument,
                  "no mesh files (.obj, .ply, .off) in folder " + dir);
  }
  // Natural order of the frame names; the extension only breaks ties ("a.obj" / "a.OBJ").
  std::sort(files->begin(), files->end(), [](const FrameFile& a, const FrameFile& b) {
    const int by_stem = base::NaturalCompare(a.stem, b.stem);
    if (by_stem != 0) return by_stem < 0;
    return base::NaturalCompare(a.file_name, b.file_name) < 0;
  });
  return OkStatus();
}

Status ParseBuffer(FileKind kind, const FileBuffer& buffer, const std::string& path,
                   std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info) {
  const char* text = buffer.text();  // past a byte-order mark
  const size_t size = buffer.text_size();
  switch (kind) {
    case FileKind::kObj:
      return ParseObj(text, size, path, positions, faces, info);
    case FileKind::kPly:
      return ParsePly(text, size, path, positions, faces, info);
    case FileKind::kOff:
      return ParseOff(text, size, path, positions, faces, info);
  }
  return Status(StatusCode::kInternal, "unknown file kind");
}

Status WithPrefix(const Status& status, const std::string& prefix) {
  return Status(status.code(), prefix + status.message());
}

// Frame 0 (or a single file): everything the others are compared with.
struct ReferenceFrame {
  std::vector<float> positions;
  FaceList faces;
  ParsedFileInfo info;
  uint64_t bytes = 0;
};

Status ReadReference(FileKind kind, const std::string& path, FileBuffer* buffer,
                     ReferenceFrame* frame) {
  Status status = buffer->Read(path);
  if (!status.ok()) return status;
  frame->bytes = buffer->size();
  frame->info.read_attributes = true;
  FaceSink sink = FaceSink::Storing(&frame->faces);
  status = ParseBuffer(kind, *buffer, path, &frame->positions, &sink, &frame->info);
  if (!status.ok()) return status;
  const size_t num_vertices = frame->positions.size() / 3;
  if (num_vertices == 0) return Status(StatusCode::kInvalidArgument, path + ": no vertices");
  if (num_vertices > std::numeric_limits<uint32_t>::max() - 1) {
    return Status(StatusCode::kInvalidArgument, path + ": too many vertices");
  }
  if (frame->faces.size() == 0) return Status(StatusCode::kInvalidArgument, path + ": no faces");
  // Indices are checked here, once all vertices are known (OBJ faces may precede vertices).
  const bool one_based = kind == FileKind::kObj;
  for (size_t p = 0; p < frame->faces.size(); ++p) {
    for (uint64_t c = frame->faces.offsets[p]; c < frame->faces.offsets[p + 1]; ++c) {
      const uint32_t index = frame->faces.corners[c];
      if (index < num_vertices) continue;
      const uint32_t line = frame->faces.lines[p];
      const std::string where = line != 0 ? path + ":" + std::to_string(line) + ": "
                                          : path + ": face " + std::to_string(p) + ": ";
      return Status(StatusCode::kInvalidArgument,
                    where + "vertex index " +
                        std::to_string(uint64_t{index} + (one_based ? 1 : 0)) + " out of range (" +
                        std::to_string(num_vertices) + " vertices, indices " +
                        (one_based ? "1-based" : "0-based") + ")");
    }
  }
  return OkStatus();
}

// Fan triangulation (c0, ci, ci+1), i = 1 .. n-2, in polygon order.
void Triangulate(const FaceList& faces, std::vector<uint32_t>* triangles, uint64_t* num_split) {
  size_t total = 0;
  for (size_t p = 0; p < faces.size(); ++p) total += faces.offsets[p + 1] - faces.offsets[p] - 2;
  triangles->clear();
  triangles->reserve(total * 3);
  *num_split = 0;
  for (size_t p = 0; p < faces.size(); ++p) {
    const uint32_t* c = faces.corners.data() + faces.offsets[p];
    const size_t n = faces.offsets[p + 1] - faces.offsets[p];
    if (n > 3) ++*num_split;
    for (size_t i = 1; i + 1 < n; ++i) {
      triangles->push_back(c[0]);
      triangles->push_back(c[i]);
      triangles->push_back(c[i + 1]);
    }
  }
}

// Frame 0's triangles and attributes into `animation` (num_vertices set).
Status TriangulateReference(const std::string& path, ReferenceFrame* reference,
                            AnimatedMesh* animation, uint64_t* num_split) {
  Triangulate(reference->faces, &animation->triangles, num_split);
  animation->attributes = TriangulateAttributes(reference->faces, animation->triangles,
                                                std::move(reference->info.attributes));
  // The parsers checked what the file could get wrong; this guards the conversion itself.
  const Status status =
      base::CheckMeshAttributes(animation->attributes, animation->num_vertices,
                                animation->triangles.data(), animation->num_triangles());
  if (!status.ok()) return Status(StatusCode::kInternal, path + ": " + status.message());
  return OkStatus();
}

void FillReport(const ReferenceFrame& reference, const AnimatedMesh& animation, uint64_t num_split,
                uint64_t bytes, MeshReport* report) {
  report->format = reference.info.format;
  report->num_frames = animation.num_frames;
  report->num_input_faces = reference.faces.size();
  report->num_polygons_split = num_split;
  report->bytes_read = bytes;
  AnalyzeTopology(animation.num_vertices, animation.triangles.data(), animation.num_triangles(),
                  animation.positions.data(), report);
}

Result<AnimationReadResult> ReadFolder(const std::string& dir, const ReadOptions& options) {
  std::vector<FrameFile> files;
  FileKind kind = FileKind::kObj;
  Status status = ListFrameFiles(dir, &files, &kind);
  if (!status.ok()) return status;
  if (files.size() > std::numeric_limits<uint32_t>::max()) {
    return Status(StatusCode::kInvalidArgument, "too many frames in " + dir);
  }
  const uint32_t num_frames = static_cast<uint32_t>(files.size());

  ReferenceFrame reference;
  {
    FileBuffer buffer;
    status = ReadReference(kind, files[0].path, &buffer, &reference);
    if (!status.ok()) return WithPrefix(status, "frame 0: ");
  }
  const uint32_t num_vertices = static_cast<uint32_t>(reference.positions.size() / 3);
  const size_t frame_floats = size_t{num_vertices} * 3;
  if (frame_floats != 0 &&
      num_frames > std::numeric_limits<size_t>::max() / sizeof(float) / frame_floats) {
    return Status(StatusCode::kResourceExhausted, "animation too large for memory: " + dir);
  }

  // Allocation guard: every format needs at least one byte per coordinate, so F frames of V
  // vertices need 3 V F bytes of files. Hostile folders (many tiny files after a huge frame 0)
  // are refused here instead of committing memory that the files could never fill.
  uint64_t bytes_on_disk = 0;
  for (const FrameFile& file : files) {
    std::error_code size_ec;
    const uintmax_t size = fs::file_size(file.path, size_ec);
    if (!size_ec) bytes_on_disk += size;
  }
  if (uint64_t{num_frames} * frame_floats > bytes_on_disk) {
    for (uint32_t f = 1; f < num_frames; ++f) {
      std::error_code size_ec;
      const uintmax_t size = fs::file_size(files[f].path, size_ec);
      if (!size_ec && size < frame_floats) {
        return Status(StatusCode::kInvalidArgument,
                      "frame " + std::to_string(f) + ": " + files[f].path + " has " +
                          std::to_string(size) + " bytes, too few for the " +
                          std::to_string(num_vertices) + " vertices of frame 0 (" +
                          files[0].file_name + ")");
      }
    }
  }

  AnimationReadResult result;
  AnimatedMesh& animation = result.animation;
  animation.num_vertices = num_vertices;
  animation.num_frames = num_frames;
  try {
    animation.positions.resize(frame_floats * num_frames);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("cannot allocate " + std::to_string(num_frames) + " frames of " +
                       std::to_string(num_vertices) + " vertices for " + dir);
  }
  std::copy(reference.positions.begin(), reference.positions.end(), animation.positions.begin());
  animation.frame_names.reserve(num_frames);
  for (const FrameFile& file : files) animation.frame_names.push_back(file.stem);

  const unsigned threads = EffectiveThreads(options.threads, num_frames - 1);
  struct Scratch {
    FileBuffer buffer;
    std::vector<float> positions;
  };
  std::vector<Scratch> scratch(threads);
  std::vector<uint64_t> bytes(num_frames, 0);
  bytes[0] = reference.bytes;
  status = ParallelFor(num_frames - 1, threads, [&](size_t item, unsigned worker) -> Status {
    const uint32_t f = static_cast<uint32_t>(item + 1);
    const FrameFile& file = files[f];
    const std::string prefix = "frame " + std::to_string(f) + ": ";
    Scratch& s = scratch[worker];
    Status frame_status = s.buffer.Read(file.path);
    if (!frame_status.ok()) return WithPrefix(frame_status, prefix);
    bytes[f] = s.buffer.size();
    FaceSink sink = FaceSink::Comparing(&reference.faces);
    ParsedFileInfo info;
    frame_status = ParseBuffer(kind, s.buffer, file.path, &s.positions, &sink, &info);
    if (!frame_status.ok()) return WithPrefix(frame_status, prefix);
    if (s.positions.size() != frame_floats) {
      return Status(StatusCode::kInvalidArgument, prefix + file.path + " has " +
                                                      std::to_string(s.positions.size() / 3) +
                                                      " vertices, frame 0 (" + files[0].file_name +
                                                      ") has " + std::to_string(num_vertices));
    }
    const std::string count_mismatch = sink.CountMismatch();
    if (!count_mismatch.empty()) {
      return Status(StatusCode::kInvalidArgument, prefix + file.path + " has " + count_mismatch +
                                                      " (" + files[0].file_name + ")");
    }
    std::memcpy(animation.positions.data() + size_t{f} * frame_floats, s.positions.data(),
                frame_floats * sizeof(float));
    return OkStatus();
  });
  if (!status.ok()) return status;

  uint64_t num_split = 0;
  status = TriangulateReference(files[0].path, &reference, &animation, &num_split);
  if (!status.ok()) return status;
  uint64_t total_bytes = 0;
  for (uint64_t b : bytes) total_bytes += b;
  FillReport(reference, animation, num_split, total_bytes, &result.report);
  return result;
}

Result<AnimationReadResult> ReadFile(const std::string& path) {
  FileKind kind;
  const fs::path p(path);
  if (!KindFromExtension(p.extension().string(), &kind)) {
    return Status(StatusCode::kInvalidArgument,
                  path + ": not a mesh file name (expected .obj, .ply or .off)");
  }
  ReferenceFrame reference;
  FileBuffer buffer;
  Status status = ReadReference(kind, path, &buffer, &reference);
  if (!status.ok()) return status;
  AnimationReadResult result;
  AnimatedMesh& animation = result.animation;
  animation.num_vertices = static_cast<uint32_t>(reference.positions.size() / 3);
  animation.num_frames = 1;
  animation.positions = std::move(reference.positions);
  animation.frame_names = {p.stem().string()};
  uint64_t num_split = 0;
  status = TriangulateReference(path, &reference, &animation, &num_split);
  if (!status.ok()) return status;
  FillReport(reference, animation, num_split, reference.bytes, &result.report);
  return result;
}

}  // namespace
}  // namespace ddc::mesh

namespace ddc {

Result<AnimationReadResult> ReadAnimationFolder(const std::string& dir,
                                                const ReadOptions& options) {
  try {
    return mesh::ReadFolder(dir, options);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory reading " + dir);
  }
}

Result<AnimationReadResult> ReadMeshFile(const std::string& path) {
  try {
    return mesh::ReadFile(path);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory reading " + path);
  }
}

Result<MeshReport> AnalyzeAnimation(const AnimatedMesh& animation) {
  Status status = ValidateAnimation(animation);
  if (!status.ok()) return status;
  MeshReport report;
  report.num_frames = animation.num_frames;
  report.num_input_faces = animation.num_triangles();
  try {
    mesh::AnalyzeTopology(animation.num_vertices, animation.triangles.data(),
                          animation.num_triangles(), animation.positions.data(), &report);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory analyzing an animation");
  }
  return report;
}

}  // namespace ddc
