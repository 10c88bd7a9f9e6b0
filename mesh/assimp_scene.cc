// SPDX-License-Identifier: Apache-2.0
// ReadAssimpScene: the drawn meshes, their bones and morph targets, and the chosen animation's
// channels, matched by name and checked once, so that evaluation (assimp_evaluate.cc) cannot
// fail on the input's structure.
#include "mesh/assimp_scene.h"

#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::mesh {
namespace {

std::string Quoted(const aiString& name) { return "'" + std::string(name.C_Str()) + "'"; }

bool IsDecimal(const std::string& text) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

Result<unsigned> ChooseAnimation(const aiScene& scene, const std::string& wanted,
                                 const std::string& file) {
  if (scene.mNumAnimations == 0 || scene.mAnimations == nullptr) {
    return InvalidArgument(file + ": no animation");
  }
  if (wanted.empty()) return 0u;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    if (wanted == scene.mAnimations[a]->mName.C_Str()) return a;
  }
  if (IsDecimal(wanted) && std::stoul(wanted) < scene.mNumAnimations) {
    return static_cast<unsigned>(std::stoul(wanted));
  }
  std::string names;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    names += (a ? ", " : "") + Quoted(scene.mAnimations[a]->mName);
  }
  return InvalidArgument(file + ": no animation named or numbered '" + wanted + "' (" +
                         std::to_string(scene.mNumAnimations) + ": " + names + ")");
}

// Depth first from the root, children in order (iterative: hostile files nest deeply).
void CollectNodes(const aiNode* root, AssimpScene* out) {
  std::vector<std::pair<const aiNode*, int>> stack = {{root, -1}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(out->nodes.size());
    out->nodes.push_back(node);
    out->parent.push_back(parent);
    for (unsigned c = node->mNumChildren; c-- > 0;) {
      if (node->mChildren[c] != nullptr) stack.emplace_back(node->mChildren[c], index);
    }
  }
}

bool Finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The mesh's triangles, bones and morph targets, checked against its vertex count.
Status ReadInstance(const aiMesh& mesh, const std::unordered_map<std::string, int>& node_of_name,
                    const std::string& what, AssimpInstance* instance) {
  const unsigned n = mesh.mNumVertices;
  if (n == 0 || mesh.mVertices == nullptr) return OkStatus();  // draws nothing
  for (unsigned v = 0; v < n; ++v) {
    if (!Finite(mesh.mVertices[v])) {
      return InvalidArgument(what + ": vertex " + std::to_string(v) + " is not finite");
    }
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines; Triangulate split polygons
    for (unsigned c = 0; c < 3; ++c) {
      if (face.mIndices[c] >= n) {
        return InvalidArgument(what + ": face " + std::to_string(f) + " uses vertex " +
                               std::to_string(face.mIndices[c]) + " of " + std::to_string(n));
      }
      instance->triangles.push_back(face.mIndices[c]);
    }
  }
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone& bone = *mesh.mBones[b];
    const std::string bone_what = what + " bone " + std::to_string(b) + " " + Quoted(bone.mName);
    const auto found = node_of_name.find(bone.mName.C_Str());
    if (found == node_of_name.end()) return InvalidArgument(bone_what + ": names no node");
    instance->bone_nodes.push_back(found->second);
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
      if (bone.mWeights[w].mVertexId >= n || !std::isfinite(bone.mWeights[w].mWeight)) {
        return InvalidArgument(bone_what + ": weight " + std::to_string(w) +
                               " has a vertex out of range or a non-finite weight");
      }
    }
    const ai_real* m = &bone.mOffsetMatrix.a1;
    for (int i = 0; i < 16; ++i) {
      if (!std::isfinite(m[i])) return InvalidArgument(bone_what + ": offset matrix not finite");
    }
  }
  for (unsigned t = 0; t < mesh.mNumAnimMeshes; ++t) {
    const aiAnimMesh& target = *mesh.mAnimMeshes[t];
    const std::string target_what = what + " morph target " + std::to_string(t);
    if (target.mVertices == nullptr || target.mNumVertices != n) {
      return InvalidArgument(target_what + ": has no positions or not one per vertex");
    }
    for (unsigned v = 0; v < n; ++v) {
      if (!Finite(target.mVertices[v])) {
        return InvalidArgument(target_what + ": vertex " + std::to_string(v) + " is not finite");
      }
    }
    if (!std::isfinite(target.mWeight)) {
      return InvalidArgument(target_what + ": default weight not finite");
    }
  }
  return OkStatus();
}

void AddKeyTimes(const aiNodeAnim& channel, double tps, std::vector<double>* times) {
  for (unsigned k = 0; k < channel.mNumPositionKeys; ++k) {
    times->push_back(channel.mPositionKeys[k].mTime / tps);
  }
  for (unsigned k = 0; k < channel.mNumRotationKeys; ++k) {
    times->push_back(channel.mRotationKeys[k].mTime / tps);
  }
  for (unsigned k = 0; k < channel.mNumScalingKeys; ++k) {
    times->push_back(channel.mScalingKeys[k].mTime / tps);
  }
}

}  // namespace

