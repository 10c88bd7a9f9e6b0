// SPDX-License-Identifier: Apache-2.0
#include "connectivity/draco_bridge_decoder.h"

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <cstring>
#include <memory>
#include <new>
#include <utility>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::connectivity {
namespace {

// Reads the fixed prefix of a Draco 2.2 edgebreaker buffer (Draco's own layout, see
// docs/FORMAT.md) without trusting any count in it.
class DracoPrefixReader {
 public:
  DracoPrefixReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool ReadByte(uint8_t* out) {
    if (pos_ >= size_) return false;
    *out = data_[pos_++];
    return true;
  }
  // Draco's varint: 7 bits per byte, least significant group first, at most 5 bytes for 32
  // bits. Rejects overlong or overflowing encodings.
  bool ReadVarint(uint32_t* out) {
    uint64_t value = 0;
    for (int i = 0; i < 5; ++i) {
      uint8_t byte;
      if (!ReadByte(&byte)) return false;
      value |= uint64_t{byte & 0x7Fu} << (7 * i);
      if ((byte & 0x80u) == 0) {
        if (value > 0xFFFFFFFFu) return false;
        *out = static_cast<uint32_t>(value);
        return true;
      }
    }
    return false;
  }
  bool Matches(const char* text, size_t n) {
    if (size_ - pos_ < n || std::memcmp(data_ + pos_, text, n) != 0) return false;
    pos_ += n;
    return true;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

constexpr uint8_t kDracoMajor = 2;
constexpr uint8_t kDracoMinor = 2;
constexpr uint8_t kTriangularMesh = 1;     // draco::TRIANGULAR_MESH
constexpr uint8_t kEdgebreaker = 1;        // draco::MESH_EDGEBREAKER_ENCODING
constexpr uint8_t kStandardTraversal = 0;  // draco::MESH_EDGEBREAKER_STANDARD_ENCODING
constexpr uint8_t kValenceTraversal = 2;   // draco::MESH_EDGEBREAKER_VALENCE_ENCODING

Status CheckPrefix(const uint8_t* data, size_t size, uint32_t expected_points,
                   uint32_t expected_faces) {
  DracoPrefixReader in(data, size);
  uint8_t major = 0, minor = 0, type = 0, method = 0, flags_lo = 0, flags_hi = 0, traversal = 0;
  DDC_FAIL_IF(!in.Matches("DRACO", 5), kCorruptData, "embedded Draco buffer: bad magic");
  DDC_FAIL_IF(!in.ReadByte(&major) || !in.ReadByte(&minor) || !in.ReadByte(&type) ||
                  !in.ReadByte(&method) || !in.ReadByte(&flags_lo) || !in.ReadByte(&flags_hi) ||
                  !in.ReadByte(&traversal),
              kCorruptData, "embedded Draco buffer: truncated header");
  DDC_FAIL_IF(major != kDracoMajor || minor != kDracoMinor, kCorruptData,
              "embedded Draco buffer: version is not 2.2");
  DDC_FAIL_IF(type != kTriangularMesh || method != kEdgebreaker, kCorruptData,
              "embedded Draco buffer: not an edgebreaker mesh");
  DDC_FAIL_IF(flags_lo != 0 || flags_hi != 0, kCorruptData,
              "embedded Draco buffer: unexpected header flags");
  DDC_FAIL_IF(traversal != kStandardTraversal && traversal != kValenceTraversal, kCorruptData,
              "embedded Draco buffer: unknown edgebreaker traversal");
  uint32_t num_vertices = 0, num_faces = 0, num_symbols = 0, num_split_symbols = 0;
  uint8_t num_attribute_data = 0;
  DDC_FAIL_IF(!in.ReadVarint(&num_vertices) || !in.ReadVarint(&num_faces) ||
                  !in.ReadByte(&num_attribute_data) || !in.ReadVarint(&num_symbols) ||
                  !in.ReadVarint(&num_split_symbols),
              kCorruptData, "embedded Draco buffer: truncated connectivity header");
  DDC_FAIL_IF(num_vertices != expected_points || num_faces != expected_faces, kCorruptData,
              "embedded Draco buffer: counts disagree with the connectivity header");
  DDC_FAIL_IF(num_attribute_data != 0, kCorruptData,
              "embedded Draco buffer: unexpected attribute connectivity");
  DDC_FAIL_IF(num_symbols > num_faces || num_split_symbols > num_symbols, kCorruptData,
              "embedded Draco buffer: symbol counts out of range");
  return OkStatus();
}

Result<DracoFaces> DecodeImpl(const uint8_t* data, size_t size, uint32_t expected_points,
                              uint32_t expected_faces) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  DDC_FAIL_IF(!decoded.ok(), kCorruptData,
              "embedded Draco buffer does not decode: " + decoded.status().error_msg_string());
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  DDC_FAIL_IF(mesh == nullptr, kCorruptData, "embedded Draco buffer decoded to nothing");
  DDC_FAIL_IF(mesh->num_points() != expected_points || mesh->num_faces() != expected_faces,
              kCorruptData, "embedded Draco buffer decoded to unexpected counts");
  DracoFaces out;
  out.faces.resize(size_t{expected_faces} * 3);
  for (uint32_t f = 0; f < expected_faces; ++f) {
    const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
    const uint32_t a = face[0].value(), b = face[1].value(), c = face[2].value();
    DDC_FAIL_IF(a >= expected_points || b >= expected_points || c >= expected_points, kCorruptData,
                "embedded Draco buffer: point index out of range");
    DDC_FAIL_IF(a == b || b == c || c == a, kCorruptData, "embedded Draco buffer: degenerate face");
    out.faces[3 * size_t{f}] = a;
    out.faces[3 * size_t{f} + 1] = b;
    out.faces[3 * size_t{f} + 2] = c;
  }
  return out;
}

}  // namespace

Result<DracoFaces> DecodeDracoConnectivity(const uint8_t* data, size_t size,
                                           uint32_t expected_points, uint32_t expected_faces) {
  DDC_FAIL_IF(expected_points == 0 || expected_faces == 0, kCorruptData,
              "embedded Draco buffer announced empty");
  DDC_RETURN_IF_ERROR(CheckPrefix(data, size, expected_points, expected_faces));
  try {
    return DecodeImpl(data, size, expected_points, expected_faces);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in Draco decoding");
  }
}

}  // namespace ddc::connectivity
