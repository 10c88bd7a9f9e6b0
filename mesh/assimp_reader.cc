// SPDX-License-Identifier: Apache-2.0
// ReadAssimpAnimation: imports the file with Assimp (one Importer per call, no logger), reads
// the scene (assimp_scene.cc), samples the animation (assimp_evaluate.cc) at the times
// sample_times.cc gives, and welds the vertices (sampled_scene.cc).
#include <assimp/material.h>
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

// What one drawn mesh gives the attributes: texture coordinate and colour channel 0 (Assimp's
// texture origin is the bottom left already, as OBJ's), its name as the group ("mesh<i>" when
// unnamed) and its material's AI_MATKEY_NAME ("material<i>" when unnamed).
struct Surface {
  std::vector<float> texcoords, colors;
  std::string group, material;
  bool has_material = false;
};

Surface SurfaceOf(const aiScene& scene, const mesh::AssimpInstance& instance) {
  const aiMesh& m = *instance.mesh;
  Surface surface;
  if (m.HasTextureCoords(0)) {
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      surface.texcoords.push_back(static_cast<float>(m.mTextureCoords[0][v].x));
      surface.texcoords.push_back(static_cast<float>(m.mTextureCoords[0][v].y));
    }
  }
  if (m.HasVertexColors(0)) {
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiColor4D& c = m.mColors[0][v];
      surface.colors.insert(surface.colors.end(),
                            {static_cast<float>(c.r), static_cast<float>(c.g),
                             static_cast<float>(c.b), static_cast<float>(c.a)});
    }
  }
  surface.group = m.mName.length > 0 ? std::string(m.mName.C_Str())
                                     : "mesh" + std::to_string(instance.mesh_index);
  if (m.mMaterialIndex < scene.mNumMaterials && scene.mMaterials != nullptr &&
      scene.mMaterials[m.mMaterialIndex] != nullptr) {
    aiString name;
    surface.has_material = true;
    surface.material =
        scene.mMaterials[m.mMaterialIndex]->Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS &&
                name.length > 0
            ? std::string(name.C_Str())
            : "material" + std::to_string(m.mMaterialIndex);
  }
  return surface;
}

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
    for (const mesh::AssimpInstance& instance : assimp.instances) {
      const Surface surface = SurfaceOf(*scene, instance);
      mesh::ScenePart part;
      part.triangles = &instance.triangles;
      part.num_vertices = instance.mesh->mNumVertices;
      part.texcoords = surface.texcoords.empty() ? nullptr : surface.texcoords.data();
      part.colors = surface.colors.empty() ? nullptr : surface.colors.data();
      part.color_channels = 4;
      part.group = surface.group;
      part.material = surface.has_material ? &surface.material : nullptr;
      geometry.Add(part);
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
