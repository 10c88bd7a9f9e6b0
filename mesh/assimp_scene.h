// SPDX-License-Identifier: Apache-2.0
// An imported aiScene as ReadAssimpAnimation evaluates it: the meshes the node hierarchy
// draws (depth first, in node order), their bones and morph targets, and the chosen
// animation's channels matched to nodes and meshes, read and checked once; then per time,
// the node transforms and every drawn vertex. Private to mesh/ (includes Assimp's headers).
#ifndef DDC_MESH_ASSIMP_SCENE_H_
#define DDC_MESH_ASSIMP_SCENE_H_

#include <assimp/scene.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/status.h"
#include "mesh/assimp_channels.h"

namespace ddc::mesh {

// One mesh as one node draws it.
struct AssimpInstance {
  int node = -1;  // index into AssimpScene::nodes
  const aiMesh* mesh = nullptr;
  unsigned mesh_index = 0;                 // into aiScene::mMeshes
  std::string label;                       // "mesh 2 'Body'" for messages
  std::vector<uint32_t> triangles;         // into the mesh's vertices
  std::vector<int> bone_nodes;             // per aiBone: the node it follows
  const aiMeshMorphAnim* morph = nullptr;  // the animation's morph channel, if any
};

struct AssimpScene {
  std::vector<const aiNode*> nodes;        // depth first from the root, in child order
  std::vector<int> parent;                 // per node; -1 for the root
  std::vector<const aiNodeAnim*> channel;  // per node: its animation channel, or null
  std::vector<NodeTrs> rest;               // per animated node: its own transform as T, R, S
  std::vector<AssimpInstance> instances;   // in drawing order
  double ticks_per_second = 25;            // of the chosen animation (0 read as 25)
  std::vector<double> key_times;           // every key of the animation, in seconds
  std::string animation_label;             // "animation 'walk'" or "animation 3"
};

// Reads the meshes drawn by scene's node hierarchy and the animation chosen by `animation`
// (a name, else a decimal index; empty = the first). `file` prefixes messages.
Result<AssimpScene> ReadAssimpScene(const aiScene& scene, const std::string& animation,
                                    const std::string& file);

// Every instance's vertices at `seconds`, concatenated in drawing order, into out (3 floats
// per vertex). kInvalidArgument (naming the instance) for a non-finite result.
Status EvaluateAssimpScene(const AssimpScene& scene, double seconds, float* out);

}  // namespace ddc::mesh

#endif  // DDC_MESH_ASSIMP_SCENE_H_
