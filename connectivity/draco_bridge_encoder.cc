// SPDX-License-Identifier: Apache-2.0
#include "connectivity/draco_bridge_encoder.h"

#include <draco/compression/config/compression_shared.h>
#include <draco/compression/config/encoder_options.h>
#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/core/encoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <limits>
#include <memory>
#include <new>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::connectivity {
namespace {

// What the single position attribute holds: nothing (the payload we ship; costs about 29
// bytes whatever the mesh) or the input vertex index (a probe, never shipped).
enum class PositionContent { kZeroByte, kInputIndex };

Status DracoError(const std::string& what, const draco::Status& status) {
  return Status(StatusCode::kInternal, "Draco " + what + " failed: " + status.error_msg_string());
}

// A Draco mesh with `num_points` points (the compacted referenced vertices) and the given
// faces in compact ids, with one POSITION attribute of one component per point.
std::unique_ptr<draco::Mesh> BuildMesh(const std::vector<uint32_t>& compact_faces,
                                       const std::vector<uint32_t>& compact_to_input,
                                       PositionContent content) {
  auto mesh = std::make_unique<draco::Mesh>();
  const uint32_t num_points = static_cast<uint32_t>(compact_to_input.size());
  const size_t num_faces = compact_faces.size() / 3;
  mesh->set_num_points(num_points);
  mesh->SetNumFaces(num_faces);
  for (size_t f = 0; f < num_faces; ++f) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(compact_faces[3 * f + k]);
    mesh->SetFace(draco::FaceIndex(static_cast<uint32_t>(f)), face);
  }
  const bool index = content == PositionContent::kInputIndex;
  const draco::DataType type = index ? draco::DT_INT32 : draco::DT_UINT8;
  draco::GeometryAttribute geometry;
  geometry.Init(draco::GeometryAttribute::POSITION, nullptr, 1, type, false,
                draco::DataTypeLength(type), 0);
  const int att_id = mesh->AddAttribute(geometry, /*identity_mapping=*/true, num_points);
  draco::PointAttribute* att = mesh->attribute(att_id);
  for (uint32_t p = 0; p < num_points; ++p) {
    if (index) {
      const int32_t value = static_cast<int32_t>(compact_to_input[p]);
      att->SetAttributeValue(draco::AttributeValueIndex(p), &value);
    } else {
      const uint8_t value = 0;
      att->SetAttributeValue(draco::AttributeValueIndex(p), &value);
    }
  }
  return mesh;
}

// Edgebreaker at the slowest speed (Draco's compression level 10) with the given traversal
// (MESH_EDGEBREAKER_VALENCE_ENCODING or _STANDARD_ENCODING), attribute without prediction.
Result<std::vector<uint8_t>> EncodeMesh(const draco::Mesh& mesh, int traversal) {
  draco::ExpertEncoder encoder(mesh);
  draco::EncoderOptions options = draco::EncoderOptions::CreateDefaultOptions();
  options.SetSpeed(0, 0);
  options.SetGlobalInt("encoding_method", draco::MESH_EDGEBREAKER_ENCODING);
  options.SetGlobalInt("edgebreaker_method", traversal);
  encoder.Reset(options);
  const draco::Status prediction = encoder.SetAttributePredictionScheme(0, draco::PREDICTION_NONE);
  if (!prediction.ok()) return DracoError("prediction setup", prediction);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(&buffer);
  if (!status.ok()) return DracoError("encoding", status);
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

Result<std::unique_ptr<draco::Mesh>> DecodeMesh(const std::vector<uint8_t>& bytes) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return DracoError("decoding", decoded.status());
  std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  if (mesh == nullptr) return Status(StatusCode::kInternal, "Draco decoded no mesh");
  return mesh;
}

std::vector<uint32_t> FacesOf(const draco::Mesh& mesh) {
  std::vector<uint32_t> faces(size_t{mesh.num_faces()} * 3);
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) faces[3 * size_t{f} + k] = face[k].value();
  }
  return faces;
}

// Draco's corner table takes time quadratic in the faces around one point: for each corner,
// CornerTable::ComputeOppositeCorners scans the half-edges its point still holds unmatched
// (duplicate faces never match), and BreakNonManifoldEdges compares every pair of edges around
// a point (a fan). 30000 copies of one triangle took 5 s, a fan of 10^5 triangles minutes. So no
// point is given more faces than this: the faces of a busier vertex go to several points,
// which come back as copies of the vertex (the format carries copies anyway: Draco splits
// non-manifold vertices itself). Draco's work is then O(faces x kMaxFacesPerPoint). Meshes
// with no vertex in more faces are given to Draco as before, so their streams are unchanged.
constexpr uint32_t kMaxFacesPerPoint = 256;

