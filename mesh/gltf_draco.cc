// SPDX-License-Identifier: Apache-2.0
// KHR_draco_mesh_compression primitives: the extension's buffer view decoded with Draco, its
// POSITION, TEXCOORD_0 and COLOR_0 attributes (named by the extension's unique attribute ids)
// and faces read out. The
// extension requires encoders to keep the vertex order morph targets refer to, so decoded
// point i is the primitive's vertex i.
#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <memory>
#include <string>

#include "base/status_builders.h"
#include "mesh/gltf_internal.h"

namespace ddc::mesh {
namespace {

// The attribute the extension names `name` as floats, `components` per point (COLOR_0: 3 or 4,
// told by the decoded attribute); normalized integers are mapped to [0, 1] by Draco. Absent:
// empty, OK.
Status ReadDracoAttribute(const draco::Mesh& mesh, const tinygltf::Value& extension,
                          const char* name, int components, const std::string& where,
                          std::vector<float>* out, uint32_t* channels) {
  const tinygltf::Value& attributes = extension.Get("attributes");
  if (!attributes.Has(name)) return OkStatus();
  const int id = attributes.Get(name).GetNumberAsInt();
  const draco::PointAttribute* attribute = mesh.GetAttributeByUniqueId(id);
  const int found = attribute == nullptr ? 0 : attribute->num_components();
  if (components == 0 && (found == 3 || found == 4)) components = found;
  if (found != components) {
    return InvalidArgument(where + ": " + name + " has no attribute with id " + std::to_string(id) +
                           " of the right size");
  }
  out->resize(size_t{mesh.num_points()} * components);
  for (uint32_t p = 0; p < mesh.num_points(); ++p) {
    float* value = out->data() + size_t{p} * components;
    const draco::AttributeValueIndex index = attribute->mapped_index(draco::PointIndex(p));
    const bool converted = components == 2   ? attribute->ConvertValue<float, 2>(index, value)
                           : components == 3 ? attribute->ConvertValue<float, 3>(index, value)
                                             : attribute->ConvertValue<float, 4>(index, value);
    if (!converted) {
      return InvalidArgument(where + ": " + name + " value " + std::to_string(p) +
                             " does not convert to float");
    }
  }
  if (channels != nullptr) *channels = static_cast<uint32_t>(components);
  return OkStatus();
}

}  // namespace

Result<PrimitiveGeometry> DecodeDracoPrimitive(const tinygltf::Model& model,
                                               const tinygltf::Value& extension,
                                               const std::string& what) {
  const std::string where = what + " KHR_draco_mesh_compression";
  if (!extension.IsObject() || !extension.Has("bufferView") || !extension.Has("attributes") ||
      !extension.Get("attributes").Has("POSITION")) {
    return InvalidArgument(where + ": needs bufferView and attributes.POSITION");
  }
  const int view_index = extension.Get("bufferView").GetNumberAsInt();
  const int position_id = extension.Get("attributes").Get("POSITION").GetNumberAsInt();
  if (view_index < 0 || static_cast<size_t>(view_index) >= model.bufferViews.size()) {
    return InvalidArgument(where + ": buffer view " + std::to_string(view_index) +
                           " does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size() ||
      view.byteOffset > model.buffers[view.buffer].data.size() ||
      view.byteLength > model.buffers[view.buffer].data.size() - view.byteOffset) {
    return InvalidArgument(where + ": buffer view " + std::to_string(view_index) +
                           " is out of its buffer");
  }
  draco::DecoderBuffer buffer;
  buffer.Init(
      reinterpret_cast<const char*>(model.buffers[view.buffer].data.data() + view.byteOffset),
      view.byteLength);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok() || decoded.value() == nullptr) {
    return InvalidArgument(where + ": does not decode" +
                           (decoded.ok() ? "" : ": " + decoded.status().error_msg_string()));
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const draco::PointAttribute* position = mesh->GetAttributeByUniqueId(position_id);
  if (position == nullptr || position->num_components() != 3) {
    return InvalidArgument(where + ": no 3-component attribute with id " +
                           std::to_string(position_id));
  }
  PrimitiveGeometry geometry;
  const uint32_t num_points = mesh->num_points();
  geometry.positions.resize(size_t{num_points} * 3);
  for (uint32_t p = 0; p < num_points; ++p) {
    if (!position->ConvertValue<float, 3>(position->mapped_index(draco::PointIndex(p)),
                                          geometry.positions.data() + size_t{p} * 3)) {
      return InvalidArgument(where + ": POSITION value " + std::to_string(p) +
                             " does not convert to float");
    }
  }
  geometry.triangles.resize(size_t{mesh->num_faces()} * 3);
  for (uint32_t f = 0; f < mesh->num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
    for (int c = 0; c < 3; ++c) geometry.triangles[size_t{f} * 3 + c] = face[c].value();
  }
  if (Status s = ReadDracoAttribute(*mesh, extension, "TEXCOORD_0", 2, where, &geometry.texcoords,
                                    nullptr);
      !s.ok()) {
    return s;
  }
  if (Status s = ReadDracoAttribute(*mesh, extension, "COLOR_0", 0, where, &geometry.colors,
                                    &geometry.color_channels);
      !s.ok()) {
    return s;
  }
  return geometry;
}

}  // namespace ddc::mesh
