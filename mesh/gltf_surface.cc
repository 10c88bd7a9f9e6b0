// SPDX-License-Identifier: Apache-2.0
// What a glTF primitive carries besides its geometry, as MeshAttributes wants it: TEXCOORD_0
// (v flipped to OBJ's bottom-left origin), COLOR_0, the material's name and the group name.
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "mesh/glb_split.h"
#include "mesh/gltf_scene.h"

namespace ddc::mesh {
namespace {

int AttributeIndex(const tinygltf::Primitive& primitive, const char* name) {
  const auto it = primitive.attributes.find(name);
  return it == primitive.attributes.end() ? -1 : it->second;
}

// The accessor's components per element (VEC2: 2, ...), 0 when there is no such accessor.
int AccessorComponents(const tinygltf::Model& model, int index) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return 0;
  return tinygltf::GetNumComponentsInType(static_cast<uint32_t>(model.accessors[index].type));
}

}  // namespace

void FlipTexcoordsV(std::vector<float>* texcoords) {
  // glTF's origin is the image's top left, OBJ's (and MeshAttributes') the bottom left.
  for (size_t i = 1; i < texcoords->size(); i += 2) {
    (*texcoords)[i] = static_cast<float>(1.0 - static_cast<double>((*texcoords)[i]));
  }
}

Status ReadSurfaceAttributes(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                             const std::string& what, GltfPrimitive* out) {
  const size_t n = out->num_vertices();
  const int texcoord = AttributeIndex(primitive, "TEXCOORD_0");
  if (texcoord >= 0) {
    if (AccessorComponents(model, texcoord) != 2) {
      return InvalidArgument(what + " TEXCOORD_0: not a VEC2 accessor");
    }
    Result<std::vector<float>> read = ReadFloatAccessor(model, texcoord, what + " TEXCOORD_0");
    if (!read.ok()) return read.status();
    if (read.value().size() != 2 * n) {
      return InvalidArgument(what + " TEXCOORD_0: " + std::to_string(read.value().size() / 2) +
                             " values for " + std::to_string(n) + " vertices");
    }
    out->texcoords = std::move(read.value());
  }
  const int color = AttributeIndex(primitive, "COLOR_0");
  if (color >= 0) {
    const int channels = AccessorComponents(model, color);
    if (channels != 3 && channels != 4) {
      return InvalidArgument(what + " COLOR_0: not a VEC3 or VEC4 accessor");
    }
    Result<std::vector<float>> read = ReadFloatAccessor(model, color, what + " COLOR_0");
    if (!read.ok()) return read.status();
    if (read.value().size() != channels * n) {
      return InvalidArgument(what + " COLOR_0: " + std::to_string(read.value().size() / channels) +
                             " values for " + std::to_string(n) + " vertices");
    }
    out->colors = std::move(read.value());
    out->color_channels = static_cast<uint32_t>(channels);
  }
  return OkStatus();
}

std::string GltfGroupName(const tinygltf::Model& model, int mesh, size_t primitive) {
  const tinygltf::Mesh& m = model.meshes[mesh];
  const tinygltf::Value& extras = m.primitives[primitive].extras;
  if (extras.IsObject() && extras.Has(kGltfGroupExtra) && extras.Get(kGltfGroupExtra).IsString()) {
    return extras.Get(kGltfGroupExtra).Get<std::string>();
  }
  const std::string name = m.name.empty() ? "mesh" + std::to_string(mesh) : m.name;
  return m.primitives.size() == 1 ? name : name + "/" + std::to_string(primitive);
}

Result<std::string> GltfMaterialName(const tinygltf::Model& model, int material,
                                     const std::string& what) {
  if (static_cast<size_t>(material) >= model.materials.size()) {
    return InvalidArgument(what + ": material " + std::to_string(material) + " does not exist");
  }
  const std::string& name = model.materials[material].name;
  return name.empty() ? "material" + std::to_string(material) : name;
}

}  // namespace ddc::mesh
