// SPDX-License-Identifier: Apache-2.0
#include "mesh/sampled_scene.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "base/status_builders.h"
#include "mesh/trajectory_weld.h"

namespace ddc::mesh {
namespace {

// Names index by value; control bytes, which label names may not hold (an exporter's stray
// newline), become '_'.
uint32_t IndexOfName(std::string name, std::vector<std::string>* names,
                     std::unordered_map<std::string, uint32_t>* index_of_name) {
  for (char& c : name) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '_';
  }
  const auto inserted = index_of_name->emplace(name, static_cast<uint32_t>(names->size()));
  if (inserted.second) names->push_back(name);
  return inserted.first->second;
}

// Per-corner texture coordinates: one entry per distinct (u, v) bit pattern, in order of first
// use, so that equal UVs share an entry and seams (welded vertices of different UVs) differ.
void CornerTexcoords(const SceneGeometry& geometry, MeshAttributes* attributes) {
  std::unordered_map<uint64_t, uint32_t> entry_of_bits;
  attributes->texcoord_indices.reserve(geometry.triangles.size());
  for (const uint32_t input : geometry.triangles) {
    const float* uv = &geometry.texcoords[size_t{input} * 2];
    uint64_t bits;
    std::memcpy(&bits, uv, sizeof bits);
    const auto inserted =
        entry_of_bits.emplace(bits, static_cast<uint32_t>(attributes->texcoords.size() / 2));
    if (inserted.second) attributes->texcoords.insert(attributes->texcoords.end(), uv, uv + 2);
    attributes->texcoord_indices.push_back(inserted.first->second);
  }
}

// A welded vertex's colour is that of the first input vertex welded into it.
void WeldedColors(const SceneGeometry& geometry, const std::vector<uint32_t>& welded_of_input,
                  uint32_t num_welded, MeshAttributes* attributes) {
  const uint32_t channels = geometry.color_channels;
  attributes->color_channels = channels;
  attributes->colors.resize(size_t{num_welded} * channels);
  std::vector<char> done(num_welded, 0);
  for (size_t input = 0; input < welded_of_input.size(); ++input) {
    const uint32_t w = welded_of_input[input];
    if (done[w]) continue;
    done[w] = 1;
    std::memcpy(&attributes->colors[size_t{w} * channels], &geometry.colors[input * 4],
                channels * sizeof(float));
  }
}

MeshAttributes SceneAttributes(SceneGeometry& geometry,
                               const std::vector<uint32_t>& welded_of_input, uint32_t num_welded) {
  MeshAttributes attributes;
  if (!geometry.texcoords.empty()) CornerTexcoords(geometry, &attributes);
  if (geometry.color_channels != 0) {
    WeldedColors(geometry, welded_of_input, num_welded, &attributes);
  }
  attributes.face_groups = std::move(geometry.face_groups);
  attributes.group_names = std::move(geometry.group_names);
  if (geometry.any_material) {
    attributes.material_names = std::move(geometry.material_names);
    uint32_t none = SceneGeometry::kNoMaterial;  // the index of "", added when first needed
    attributes.face_materials = std::move(geometry.material_of_face);
    for (uint32_t& material : attributes.face_materials) {
      if (material != SceneGeometry::kNoMaterial) continue;
      if (none == SceneGeometry::kNoMaterial) {
        none = static_cast<uint32_t>(attributes.material_names.size());
        attributes.material_names.emplace_back();
      }
      material = none;
    }
  }
  return attributes;
}

}  // namespace

void SceneGeometry::Add(const ScenePart& part) {
  const size_t first = static_cast<size_t>(num_input);
  const uint64_t base = part.vertices_from >= 0 ? static_cast<uint64_t>(part.vertices_from) : first;
  for (const uint32_t index : *part.triangles) {
    triangles.push_back(static_cast<uint32_t>(base + index));
  }
  num_input += part.num_vertices;
  const size_t num_faces = part.triangles->size() / 3;
  face_groups.insert(face_groups.end(), num_faces,
                     IndexOfName(part.group, &group_names, &group_of_name_));
  uint32_t material = kNoMaterial;
  if (part.material != nullptr) {
    any_material = true;
    material = IndexOfName(*part.material, &material_names, &material_of_name_);
  }
  material_of_face.insert(material_of_face.end(), num_faces, material);

  // Texture coordinates and colours start with the first part that has them (earlier parts
  // get the defaults then), so inputs without any keep both empty.
  if (part.texcoords != nullptr || !texcoords.empty()) {
    texcoords.resize(first * 2, 0.0f);
    if (part.texcoords != nullptr) {
      texcoords.insert(texcoords.end(), part.texcoords,
                       part.texcoords + size_t{part.num_vertices} * 2);
    } else {
      texcoords.resize(static_cast<size_t>(num_input) * 2, 0.0f);
    }
  }
  if (part.colors != nullptr || color_channels != 0) {
    colors.resize(first * 4, 1.0f);
    colors.resize(static_cast<size_t>(num_input) * 4, 1.0f);
    if (part.colors != nullptr) {
      if (part.color_channels == 4) color_channels = 4;
      if (color_channels == 0) color_channels = 3;
      // Clamped into [0, 1] (NaN read as 0): some exporters overshoot, and the attributes'
      // contract holds colours to that range.
      for (uint32_t v = 0; v < part.num_vertices; ++v) {
        for (uint32_t c = 0; c < part.color_channels; ++c) {
          const float value = part.colors[size_t{v} * part.color_channels + c];
          colors[(first + v) * 4 + c] = value >= 0.0f ? std::min(value, 1.0f) : 0.0f;
        }
      }
    }
  }
}

Result<AnimationReadResult> SampleScene(const std::string& path, const std::string& label,
                                        SceneGeometry geometry, std::vector<double> times,
                                        const SceneEvaluator& evaluate) {
  const uint64_t num_input = geometry.num_input;
  if (num_input > UINT32_MAX / 4 || times.size() > UINT32_MAX) {
    return InvalidArgument(path + ": too many vertices or frames");
  }
  const uint32_t num_frames = static_cast<uint32_t>(times.size());
  std::vector<float> positions(size_t{num_frames} * num_input * 3);
  for (uint32_t f = 0; f < num_frames; ++f) {
    const Status evaluated = evaluate(times[f], positions.data() + size_t{f} * num_input * 3);
    if (!evaluated.ok()) {
      return InvalidArgument(path + ": " + label + " frame " + std::to_string(f) + ": " +
                             evaluated.message());
    }
  }

  AnimationReadResult result;
  AnimatedMesh& animation = result.animation;
  animation.num_frames = num_frames;
  animation.frame_times = std::move(times);
  result.welded_vertex_of_input =
      WeldByTrajectory(positions, static_cast<uint32_t>(num_input), num_frames,
                       &animation.num_vertices, &animation.positions);
  animation.triangles.reserve(geometry.triangles.size());
  for (const uint32_t index : geometry.triangles) {
    animation.triangles.push_back(result.welded_vertex_of_input[index]);
  }
  animation.attributes =
      SceneAttributes(geometry, result.welded_vertex_of_input, animation.num_vertices);
  Result<MeshReport> report = AnalyzeAnimation(animation);
  if (!report.ok()) {
    return InvalidArgument(path +
                           ": the sampled animation is not valid: " + report.status().message());
  }
  result.report = report.value();
  std::error_code ec;
  result.report.bytes_read = std::filesystem::file_size(path, ec);
  return result;
}

}  // namespace ddc::mesh
