// SPDX-License-Identifier: Apache-2.0
// ReadGltfAnimation: loads the file (gltf_load.cc), reads the scene (gltf_scene.cc), samples the
// animation at its frame times (gltf_evaluate.cc) and welds the vertices (sampled_scene.cc).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "base/status_builders.h"
#include "base/status_macros.h"
#include "ddcodec/animation_io.h"
#include "mesh/gltf_scene.h"
#include "mesh/sample_times.h"
#include "mesh/sampled_scene.h"

namespace ddc {
namespace {

std::string LowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

// The chosen animation's frame times (see GltfReadOptions).
Result<std::vector<double>> FrameTimes(const mesh::GltfScene& scene, double fps,
                                       const std::string& path) {
  std::vector<double> keys;
  for (const mesh::GltfChannel& channel : scene.channels) {
    keys.insert(keys.end(), channel.sampler.times.begin(), channel.sampler.times.end());
  }
  return mesh::SampleTimes(std::move(keys), fps, path + ": " + scene.animation_label);
}

}  // namespace

bool IsGltfPath(const std::string& path) {
  const std::string extension = LowerExtension(path);
  return extension == ".glb" || extension == ".gltf";
}

Result<AnimationReadResult> ReadGltfAnimation(const std::string& path,
                                              const GltfReadOptions& options) {
  if (!std::isfinite(options.fps) || options.fps < 0) {
    return InvalidArgument(path + ": fps must be finite and >= 0, not " +
                           std::to_string(options.fps));
  }
  try {
    tinygltf::Model model;
    DDC_RETURN_IF_ERROR(mesh::LoadGltfModel(path, &model));
    Result<mesh::GltfScene> scene = mesh::ReadGltfScene(model, options.animation, path);
    if (!scene.ok()) return scene.status();
    Result<std::vector<double>> times = FrameTimes(scene.value(), options.fps, path);
    if (!times.ok()) return times.status();

    mesh::SceneGeometry geometry;
    for (const mesh::GltfInstance& instance : scene.value().instances) {
      std::vector<uint64_t> first_vertex;  // per primitive of the instance
      for (const mesh::GltfPrimitive& primitive : instance.primitives) {
        first_vertex.push_back(geometry.num_input);
        mesh::ScenePart part;
        part.triangles = &primitive.triangles;
        part.num_vertices = primitive.num_vertices();
        if (primitive.shares >= 0) {
          part.vertices_from = static_cast<int64_t>(first_vertex[primitive.shares]);
        }
        part.texcoords = primitive.texcoords.empty() ? nullptr : primitive.texcoords.data();
        part.colors = primitive.colors.empty() ? nullptr : primitive.colors.data();
        part.color_channels = primitive.color_channels;
        part.group = primitive.group;
        part.material = primitive.has_material ? &primitive.material : nullptr;
        geometry.Add(part);
      }
    }
    return mesh::SampleScene(
        path, scene.value().animation_label, std::move(geometry), std::move(times.value()),
        [&](double t, float* out) { return mesh::EvaluateScene(model, scene.value(), t, out); });
  } catch (const std::bad_alloc&) {
    return OutOfMemory(path + ": out of memory reading the glTF file");
  }
}

}  // namespace ddc
