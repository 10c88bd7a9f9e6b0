// SPDX-License-Identifier: Apache-2.0
// ReadGltfScene: the drawn primitives (plain or Draco geometry, morph targets, skin
// influences), the node hierarchy and the chosen animation's channels.
#include "mesh/gltf_scene.h"

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::mesh {
namespace {

std::string PrimitiveLabel(const std::string& file, int mesh, size_t primitive) {
  return file + ": mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive);
}

int AttributeOr(const std::map<std::string, int>& attributes, const std::string& name) {
  const auto it = attributes.find(name);
  return it == attributes.end() ? -1 : it->second;
}

// Whole triangles, each index below num_vertices.
Status CheckTriangles(const std::vector<uint32_t>& triangles, uint32_t num_vertices,
                      const std::string& what) {
  if (triangles.size() % 3 != 0 || triangles.empty()) {
    return InvalidArgument(what + ": " + std::to_string(triangles.size()) +
                           " indices do not make whole triangles");
  }
  for (uint32_t index : triangles) {
    if (index >= num_vertices) {
      return InvalidArgument(what + ": index " + std::to_string(index) + " out of range (" +
                             std::to_string(num_vertices) + " vertices)");
    }
  }
  return OkStatus();
}

// A plain primitive's triangles over num_vertices vertices: its indices, else 0, 1, 2, ...
Status ReadIndices(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                   uint32_t num_vertices, const std::string& what,
                   std::vector<uint32_t>* triangles) {
  if (primitive.indices >= 0) {
    Result<std::vector<uint32_t>> indices =
        ReadUintAccessor(model, primitive.indices, what + " indices");
    if (!indices.ok()) return indices.status();
    *triangles = std::move(indices.value());
  } else {
    triangles->resize(num_vertices);
    for (uint32_t i = 0; i < num_vertices; ++i) (*triangles)[i] = i;
  }
  return CheckTriangles(*triangles, num_vertices, what);
}

Status ReadGeometry(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                    const std::string& what, GltfPrimitive* out) {
  const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
  if (draco != primitive.extensions.end()) {
    Result<PrimitiveGeometry> geometry = DecodeDracoPrimitive(model, draco->second, what);
    if (!geometry.ok()) return geometry.status();
    out->positions = std::move(geometry.value().positions);
    out->triangles = std::move(geometry.value().triangles);
    out->texcoords = std::move(geometry.value().texcoords);
    out->colors = std::move(geometry.value().colors);
    out->color_channels = geometry.value().color_channels;
  } else {
    const int position = AttributeOr(primitive.attributes, "POSITION");
    if (position < 0) return InvalidArgument(what + ": no POSITION attribute");
    Result<std::vector<float>> positions = ReadFloatAccessor(model, position, what + " POSITION");
    if (!positions.ok()) return positions.status();
    out->positions = std::move(positions.value());
    DDC_RETURN_IF_ERROR(ReadSurfaceAttributes(model, primitive, what, out));
  }
  FlipTexcoordsV(&out->texcoords);
  if (out->positions.size() % 3 != 0 || out->num_vertices() == 0) {
    return InvalidArgument(what + ": POSITION is not a non-empty VEC3 accessor");
  }
  if (draco != primitive.extensions.end()) {
    return CheckTriangles(out->triangles, out->num_vertices(), what);
  }
  return ReadIndices(model, primitive, out->num_vertices(), what, &out->triangles);
}

// An earlier primitive of the mesh whose vertices this one draws: the same attribute and morph
// target accessors, neither Draco-compressed (as WriteGltfAnimation writes one primitive per
// material). -1: none.
int SharedVertices(const tinygltf::Mesh& mesh, size_t p) {
  const auto is_draco = [&](size_t k) {
    return mesh.primitives[k].extensions.count("KHR_draco_mesh_compression") != 0;
  };
  if (is_draco(p)) return -1;
  for (size_t q = 0; q < p; ++q) {
    if (!is_draco(q) && mesh.primitives[q].attributes == mesh.primitives[p].attributes &&
        mesh.primitives[q].targets == mesh.primitives[p].targets) {
      return static_cast<int>(q);
    }
  }
  return -1;
}

Status ReadTargets(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                   const std::string& what, GltfPrimitive* out) {
  for (size_t t = 0; t < primitive.targets.size(); ++t) {
    const int position = AttributeOr(primitive.targets[t], "POSITION");
    if (position < 0) {  // a target may displace other attributes only
      out->targets.emplace_back(out->positions.size(), 0.0f);
      continue;
    }
    Result<std::vector<float>> displacement =
        ReadFloatAccessor(model, position, what + " target " + std::to_string(t) + " POSITION");
    if (!displacement.ok()) return displacement.status();
    if (displacement.value().size() != out->positions.size()) {
      return InvalidArgument(what + " target " + std::to_string(t) + ": " +
                             std::to_string(displacement.value().size() / 3) +
                             " displacements for " + std::to_string(out->num_vertices()) +
                             " vertices");
    }
    out->targets.push_back(std::move(displacement.value()));
  }
  return OkStatus();
}

Status ReadInfluences(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                      const std::string& what, GltfPrimitive* out) {
  for (int set = 0; set < 2; ++set) {
    const int joints = AttributeOr(primitive.attributes, "JOINTS_" + std::to_string(set));
    const int weights = AttributeOr(primitive.attributes, "WEIGHTS_" + std::to_string(set));
    if (joints < 0 && weights < 0) break;
    if (joints < 0 || weights < 0) {
      return InvalidArgument(what + ": JOINTS_" + std::to_string(set) + " and WEIGHTS_" +
                             std::to_string(set) + " must come together");
    }
    Result<std::vector<uint32_t>> j = ReadUintAccessor(model, joints, what + " JOINTS");
    if (!j.ok()) return j.status();
    Result<std::vector<float>> w = ReadFloatAccessor(model, weights, what + " WEIGHTS");
    if (!w.ok()) return w.status();
    const size_t n = out->num_vertices();
    if (j.value().size() != 4 * n || w.value().size() != 4 * n) {
      return InvalidArgument(what + ": JOINTS/WEIGHTS are not VEC4 per vertex");
    }
    // Interleave into `influences` per vertex.
    const int before = out->influences;
    std::vector<uint32_t> joint_all(n * (before + 4));
    std::vector<float> weight_all(n * (before + 4));
    for (size_t v = 0; v < n; ++v) {
      for (int k = 0; k < before; ++k) {
        joint_all[v * (before + 4) + k] = out->joints[v * before + k];
        weight_all[v * (before + 4) + k] = out->weights[v * before + k];
      }
      for (int k = 0; k < 4; ++k) {
        joint_all[v * (before + 4) + before + k] = j.value()[v * 4 + k];
        weight_all[v * (before + 4) + before + k] = w.value()[v * 4 + k];
      }
    }
    out->joints = std::move(joint_all);
    out->weights = std::move(weight_all);
    out->influences = before + 4;
  }
  return OkStatus();
}

Result<GltfInstance> ReadInstance(const tinygltf::Model& model, int node_index,
                                  const std::string& file) {
  const tinygltf::Node& node = model.nodes[node_index];
  GltfInstance instance;
  instance.node = node_index;
  instance.mesh = node.mesh;
  instance.skin = node.skin;
  if (node.mesh < 0 || static_cast<size_t>(node.mesh) >= model.meshes.size()) {
    return InvalidArgument(file + ": node " + std::to_string(node_index) + " names mesh " +
                           std::to_string(node.mesh) + ", which does not exist");
  }
  if (node.skin >= static_cast<int>(model.skins.size())) {
    return InvalidArgument(file + ": node " + std::to_string(node_index) + " names a missing skin");
  }
  const tinygltf::Mesh& mesh = model.meshes[node.mesh];
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = mesh.primitives[p];
    const std::string what = PrimitiveLabel(file, node.mesh, p);
    if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1) {
      return InvalidArgument(what + ": mode " + std::to_string(primitive.mode) +
                             " is not supported (only triangles, mode 4)");
    }
    if (primitive.targets.size() != mesh.primitives[0].targets.size()) {
      return InvalidArgument(what + ": " + std::to_string(primitive.targets.size()) +
                             " morph targets, but primitive 0 has " +
                             std::to_string(mesh.primitives[0].targets.size()) +
                             " (all primitives of a mesh must have the same count)");
    }
    GltfPrimitive out;
    out.shares = SharedVertices(mesh, p);
    if (out.shares >= 0) {
      DDC_RETURN_IF_ERROR(ReadIndices(
          model, primitive, instance.primitives[out.shares].num_vertices(), what, &out.triangles));
    } else {
      DDC_RETURN_IF_ERROR(ReadGeometry(model, primitive, what, &out));
      DDC_RETURN_IF_ERROR(ReadTargets(model, primitive, what, &out));
      if (node.skin >= 0) DDC_RETURN_IF_ERROR(ReadInfluences(model, primitive, what, &out));
    }
    out.group = GltfGroupName(model, node.mesh, p);
    if (primitive.material >= 0) {
      Result<std::string> material = GltfMaterialName(model, primitive.material, what);
      if (!material.ok()) return material.status();
      out.material = std::move(material.value());
      out.has_material = true;
    }
    instance.primitives.push_back(std::move(out));
  }
  return instance;
}

