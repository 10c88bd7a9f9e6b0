// SPDX-License-Identifier: Apache-2.0
// ReadAssimpAnimation: imports the file with Assimp (one Importer per call, no logger), reads
// the scene (assimp_scene.cc), samples the animation (assimp_evaluate.cc) at the times
// sample_times.cc gives, and welds the vertices (trajectory_weld.cc).
#include <assimp/postprocess.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "base/status_builders.h"
#include "ddcodec/animation_io.h"
#include "mesh/assimp_scene.h"
#include "mesh/sample_times.h"
#include "mesh/trajectory_weld.h"

namespace ddc {
namespace {

// Triangulate only: nothing that reorders or merges vertices (ReadAssimpAnimation welds by
// trajectory itself); ValidateDataStructure rejects inconsistent scenes of hostile files.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;

}  // namespace

bool HasAssimpSupport() { return true; }

Result<AnimationReadResult> ReadAssimpAnimation(const std::string& path,
                                                const AssimpReadOptions& options) {
  if (!std::isfinite(options.fps) || options.fps < 0) {
    return InvalidArgument(path + ": fps must be finite and >= 0, not " +
                           std::to_string(options.fps));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return IoError(path + ": " +
                   (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  }
  try {
    Assimp::Importer importer;  // per call: Assimp's importers keep state in it
    const aiScene* scene = importer.ReadFile(path, kImportFlags);
    if (scene == nullptr) {
      return InvalidArgument(path + ": Assimp cannot read it: " + importer.GetErrorString());
    }
    Result<mesh::AssimpScene> read = mesh::ReadAssimpScene(*scene, options.animation, path);
    if (!read.ok()) return read.status();
    const mesh::AssimpScene& assimp = read.value();
    Result<std::vector<double>> times =
        mesh::SampleTimes(assimp.key_times, options.fps, path + ": " + assimp.animation_label);
    if (!times.ok()) return times.status();

    AnimationReadResult result;
    std::vector<uint32_t> triangles;
    uint64_t num_input = 0;
    uint32_t group = 0;
    for (const mesh::AssimpInstance& instance : assimp.instances) {
      for (uint32_t index : instance.triangles) {
        triangles.push_back(static_cast<uint32_t>(num_input + index));
      }
      result.face_group.insert(result.face_group.end(), instance.triangles.size() / 3, group);
      num_input += instance.mesh->mNumVertices;
      ++group;
    }
    if (num_input > UINT32_MAX / 4 || times.value().size() > UINT32_MAX) {
      return InvalidArgument(path + ": too many vertices or frames");
    }
    const uint32_t num_frames = static_cast<uint32_t>(times.value().size());
    std::vector<float> positions(size_t{num_frames} * num_input * 3);
    for (uint32_t f = 0; f < num_frames; ++f) {
      const Status evaluated = mesh::EvaluateAssimpScene(
          assimp, times.value()[f], positions.data() + size_t{f} * num_input * 3);
      if (!evaluated.ok()) {
        return InvalidArgument(path + ": " + assimp.animation_label + " frame " +
                               std::to_string(f) + ": " + evaluated.message());
      }
    }

    AnimatedMesh& animation = result.animation;
    animation.num_frames = num_frames;
    result.welded_vertex_of_input =
        mesh::WeldByTrajectory(positions, static_cast<uint32_t>(num_input), num_frames,
                               &animation.num_vertices, &animation.positions);
    animation.triangles.reserve(triangles.size());
    for (uint32_t index : triangles) {
      animation.triangles.push_back(result.welded_vertex_of_input[index]);
    }
    animation.frame_times = std::move(times.value());
    Result<MeshReport> report = AnalyzeAnimation(animation);
    if (!report.ok()) {
      return InvalidArgument(path +
                             ": the sampled animation is not valid: " + report.status().message());
    }
    result.report = report.value();
    result.report.bytes_read = std::filesystem::file_size(path, ec);
    return result;
  } catch (const std::bad_alloc&) {
    return OutOfMemory(path + ": out of memory reading the file with Assimp");
  } catch (const std::exception& e) {  // Assimp's importers may throw through ReadFile
    return InvalidArgument(path + ": Assimp cannot read it: " + e.what());
  }
}

}  // namespace ddc
