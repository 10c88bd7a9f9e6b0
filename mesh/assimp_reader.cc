// SPDX-License-Identifier: Apache-2.0
// ReadAssimpAnimation: imports the file with Assimp (one Importer per call, no logger), reads
// the scene (assimp_scene.cc), samples the animation (assimp_evaluate.cc) at the times
// sample_times.cc gives, and welds the vertices (sampled_scene.cc).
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
#include "mesh/sampled_scene.h"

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

    mesh::SceneGeometry geometry;
    uint32_t group = 0;
    for (const mesh::AssimpInstance& instance : assimp.instances) {
      for (uint32_t index : instance.triangles) {
        geometry.triangles.push_back(static_cast<uint32_t>(geometry.num_input + index));
      }
      geometry.face_group.insert(geometry.face_group.end(), instance.triangles.size() / 3, group);
      geometry.num_input += instance.mesh->mNumVertices;
      ++group;
    }
    return mesh::SampleScene(
        path, assimp.animation_label, std::move(geometry), std::move(times.value()),
        [&](double t, float* out) { return mesh::EvaluateAssimpScene(assimp, t, out); });
  } catch (const std::bad_alloc&) {
    return OutOfMemory(path + ": out of memory reading the file with Assimp");
  } catch (const std::exception& e) {  // Assimp's importers may throw through ReadFile
    return InvalidArgument(path + ": Assimp cannot read it: " + e.what());
  }
}

}  // namespace ddc
