// SPDX-License-Identifier: Apache-2.0
// WriteAnimationFolder: format every frame (in parallel) into a temporary sibling folder, then
// rename it into place, so a failure leaves nothing behind and readers never see half a folder.
#include <fcntl.h>  // AT_FDCWD
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc, _GNU_SOURCE)
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "base/frame_names.h"
#include "base/mesh_attributes.h"
#include "base/parallel.h"
#include "base/status_builders.h"
#include "ddcodec/animation_io.h"
#include "mesh/copy_frames.h"
#include "mesh/frame_format.h"

namespace ddc::mesh {
namespace {

namespace fs = std::filesystem;

// The system's text for an errno value (thread-safe, unlike std::strerror).
std::string ErrnoText(int error) {
  return std::error_code(error, std::generic_category()).message();
}

Status WriteWholeFile(const std::string& path, const std::string& bytes) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return IoError("cannot create " + path + ": " + ErrnoText(errno));
  const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), file);
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (written != bytes.size()) {
    return IoError("cannot write " + path + ": " + ErrnoText(write_errno));
  }
  if (!closed) return IoError("cannot write " + path + ": " + ErrnoText(errno));
  return OkStatus();
}

std::string NumberedName(uint32_t f, uint32_t num_frames) {
  size_t width = 4;
  const size_t digits = std::to_string(num_frames > 0 ? num_frames - 1 : 0).size();
  if (digits > width) width = digits;
  std::string name = std::to_string(f);
  return std::string(width - name.size(), '0') + name;
}

// Existing target: refuse, or describe what must happen to it at the end.
enum class Target { kAbsent, kEmptyFolder, kFullFolder };

Status InspectTarget(const fs::path& target, bool overwrite, Target* kind) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) {
    *kind = Target::kAbsent;
    return OkStatus();
  }
  if (!fs::is_directory(status)) {
    return IoError(target.string() + " exists and is not a folder");
  }
  const bool empty = fs::is_empty(target, ec);
  if (ec) return IoError("cannot list " + target.string() + ": " + ec.message());
  if (!empty && !overwrite) {
    return IoError("output folder " + target.string() + " exists and is not empty (use overwrite)");
  }
  *kind = empty ? Target::kEmptyFolder : Target::kFullFolder;
  return OkStatus();
}

// Creates a fresh sibling of target named ".<leaf>.<tag>-<pid>-<n>".
Status MakeSibling(const fs::path& target, const char* tag, bool create, fs::path* out) {
  const std::string base = "." + target.filename().string() + "." + tag + "-" +
                           std::to_string(static_cast<long>(::getpid())) + "-";
  for (unsigned n = 0; n < 10000; ++n) {
    const fs::path candidate = target.parent_path() / (base + std::to_string(n));
    std::error_code ec;
    if (create) {
      if (fs::create_directory(candidate, ec)) {
        *out = candidate;
        return OkStatus();
      }
      if (ec) return IoError("cannot create folder " + candidate.string() + ": " + ec.message());
    } else if (!fs::exists(fs::symlink_status(candidate, ec))) {
      *out = candidate;
      return OkStatus();
    }
  }
  return IoError("cannot find a free temporary name beside " + target.string());
}

// Removes what a failed write created: the temporary folder and the parents made for it.
void CleanUp(const fs::path& temp, const std::vector<fs::path>& created_parents) {
  std::error_code ec;
  if (!temp.empty()) fs::remove_all(temp, ec);
  for (auto it = created_parents.rbegin(); it != created_parents.rend(); ++it) fs::remove(*it, ec);
}

// What a folder is written from: counts, connectivity, names, and the frames on demand.
struct FolderFrames {
  uint32_t num_vertices = 0;
  uint32_t num_frames = 0;
  const std::vector<uint32_t>* triangles = nullptr;
  const std::vector<std::string>* frame_names = nullptr;
  const MeshAttributes* attributes = nullptr;
  const FrameProducer* produce = nullptr;
};

// The counts, triangles and names must make a valid animation: checked on a one-frame probe.
Status CheckFolderFrames(const FolderFrames& frames) {
  if (frames.num_frames == 0)
    return Status(StatusCode::kInvalidArgument, "animation has no frames");
  if (!frames.frame_names->empty() && frames.frame_names->size() != frames.num_frames) {
    return Status(StatusCode::kInvalidArgument, std::to_string(frames.frame_names->size()) +
                                                    " frame names for " +
                                                    std::to_string(frames.num_frames) + " frames");
  }
  AnimatedMesh probe;
  probe.num_vertices = frames.num_vertices;
  probe.num_frames = 1;
  probe.triangles = *frames.triangles;
  probe.positions.assign(size_t{frames.num_vertices} * 3, 0.0f);
  Status status = ValidateAnimation(probe);
  if (!status.ok()) return status;
  status = base::CheckMeshAttributes(*frames.attributes, frames.num_vertices,
                                     frames.triangles->data(), frames.triangles->size() / 3);
  if (!status.ok()) return status;
  return base::CheckFrameNames(*frames.frame_names);
}