Result<int> ChooseAnimation(const tinygltf::Model& model, const std::string& wanted,
                            const std::string& file) {
  if (model.animations.empty()) return InvalidArgument(file + ": has no animation");
  if (wanted.empty()) return 0;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    if (model.animations[a].name == wanted) return static_cast<int>(a);
  }
  char* end = nullptr;
  const unsigned long index = std::strtoul(wanted.c_str(), &end, 10);
  if (!wanted.empty() && wanted.find_first_not_of("0123456789") == std::string::npos &&
      index < model.animations.size()) {
    return static_cast<int>(index);
  }
  std::string names;
  for (size_t a = 0; a < model.animations.size() && a < 10; ++a) {
    names += (a ? ", '" : "'") + model.animations[a].name + "'";
  }
  return InvalidArgument(file + ": no animation '" + wanted + "' (it has " +
                         std::to_string(model.animations.size()) + ": " + names + ")");
}

}  // namespace

Result<GltfScene> ReadGltfScene(const tinygltf::Model& model, const std::string& animation,
                                const std::string& file) {
  GltfScene scene;
  scene.parent.assign(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    for (int child : model.nodes[n].children) {
      if (child < 0 || static_cast<size_t>(child) >= model.nodes.size() ||
          scene.parent[child] != -1) {
        return InvalidArgument(file + ": node " + std::to_string(n) + " has a bad child " +
                               std::to_string(child));
      }
      scene.parent[child] = static_cast<int>(n);
    }
  }
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const size_t s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (s >= model.scenes.size()) return InvalidArgument(file + ": default scene is missing");
    roots = model.scenes[s].nodes;
  } else {
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      if (scene.parent[n] == -1) roots.push_back(static_cast<int>(n));
    }
  }
  // Depth first, children in order; `visited` guards against cycles.
  std::vector<char> visited(model.nodes.size(), 0);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || static_cast<size_t>(n) >= model.nodes.size() || visited[n]) {
      return InvalidArgument(file + ": scene node " + std::to_string(n) +
                             " is missing or reached twice");
    }
    visited[n] = 1;
    if (model.nodes[n].mesh >= 0) {
      Result<GltfInstance> instance = ReadInstance(model, n, file);
      if (!instance.ok()) return instance.status();
      scene.instances.push_back(std::move(instance.value()));
    }
    const std::vector<int>& children = model.nodes[n].children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  if (scene.instances.empty()) return InvalidArgument(file + ": the scene draws no mesh");

  for (size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& skin = model.skins[s];
    std::vector<float> matrices;
    if (skin.inverseBindMatrices >= 0) {
      Result<std::vector<float>> read =
          ReadFloatAccessor(model, skin.inverseBindMatrices,
                            file + ": skin " + std::to_string(s) + " inverseBindMatrices");
      if (!read.ok()) return read.status();
      matrices = std::move(read.value());
    } else {
      for (size_t j = 0; j < skin.joints.size(); ++j) {
        const Mat4 identity = Identity4();
        matrices.insert(matrices.end(), identity.begin(), identity.end());
      }
    }
    if (matrices.size() != 16 * skin.joints.size()) {
      return InvalidArgument(file + ": skin " + std::to_string(s) + ": " +
                             std::to_string(matrices.size() / 16) + " inverse bind matrices for " +
                             std::to_string(skin.joints.size()) + " joints");
    }
    for (int joint : skin.joints) {
      if (joint < 0 || static_cast<size_t>(joint) >= model.nodes.size()) {
        return InvalidArgument(file + ": skin " + std::to_string(s) + " names a missing joint");
      }
    }
    scene.inverse_bind.push_back(std::move(matrices));
  }
  for (const GltfInstance& instance : scene.instances) {
    if (instance.skin < 0) continue;
    const size_t joints = model.skins[instance.skin].joints.size();
    for (size_t p = 0; p < instance.primitives.size(); ++p) {
      for (uint32_t j : instance.primitives[p].joints) {
        if (j >= joints) {
          return InvalidArgument(PrimitiveLabel(file, instance.mesh, p) + ": joint " +
                                 std::to_string(j) + " out of the skin's " +
                                 std::to_string(joints));
        }
      }
    }
  }

  Result<int> chosen = ChooseAnimation(model, animation, file);
  if (!chosen.ok()) return chosen.status();
  const tinygltf::Animation& anim = model.animations[chosen.value()];
  scene.animation_label = anim.name.empty() ? "animation " + std::to_string(chosen.value())
                                            : "animation '" + anim.name + "'";
  for (size_t c = 0; c < anim.channels.size(); ++c) {
    const tinygltf::AnimationChannel& in = anim.channels[c];
    const std::string what = file + ": " + scene.animation_label + " channel " + std::to_string(c);
    if (in.target_node < 0 || static_cast<size_t>(in.target_node) >= model.nodes.size()) {
      continue;  // the spec allows channels without a node (targets from extensions)
    }
    if (in.sampler < 0 || static_cast<size_t>(in.sampler) >= anim.samplers.size()) {
      return InvalidArgument(what + ": sampler " + std::to_string(in.sampler) + " is missing");
    }
    GltfChannel channel;
    channel.node = in.target_node;
    int width = 3;
    if (in.target_path == "translation") {
      channel.path = GltfChannel::Path::kTranslation;
    } else if (in.target_path == "rotation") {
      channel.path = GltfChannel::Path::kRotation;
      width = 4;
    } else if (in.target_path == "scale") {
      channel.path = GltfChannel::Path::kScale;
    } else if (in.target_path == "weights") {
      channel.path = GltfChannel::Path::kWeights;
      const int mesh = model.nodes[in.target_node].mesh;
      if (mesh < 0 || static_cast<size_t>(mesh) >= model.meshes.size() ||
          model.meshes[mesh].primitives.empty() ||
          model.meshes[mesh].primitives[0].targets.empty()) {
        return InvalidArgument(what + ": weights channel on node " +
                               std::to_string(in.target_node) + ", whose mesh has no targets");
      }
      width = static_cast<int>(model.meshes[mesh].primitives[0].targets.size());
    } else {
      continue;  // "pointer" and other extension paths do not move vertices here
    }
    Result<Sampler> sampler = ReadSampler(model, anim.samplers[in.sampler], width,
                                          channel.path == GltfChannel::Path::kRotation, what);
    if (!sampler.ok()) return sampler.status();
    channel.sampler = std::move(sampler.value());
    scene.channels.push_back(std::move(channel));
  }
  if (scene.channels.empty()) {
    return InvalidArgument(file + ": " + scene.animation_label + " animates nothing");
  }
  return scene;
}

}  // namespace ddc::mesh
