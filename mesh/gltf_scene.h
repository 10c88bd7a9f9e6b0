// SPDX-License-Identifier: Apache-2.0
// The glTF scene as ReadGltfAnimation evaluates it: the mesh primitives to draw (geometry,
// morph targets, skin influences) and the animation channels, read once; then per time, node
// transforms and morph weights evaluated and the primitives' vertices produced.
#ifndef DDC_MESH_GLTF_SCENE_H_
#define DDC_MESH_GLTF_SCENE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/status.h"
#include "mesh/gltf_internal.h"

namespace ddc::mesh {

struct GltfPrimitive {
  std::vector<float> positions;             // num_vertices x 3
  std::vector<uint32_t> triangles;          // into positions
  std::vector<std::vector<float>> targets;  // per morph target: num_vertices x 3 displacements
  std::vector<uint32_t> joints;             // num_vertices x influences (indices into skin)
  std::vector<float> weights;               // num_vertices x influences
  int influences = 0;                       // 0, 4 or 8
  uint32_t num_vertices() const { return static_cast<uint32_t>(positions.size() / 3); }
};

// A node that draws a mesh: its primitives, the node and its skin (-1: none).
struct GltfInstance {
  int node = -1;
  int mesh = -1;
  int skin = -1;
  std::vector<GltfPrimitive> primitives;
};

struct GltfChannel {
  int node = -1;
  enum class Path { kTranslation, kRotation, kScale, kWeights } path = Path::kTranslation;
  Sampler sampler;
};

struct GltfScene {
  std::vector<GltfInstance> instances;
  std::vector<int> parent;                       // per node; -1 for roots
  std::vector<std::vector<float>> inverse_bind;  // per skin: joints x 16
  std::vector<GltfChannel> channels;             // of the chosen animation
  std::string animation_label;                   // "animation 'name'" or "animation 3"
};

// Reads the geometry of the default scene and the animation chosen by `animation` (a name,
// else a decimal index; empty = the first). `file` prefixes messages.
Result<GltfScene> ReadGltfScene(const tinygltf::Model& model, const std::string& animation,
                                const std::string& file);

// Every instance's primitives' vertices at time t, concatenated, into out (3 per vertex).
Status EvaluateScene(const tinygltf::Model& model, const GltfScene& scene, double t, float* out);

}  // namespace ddc::mesh

#endif  // DDC_MESH_GLTF_SCENE_H_