Status WriteFolder(const FolderFrames& frames, const std::string& dir, MeshFormat format,
                   const WriteOptions& options) {
  Status status = CheckFolderFrames(frames);
  if (!status.ok()) return status;
  switch (format) {
    case MeshFormat::kObj:
    case MeshFormat::kPlyAscii:
    case MeshFormat::kPlyBinaryLittleEndian:
    case MeshFormat::kPlyBinaryBigEndian:
    case MeshFormat::kOff:
      break;
    default:
      return Status(StatusCode::kInvalidArgument, "unknown mesh format");
  }

  std::error_code ec;
  fs::path target = fs::absolute(fs::path(dir), ec);
  if (ec || dir.empty())
    return Status(StatusCode::kInvalidArgument, "bad output folder '" + dir + "'");
  target = target.lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "out/" -> "out"
  if (!target.has_filename() || target.filename() == "." || target.filename() == ".." ||
      target == target.root_path()) {
    return Status(StatusCode::kInvalidArgument, "bad output folder '" + dir + "'");
  }
  Target kind;
  status = InspectTarget(target, options.overwrite, &kind);
  if (!status.ok()) return status;

  // Missing parents are created now and removed again if anything fails.
  std::vector<fs::path> created_parents;
  for (fs::path p = target.parent_path(); !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    created_parents.insert(created_parents.begin(), p);
    if (p == p.root_path()) break;
  }
  for (const fs::path& p : created_parents) {
    if (!fs::create_directory(p, ec) && ec) {
      CleanUp(fs::path(), created_parents);
      return IoError("cannot create folder " + p.string() + ": " + ec.message());
    }
  }

  fs::path temp;
  status = MakeSibling(target, "tmp", /*create=*/true, &temp);
  if (!status.ok()) {
    CleanUp(fs::path(), created_parents);
    return status;
  }

  const std::string extension = std::string(".") + MeshFormatExtension(format);
  const unsigned threads = EffectiveThreads(options.threads, frames.num_frames);
  FileLayout layout;
  PlanFileLayout(frames.num_vertices, *frames.triangles, *frames.attributes, format, &layout);
  // Per worker: one frame's positions and its bytes.
  std::vector<std::vector<float>> scratch(threads);
  std::vector<std::string> buffers(threads);
  for (std::vector<float>& positions : scratch) positions.resize(size_t{frames.num_vertices} * 3);
  status = ParallelFor(frames.num_frames, threads, [&](size_t item, unsigned worker) -> Status {
    const uint32_t f = static_cast<uint32_t>(item);
    const std::string name =
        frames.frame_names->empty() ? NumberedName(f, frames.num_frames) : (*frames.frame_names)[f];
    std::vector<float>& positions = scratch[worker];
    Status produced = (*frames.produce)(f, positions.data());
    if (!produced.ok()) return produced;
    for (size_t i = 0; i < positions.size(); ++i) {
      if (!std::isfinite(positions[i])) {
        return Status(StatusCode::kInvalidArgument, "frame " + std::to_string(f) + ", vertex " +
                                                        std::to_string(i / 3) +
                                                        ": coordinate is not finite");
      }
    }
    FrameData frame;
    frame.num_vertices = frames.num_vertices;
    frame.positions = positions.data();
    frame.attributes = frames.attributes;
    FormatFrame(frame, layout, format, &buffers[worker]);
    return WriteWholeFile((temp / (name + extension)).string(), buffers[worker]);
  });
  if (!status.ok()) {
    CleanUp(temp, created_parents);
    return status;
  }

  // Put the folder in place. An existing folder is moved aside first and deleted last.
  status = InspectTarget(target, options.overwrite, &kind);  // it may have changed meanwhile
  if (!status.ok()) {
    CleanUp(temp, created_parents);
    return status;
  }
  fs::path backup;
  if (kind == Target::kEmptyFolder) {
    fs::remove(target, ec);
    if (ec) {
      CleanUp(temp, created_parents);
      return IoError("cannot replace empty folder " + target.string() + ": " + ec.message());
    }
  } else if (kind == Target::kFullFolder) {
    // An atomic swap where the file system has one: target then names the new folder and
    // temp the old one, so at no instant is target missing (a SIGKILL leaves one complete
    // folder there, never none).
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(temp, ec);  // the old folder; best effort, the new one is in place
      return OkStatus();
    }
    if (errno != EINVAL && errno != ENOSYS) {
      status = IoError("cannot replace " + target.string() + ": " + ErrnoText(errno));
      CleanUp(temp, created_parents);
      return status;
    }
    // No RENAME_EXCHANGE here: move the old folder aside first.
    status = MakeSibling(target, "old", /*create=*/false, &backup);
    if (status.ok()) {
      fs::rename(target, backup, ec);
      if (ec) status = IoError("cannot move " + target.string() + " aside: " + ec.message());
    }
    if (!status.ok()) {
      CleanUp(temp, created_parents);
      return status;
    }
  }
  fs::rename(temp, target, ec);
  if (ec) {
    status =
        IoError("cannot rename " + temp.string() + " to " + target.string() + ": " + ec.message());
    std::error_code restore_ec;
    if (!backup.empty()) fs::rename(backup, target, restore_ec);
    CleanUp(temp, created_parents);
    return status;
  }
  if (!backup.empty()) fs::remove_all(backup, ec);  // best effort: the new folder is in place
  return OkStatus();
}