// The Draco points: the referenced vertices compacted in first-appearance order (unreferenced
// ones cost Draco nothing; the probe maps back to input indices anyway), a vertex getting a
// further point each time its current one reaches kMaxFacesPerPoint faces.
struct CompactMesh {
  std::vector<uint32_t> faces;  // 3 point ids per triangle
  std::vector<uint32_t> point_to_input;
};
CompactMesh CompactPoints(uint32_t num_vertices, const std::vector<uint32_t>& triangles) {
  constexpr uint32_t kUnset = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> current_point(num_vertices, kUnset);
  std::vector<uint32_t> faces_on_point(num_vertices, 0);  // of the vertex's current point
  CompactMesh mesh;
  mesh.faces.resize(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    const uint32_t v = triangles[i];  // a face never holds v twice (no degenerate face here)
    if (current_point[v] == kUnset || faces_on_point[v] == kMaxFacesPerPoint) {
      current_point[v] = static_cast<uint32_t>(mesh.point_to_input.size());
      faces_on_point[v] = 0;
      mesh.point_to_input.push_back(v);
    }
    ++faces_on_point[v];
    mesh.faces[i] = current_point[v];
  }
  return mesh;
}

Result<DracoConnectivity> EncodeImpl(uint32_t num_vertices,
                                     const std::vector<uint32_t>& triangles) {
  const CompactMesh compact = CompactPoints(num_vertices, triangles);
  const std::vector<uint32_t>& compact_faces = compact.faces;
  const std::vector<uint32_t>& compact_to_input = compact.point_to_input;

  const auto shipped = BuildMesh(compact_faces, compact_to_input, PositionContent::kZeroByte);
  Result<std::vector<uint8_t>> valence =
      EncodeMesh(*shipped, draco::MESH_EDGEBREAKER_VALENCE_ENCODING);
  Result<std::vector<uint8_t>> standard =
      EncodeMesh(*shipped, draco::MESH_EDGEBREAKER_STANDARD_ENCODING);
  if (!valence.ok() && !standard.ok()) return valence.status();
  const bool use_valence =
      valence.ok() && (!standard.ok() || valence.value().size() <= standard.value().size());
  const int traversal = use_valence ? draco::MESH_EDGEBREAKER_VALENCE_ENCODING
                                    : draco::MESH_EDGEBREAKER_STANDARD_ENCODING;

  DracoConnectivity out;
  out.bytes = use_valence ? std::move(valence).value() : std::move(standard).value();

  const auto probe = BuildMesh(compact_faces, compact_to_input, PositionContent::kInputIndex);
  DDC_ASSIGN_OR_RETURN(const std::vector<uint8_t> probe_bytes, EncodeMesh(*probe, traversal));
  DDC_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded, DecodeMesh(out.bytes));
  DDC_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded_probe, DecodeMesh(probe_bytes));

  out.num_points = decoded->num_points();
  out.faces = FacesOf(*decoded);
  if (decoded_probe->num_points() != out.num_points || FacesOf(*decoded_probe) != out.faces) {
    return Status(StatusCode::kInternal,
                  "Draco numbered the probe mesh differently from the shipped mesh");
  }
  const draco::PointAttribute* att =
      decoded_probe->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (att == nullptr || att->num_components() != 1 || att->data_type() != draco::DT_INT32) {
    return Status(StatusCode::kInternal, "Draco lost the probe attribute");
  }
  out.point_to_input.resize(out.num_points);
  for (uint32_t p = 0; p < out.num_points; ++p) {
    int32_t value = -1;
    att->GetMappedValue(draco::PointIndex(p), &value);
    if (value < 0 || static_cast<uint32_t>(value) >= num_vertices) {
      return Status(StatusCode::kInternal, "Draco returned an out-of-range probe value");
    }
    out.point_to_input[p] = static_cast<uint32_t>(value);
  }
  return out;
}

}  // namespace

Result<DracoConnectivity> EncodeDracoConnectivity(uint32_t num_vertices,
                                                  const std::vector<uint32_t>& triangles) {
  DDC_FAIL_IF(triangles.empty() || triangles.size() % 3 != 0, kInvalidArgument,
              "Draco needs at least one triangle");
  DDC_FAIL_IF(num_vertices > static_cast<uint32_t>(std::numeric_limits<int32_t>::max()) ||
                  triangles.size() > static_cast<size_t>(std::numeric_limits<int32_t>::max()),
              kInvalidArgument, "mesh too large for Draco");
  for (size_t f = 0; f < triangles.size(); f += 3) {
    const uint32_t a = triangles[f], b = triangles[f + 1], c = triangles[f + 2];
    DDC_FAIL_IF(a >= num_vertices || b >= num_vertices || c >= num_vertices, kInvalidArgument,
                "vertex index out of range");
    DDC_FAIL_IF(a == b || b == c || c == a, kInvalidArgument, "degenerate triangle given to Draco");
  }
  try {
    return EncodeImpl(num_vertices, triangles);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in Draco encoding");
  }
}

}  // namespace ddc::connectivity
