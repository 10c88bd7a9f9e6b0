// SPDX-License-Identifier: Apache-2.0
// ReadGltfAnimation: loads the file (gltf_load.cc), reads the scene (gltf_scene.cc), samples the
// animation at its frame times (gltf_evaluate.cc) and welds the vertices (trajectory_weld.cc).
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

    AnimationReadResult result;
    std::vector<uint32_t> triangles;
    uint64_t num_input = 0;
    uint32_t group = 0;
    for (const mesh::GltfInstance& instance : scene.value().instances) {
      for (const mesh::GltfPrimitive& primitive : instance.primitives) {
        for (uint32_t index : primitive.triangles) {
          triangles.push_back(static_cast<uint32_t>(num_input + index));
        }
        result.face_group.insert(result.face_group.end(), primitive.triangles.size() / 3, group);
        num_input += primitive.num_vertices();
        ++group;
      }
    }
    if (num_input > UINT32_MAX / 4 || times.value().size() > UINT32_MAX) {
      return InvalidArgument(path + ": too many vertices or frames");
    }
    const uint32_t num_frames = static_cast<uint32_t>(times.value().size());
    std::vector<float> positions(size_t{num_frames} * num_input * 3);
    for (uint32_t f = 0; f < num_frames; ++f) {
      const Status evaluated = mesh::EvaluateScene(model, scene.value(), times.value()[f],
                                                   positions.data() + size_t{f} * num_input * 3);
      if (!evaluated.ok()) {
        return InvalidArgument(path + ": " + scene.value().animation_label + " frame " +
                               std::to_string(f) + ": " + evaluated.message());
      }
    }

    AnimatedMesh& animation = result.animation;
    animation.num_frames = num_frames;
    animation.frame_times = std::move(times.value());
    result.welded_vertex_of_input =
        mesh::WeldByTrajectory(positions, static_cast<uint32_t>(num_input), num_frames,
                               &animation.num_vertices, &animation.positions);
    animation.triangles.reserve(triangles.size());
    for (uint32_t index : triangles) {
      animation.triangles.push_back(result.welded_vertex_of_input[index]);
    }
    Result<MeshReport> report = AnalyzeAnimation(animation);
    if (!report.ok()) {
      return InvalidArgument(path +
                             ": the sampled animation is not valid: " + report.status().message());
    }
    result.report = report.value();
    std::error_code ec;
    result.report.bytes_read = std::filesystem::file_size(path, ec);
    return result;
  } catch (const std::bad_alloc&) {
    return OutOfMemory(path + ": out of memory reading the glTF file");
  }
}

}  // namespace ddc
