// SPDX-License-Identifier: Apache-2.0
// EvaluateScene: at one time, the animated node transforms (TRS channels over the node
// defaults), the global transforms through the hierarchy, the morph weights, and then every
// drawn vertex: morphed, then skinned (joint matrix = global(joint) * inverse bind matrix;
// glTF 2.0 section 3.7.3: a skinned mesh ignores its node's transform) or moved by its
// node's global transform.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "mesh/gltf_scene.h"

namespace ddc::mesh {
namespace {

struct NodePose {
  double t[3] = {0, 0, 0};
  double r[4] = {0, 0, 0, 1};
  double s[3] = {1, 1, 1};
  bool animated_trs = false;
  std::vector<double> weights;
};

std::vector<NodePose> PosesAt(const tinygltf::Model& model, const GltfScene& scene, double time) {
  std::vector<NodePose> poses(model.nodes.size());
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    NodePose& pose = poses[n];
    if (node.translation.size() == 3) std::copy_n(node.translation.begin(), 3, pose.t);
    if (node.rotation.size() == 4) std::copy_n(node.rotation.begin(), 4, pose.r);
    if (node.scale.size() == 3) std::copy_n(node.scale.begin(), 3, pose.s);
    if (!node.weights.empty()) {
      pose.weights = node.weights;
    } else if (node.mesh >= 0 && static_cast<size_t>(node.mesh) < model.meshes.size()) {
      pose.weights = model.meshes[node.mesh].weights;
    }
  }
  for (const GltfChannel& channel : scene.channels) {
    NodePose& pose = poses[channel.node];
    double value[4];
    switch (channel.path) {
      case GltfChannel::Path::kTranslation:
        EvaluateSampler(channel.sampler, time, pose.t);
        pose.animated_trs = true;
        break;
      case GltfChannel::Path::kRotation:
        EvaluateSampler(channel.sampler, time, value);
        std::copy_n(value, 4, pose.r);
        pose.animated_trs = true;
        break;
      case GltfChannel::Path::kScale:
        EvaluateSampler(channel.sampler, time, pose.s);
        pose.animated_trs = true;
        break;
      case GltfChannel::Path::kWeights:
        pose.weights.assign(channel.sampler.width, 0.0);
        EvaluateSampler(channel.sampler, time, pose.weights.data());
        break;
    }
  }
  return poses;
}

// Global transforms of every node (parents first, memoized).
std::vector<Mat4> GlobalTransforms(const tinygltf::Model& model, const GltfScene& scene,
                                   const std::vector<NodePose>& poses) {
  const size_t n = model.nodes.size();
  std::vector<Mat4> global(n);
  std::vector<char> done(n, 0);
  std::vector<int> chain;
  for (size_t start = 0; start < n; ++start) {
    chain.clear();
    for (int at = static_cast<int>(start); at >= 0 && !done[at]; at = scene.parent[at]) {
      chain.push_back(at);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int node = *it;
      const tinygltf::Node& in = model.nodes[node];
      Mat4 local;
      if (in.matrix.size() == 16 && !poses[node].animated_trs) {
        std::copy_n(in.matrix.begin(), 16, local.begin());
      } else {
        local = ComposeTrs(poses[node].t, poses[node].r, poses[node].s);
      }
      const int parent = scene.parent[node];
      global[node] = parent < 0 ? local : Multiply(global[parent], local);
      done[node] = 1;
    }
  }
  return global;
}

}  // namespace

Status EvaluateScene(const tinygltf::Model& model, const GltfScene& scene, double time,
                     float* out) {
  const std::vector<NodePose> poses = PosesAt(model, scene, time);
  const std::vector<Mat4> global = GlobalTransforms(model, scene, poses);
  std::vector<Mat4> joint_matrices;
  size_t written = 0;
  for (const GltfInstance& instance : scene.instances) {
    if (instance.skin >= 0) {
      const tinygltf::Skin& skin = model.skins[instance.skin];
      const std::vector<float>& inverse_bind = scene.inverse_bind[instance.skin];
      joint_matrices.resize(skin.joints.size());
      for (size_t j = 0; j < skin.joints.size(); ++j) {
        Mat4 ibm;
        std::copy_n(inverse_bind.begin() + 16 * j, 16, ibm.begin());
        joint_matrices[j] = Multiply(global[skin.joints[j]], ibm);
      }
    }
    const std::vector<double>& weights = poses[instance.node].weights;
    for (const GltfPrimitive& primitive : instance.primitives) {
      const uint32_t nv = primitive.num_vertices();
      for (uint32_t v = 0; v < nv; ++v) {
        float morphed[3];
        for (int c = 0; c < 3; ++c) {
          double p = primitive.positions[size_t{v} * 3 + c];
          for (size_t t = 0; t < primitive.targets.size() && t < weights.size(); ++t) {
            p += weights[t] * primitive.targets[t][size_t{v} * 3 + c];
          }
          morphed[c] = static_cast<float>(p);
        }
        double result[3] = {0, 0, 0};
        if (instance.skin >= 0) {
          for (int k = 0; k < primitive.influences; ++k) {
            const size_t slot = size_t{v} * primitive.influences + k;
            const double w = primitive.weights[slot];
            if (w == 0) continue;
            double moved[3];
            TransformPoint(joint_matrices[primitive.joints[slot]], morphed, moved);
            for (int c = 0; c < 3; ++c) result[c] += w * moved[c];
          }
        } else {
          TransformPoint(global[instance.node], morphed, result);
        }
        for (int c = 0; c < 3; ++c) {
          const float value = static_cast<float>(result[c]);
          if (!std::isfinite(value)) {
            return InvalidArgument("mesh " + std::to_string(instance.mesh) + " vertex " +
                                   std::to_string(v) + " is not finite at time " +
                                   std::to_string(time));
          }
          out[written++] = value;
        }
      }
    }
  }
  return OkStatus();
}

}  // namespace ddc::mesh