Result<AssimpScene> ReadAssimpScene(const aiScene& scene, const std::string& animation_wanted,
                                    const std::string& file) {
  AssimpScene out;
  DDC_ASSIGN_OR_RETURN(const unsigned chosen, ChooseAnimation(scene, animation_wanted, file));
  const aiAnimation& animation = *scene.mAnimations[chosen];
  out.animation_label = animation.mName.length > 0 ? "animation " + Quoted(animation.mName)
                                                   : "animation " + std::to_string(chosen);
  const std::string animation_what = file + ": " + out.animation_label;
  if (!std::isfinite(animation.mTicksPerSecond) || animation.mTicksPerSecond < 0) {
    return InvalidArgument(animation_what + ": ticks per second not finite and >= 0");
  }
  // 0 means "not specified" (aiAnimation::mTicksPerSecond); Assimp's own viewer then plays
  // 25 ticks per second.
  out.ticks_per_second = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 25.0;
  if (animation.mNumMeshChannels > 0) {
    return InvalidArgument(animation_what +
                           ": vertex-keyframe mesh channels (aiMeshAnim) are not supported");
  }
  if (scene.mRootNode == nullptr) return InvalidArgument(file + ": no node hierarchy");

  CollectNodes(scene.mRootNode, &out);
  std::unordered_map<std::string, int> node_of_name;  // the first node of each name
  for (size_t i = 0; i < out.nodes.size(); ++i) {
    node_of_name.emplace(out.nodes[i]->mName.C_Str(), static_cast<int>(i));
  }

  // Node channels: matched by name; one naming no node animates nothing.
  out.channel.assign(out.nodes.size(), nullptr);
  out.rest.resize(out.nodes.size());
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim& channel = *animation.mChannels[c];
    const std::string what =
        animation_what + " channel " + std::to_string(c) + " " + Quoted(channel.mNodeName);
    DDC_RETURN_IF_ERROR(CheckNodeChannel(channel, what));
    const auto found = node_of_name.find(channel.mNodeName.C_Str());
    if (found == node_of_name.end() || out.channel[found->second] != nullptr) continue;
    out.channel[found->second] = &channel;
    out.rest[found->second] = DecomposeNodeTransform(*out.nodes[found->second]);
    AddKeyTimes(channel, out.ticks_per_second, &out.key_times);
  }

  for (size_t i = 0; i < out.nodes.size(); ++i) {
    const aiNode& node = *out.nodes[i];
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      const unsigned mesh_index = node.mMeshes[m];
      if (mesh_index >= scene.mNumMeshes) {
        return InvalidArgument(file + ": node " + Quoted(node.mName) + " draws mesh " +
                               std::to_string(mesh_index) + " of " +
                               std::to_string(scene.mNumMeshes));
      }
      const aiMesh& mesh = *scene.mMeshes[mesh_index];
      AssimpInstance instance;
      instance.node = static_cast<int>(i);
      instance.mesh = &mesh;
      instance.mesh_index = mesh_index;
      instance.label = "mesh " + std::to_string(mesh_index) + " " + Quoted(mesh.mName);
      DDC_RETURN_IF_ERROR(
          ReadInstance(mesh, node_of_name, file + ": " + instance.label, &instance));
      if (instance.triangles.empty()) continue;  // points or lines only: nothing to draw
      // Morph channel: named after the drawing node (glTF importer) or the mesh (FBX).
      for (int pass = 0; pass < 2 && instance.morph == nullptr; ++pass) {
        const aiString& name = pass == 0 ? node.mName : mesh.mName;
        for (unsigned c = 0; c < animation.mNumMorphMeshChannels; ++c) {
          if (animation.mMorphMeshChannels[c]->mName == name) {
            instance.morph = animation.mMorphMeshChannels[c];
            break;
          }
        }
      }
      if (instance.morph != nullptr) {
        DDC_RETURN_IF_ERROR(
            CheckMorphChannel(*instance.morph, mesh.mNumAnimMeshes,
                              animation_what + " morph channel for " + instance.label));
        for (unsigned k = 0; k < instance.morph->mNumKeys; ++k) {
          out.key_times.push_back(instance.morph->mKeys[k].mTime / out.ticks_per_second);
        }
      }
      out.instances.push_back(std::move(instance));
    }
  }
  if (out.instances.empty()) return InvalidArgument(file + ": no mesh with triangles is drawn");
  if (out.key_times.empty()) {
    return InvalidArgument(animation_what + ": no keys animate a node or a drawn mesh");
  }
  return out;
}

}  // namespace ddc::mesh
