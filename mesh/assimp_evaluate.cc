// SPDX-License-Identifier: Apache-2.0
// EvaluateAssimpScene: at one time, the node transforms (channels over the nodes' own
// transforms), their globals down the hierarchy, and every drawn vertex: morphed
// (base + sum of weight * (target - base)), then skinned (sum of weight * global(bone node) *
// offset matrix, Assimp's convention: the offset matrix takes the mesh's bind-pose vertices
// into the bone's space, so the result is already in scene space and the mesh node's own
// transform is not applied again), or, without bones, moved by its node's global transform.
#include <cmath>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "mesh/assimp_scene.h"

namespace ddc::mesh {
namespace {

void Transform(const Mat4& m, const double in[3], double out[3]) {
  for (int row = 0; row < 3; ++row) {
    out[row] = m[row] * in[0] + m[4 + row] * in[1] + m[8 + row] * in[2] + m[12 + row];
  }
}

std::vector<Mat4> GlobalTransforms(const AssimpScene& scene, double ticks) {
  std::vector<Mat4> global(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    Mat4 local;
    if (scene.channel[i] != nullptr) {
      NodeTrs trs = scene.rest[i];
      EvaluateNodeChannel(*scene.channel[i], ticks, &trs);
      local = ComposeTrs(trs.t, trs.r, trs.s);
    } else {
      local = ToMat4(scene.nodes[i]->mTransformation);
    }
    // Depth-first order puts every parent before its children.
    global[i] = scene.parent[i] < 0 ? local : Multiply(global[scene.parent[i]], local);
  }
  return global;
}

// The instance's morphed vertices (double, 3 per vertex).
std::vector<double> Morphed(const AssimpInstance& instance, double ticks) {
  const aiMesh& mesh = *instance.mesh;
  const unsigned n = mesh.mNumVertices;
  std::vector<double> out(size_t{n} * 3);
  for (unsigned v = 0; v < n; ++v) {
    out[v * 3 + 0] = mesh.mVertices[v].x;
    out[v * 3 + 1] = mesh.mVertices[v].y;
    out[v * 3 + 2] = mesh.mVertices[v].z;
  }
  if (mesh.mNumAnimMeshes == 0) return out;
  std::vector<double> weights(mesh.mNumAnimMeshes);
  if (instance.morph != nullptr) {
    EvaluateMorphChannel(*instance.morph, ticks, &weights);
  } else {
    for (unsigned t = 0; t < mesh.mNumAnimMeshes; ++t) weights[t] = mesh.mAnimMeshes[t]->mWeight;
  }
  for (unsigned t = 0; t < mesh.mNumAnimMeshes; ++t) {
    if (weights[t] == 0) continue;
    const aiVector3D* target = mesh.mAnimMeshes[t]->mVertices;
    for (unsigned v = 0; v < n; ++v) {
      out[v * 3 + 0] += weights[t] * (double{target[v].x} - mesh.mVertices[v].x);
      out[v * 3 + 1] += weights[t] * (double{target[v].y} - mesh.mVertices[v].y);
      out[v * 3 + 2] += weights[t] * (double{target[v].z} - mesh.mVertices[v].z);
    }
  }
  return out;
}

}  // namespace

Status EvaluateAssimpScene(const AssimpScene& scene, double seconds, float* out) {
  const double ticks = seconds * scene.ticks_per_second;
  const std::vector<Mat4> global = GlobalTransforms(scene, ticks);
  for (const AssimpInstance& instance : scene.instances) {
    const aiMesh& mesh = *instance.mesh;
    const unsigned n = mesh.mNumVertices;
    const std::vector<double> morphed = Morphed(instance, ticks);
    std::vector<double> result(size_t{n} * 3, 0.0);
    std::vector<double> weight_sum(n, 0.0);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const Mat4 joint = Multiply(global[instance.bone_nodes[b]], ToMat4(bone.mOffsetMatrix));
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const unsigned v = bone.mWeights[w].mVertexId;
        const double weight = bone.mWeights[w].mWeight;
        double p[3];
        Transform(joint, &morphed[size_t{v} * 3], p);
        for (int c = 0; c < 3; ++c) result[size_t{v} * 3 + c] += weight * p[c];
        weight_sum[v] += weight;
      }
    }
    // Vertices no bone moves (all of an unskinned mesh) follow the node.
    const Mat4& node = global[instance.node];
    for (unsigned v = 0; v < n; ++v) {
      if (weight_sum[v] == 0) Transform(node, &morphed[size_t{v} * 3], &result[size_t{v} * 3]);
    }
    for (size_t i = 0; i < result.size(); ++i) {
      const float value = static_cast<float>(result[i]);
      if (!std::isfinite(value)) {
        return InvalidArgument(instance.label + ": vertex " + std::to_string(i / 3) +
                               " is not finite");
      }
      out[i] = value;
    }
    out += result.size();
  }
  return OkStatus();
}

}  // namespace ddc::mesh
