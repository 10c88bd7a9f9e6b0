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
  std::vector<float> texcoords;             // TEXCOORD_0 as (u, 1 - v): OBJ's origin; or empty
  std::vector<float> colors;                // COLOR_0: num_vertices x color_channels, or empty
  uint32_t color_channels = 0;              // 3 or 4 with colors
  // >= 0: an earlier primitive of the instance with the same vertex accessors, whose
  // vertices `triangles` index; this one then has no vertices of its own (nothing above
  // `triangles` is read), so shared vertices are evaluated and welded once.
  int shares = -1;
  std::string group;  // GltfGroupName
  bool has_material = false;
  std::string material;  // GltfMaterialName, when has_material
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

// TEXCOORD_0 (as stored) and COLOR_0 of a plain (not Draco) primitive into out, whose positions
// are read: VEC2 / VEC3 or VEC4 accessors of one value per vertex, float or normalized integers.
Status ReadSurfaceAttributes(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                             const std::string& what, GltfPrimitive* out);
// v = 1 - v for every (u, v): glTF's texture origin is the top left, OBJ's the bottom left.
void FlipTexcoordsV(std::vector<float>* texcoords);
// Primitive p of mesh m's group: its extras' kGltfGroupExtra string, else the mesh's name
// ("mesh<m>" when unnamed), followed by "/<p>" when the mesh has several primitives.
std::string GltfGroupName(const tinygltf::Model& model, int mesh, size_t primitive);
// The material's name, "material<i>" when unnamed; kInvalidArgument when it does not exist.
Result<std::string> GltfMaterialName(const tinygltf::Model& model, int material,
                                     const std::string& what);

// Every instance's primitives' vertices at time t, concatenated, into out (3 per vertex).
Status EvaluateScene(const tinygltf::Model& model, const GltfScene& scene, double t, float* out);

}  // namespace ddc::mesh

#endif  // DDC_MESH_GLTF_SCENE_H_