Status WriteOneFile(const AnimatedMesh& animation, uint32_t frame, const std::string& path,
                    MeshFormat format, bool overwrite, const std::vector<float>& scalars,
                    const std::string& scalar_name) {
  const Status valid = ValidateAnimation(animation);
  if (!valid.ok()) return valid;
  if (frame >= animation.num_frames) {
    return InvalidArgument("frame " + std::to_string(frame) + " out of range (" +
                           std::to_string(animation.num_frames) + " frames)");
  }
  const bool ply = format == MeshFormat::kPlyAscii ||
                   format == MeshFormat::kPlyBinaryLittleEndian ||
                   format == MeshFormat::kPlyBinaryBigEndian;
  if (!scalars.empty()) {
    if (!ply) return InvalidArgument("per-vertex scalars can only be written to PLY");
    if (scalars.size() != animation.num_vertices) {
      return InvalidArgument(std::to_string(scalars.size()) + " vertex scalars for " +
                             std::to_string(animation.num_vertices) + " vertices");
    }
    for (float x : scalars) {
      if (!std::isfinite(x)) return InvalidArgument("a vertex scalar is not finite");
    }
    if (scalar_name.empty()) return InvalidArgument("empty PLY scalar property name");
    for (char c : scalar_name) {
      const bool ok =
          (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
      if (!ok)
        return InvalidArgument("PLY scalar property name \"" + scalar_name +
                               "\" has a bad character");
    }
  }
  std::error_code ec;
  const fs::path target(path);
  if (fs::exists(target, ec) && !overwrite) return IoError(path + " exists (not overwritten)");
  if (fs::is_directory(target, ec)) return IoError(path + " is a folder");
  FileLayout layout;
  PlanFileLayout(animation.num_vertices, animation.triangles, animation.attributes, format,
                 &layout);
  FrameData data;
  data.num_vertices = animation.num_vertices;
  data.positions = animation.frame(frame);
  data.attributes = &animation.attributes;
  if (!scalars.empty()) {
    data.scalars = scalars.data();
    data.scalar_name = scalar_name;
  }
  std::string bytes;
  FormatFrame(data, layout, format, &bytes);
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  Status status = WriteWholeFile(temp, bytes);
  if (!status.ok()) {
    fs::remove(temp, ec);
    return status;
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    return IoError("cannot rename into " + path + ": " + ec.message());
  }
  return OkStatus();
}

}  // namespace
}  // namespace ddc::mesh

namespace ddc {

Status WriteMeshFile(const AnimatedMesh& animation, uint32_t frame, const std::string& path,
                     MeshFormat format, bool overwrite, const std::vector<float>& vertex_scalars,
                     const std::string& scalar_name) {
  try {
    return mesh::WriteOneFile(animation, frame, path, format, overwrite, vertex_scalars,
                              scalar_name);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory writing " + path);
  }
}

Status WriteAnimationFolder(const AnimatedMesh& animation, const std::string& dir,
                            MeshFormat format, const WriteOptions& options) {
  const Status valid = ValidateAnimation(animation);
  if (!valid.ok()) return valid;
  return WriteAnimationFolder(animation.num_vertices, animation.num_frames, animation.triangles,
                              animation.frame_names, animation.attributes,
                              mesh::CopyFramesOf(animation), dir, format, options);
}

Status WriteAnimationFolder(uint32_t num_vertices, uint32_t num_frames,
                            const std::vector<uint32_t>& triangles,
                            const std::vector<std::string>& frame_names,
                            const MeshAttributes& attributes, const FrameProducer& produce,
                            const std::string& dir, MeshFormat format,
                            const WriteOptions& options) {
  try {
    mesh::FolderFrames frames;
    frames.num_vertices = num_vertices;
    frames.num_frames = num_frames;
    frames.triangles = &triangles;
    frames.frame_names = &frame_names;
    frames.attributes = &attributes;
    frames.produce = &produce;
    return mesh::WriteFolder(frames, dir, format, options);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory writing " + dir);
  }
}

}  // namespace ddc
