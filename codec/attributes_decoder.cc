// SPDX-License-Identifier: Apache-2.0
#include "codec/attributes_decoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "base/mesh_attributes.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/byte_io.h"
#include "bitstream/range_decoder.h"
#include "codec/attributes_shared.h"
#include "codec/integer_math_shared.h"
#include "codec/polygon_faces_shared.h"

namespace ddc::codec {
namespace {

struct TexcoordParameters {
  uint32_t count = 0;
  uint32_t bits = 0;  // 0: float32 bit patterns
  double origin[2] = {0, 0};
  double step[2] = {0, 0};
};

Result<double> ReadF64(bitstream::ByteReader* in) {
  DDC_ASSIGN_OR_RETURN(const uint64_t bits, in->ReadU64());
  return BitsToDouble(bits);
}

Result<TexcoordParameters> ReadTexcoordParameters(bitstream::ByteReader* in, size_t num_corners) {
  TexcoordParameters p;
  DDC_ASSIGN_OR_RETURN(const uint64_t count, in->ReadVarint());
  DDC_FAIL_IF(count == 0 || count > num_corners, kCorruptData,
              "texture coordinate count " + std::to_string(count) + " outside 1.." +
                  std::to_string(num_corners));
  p.count = static_cast<uint32_t>(count);
  DDC_ASSIGN_OR_RETURN(const uint8_t bits, in->ReadU8());
  DDC_FAIL_IF(bits > kMaxTexcoordBits, kCorruptData,
              "texture coordinate bits " + std::to_string(bits) + " above " +
                  std::to_string(kMaxTexcoordBits));
  p.bits = bits;
  if (bits > 0) {
    for (double& origin : p.origin) {
      DDC_ASSIGN_OR_RETURN(origin, ReadF64(in));
    }
    for (double& step : p.step) {
      DDC_ASSIGN_OR_RETURN(step, ReadF64(in));
    }
    for (int k = 0; k < 2; ++k) {
      // Every dequantized value origin + q * step, q < 2^24, stays a finite float.
      const double last = p.origin[k] + p.step[k] * 16777215.0;
      DDC_FAIL_IF(!std::isfinite(p.origin[k]) || !(p.step[k] > 0) ||
                      !(std::fabs(p.origin[k]) <= 1e30) || !(std::fabs(last) <= 1e30),
                  kCorruptData, "texture coordinate origin or step out of range");
    }
  }
  return p;
}

Result<std::vector<std::string>> ReadNames(bitstream::ByteReader* in, const char* what) {
  DDC_ASSIGN_OR_RETURN(const uint64_t count, in->ReadVarint());
  // Every name takes at least its length byte: a count beyond the bytes left is a lie.
  DDC_FAIL_IF(count == 0 || count > in->remaining(), kCorruptData,
              std::string(what) + " name count " + std::to_string(count) + " is invalid");
  std::vector<std::string> names;
  names.reserve(count);
  for (uint64_t i = 0; i < count; ++i) {
    DDC_ASSIGN_OR_RETURN(const bitstream::ByteSpan name, in->ReadBlob());
    names.emplace_back(reinterpret_cast<const char*>(name.data), name.size);
    DDC_FAIL_IF(!base::IsValidLabelName(names.back()), kCorruptData,
                std::string(what) + " name " + std::to_string(i) + " holds a control byte");
  }
  return names;
}

// Per-triangle labels in decoded order: a "same as the previous" bit, else the label.
Result<std::vector<uint32_t>> DecodeLabels(bitstream::RangeDecoder* dec, size_t num_triangles,
                                           uint32_t num_names, const char* what) {
  std::vector<uint32_t> labels(num_triangles);
  bitstream::AdaptiveBitModel same;
  std::optional<bitstream::AdaptiveFrequencyModel> model;
  if (num_names <= kMaxModelledLabels) model.emplace(num_names);
  const int raw_bits = IndexBits(num_names);
  for (size_t t = 0; t < num_triangles; ++t) {
    if (t > 0 && same.Decode(*dec) != 0) {
      labels[t] = labels[t - 1];
      continue;
    }
    const uint32_t label = model ? model->Decode(*dec) : dec->DecodeBits(raw_bits);
    DDC_FAIL_IF(label >= num_names || (t > 0 && label == labels[t - 1]) || !dec->ok(), kCorruptData,
                std::string(what) + " label of triangle " + std::to_string(t) + " is invalid");
    labels[t] = label;
  }
  return labels;
}

// Per-corner texture coordinate indices in decoded order (FORMAT.md), and the table's values
// as each index first appears.
Status DecodeTexcoords(bitstream::RangeDecoder* dec, const TexcoordParameters& p,
                       uint32_t num_vertices, const std::vector<uint32_t>& triangles,
                       std::vector<uint32_t>* indices, std::vector<float>* table) {
  bitstream::AdaptiveBitModel in_list;
  bitstream::AdaptiveBitModel is_new;
  bitstream::AdaptiveIntegerModel residual[2];
  uint32_t previous[2] = {0, 0};
  const int64_t max_q = (int64_t{1} << p.bits) - 1;
  std::vector<uint32_t> codes(size_t{p.count} * 2, 0);
  std::vector<std::vector<uint32_t>> seen(num_vertices);
  indices->assign(triangles.size(), 0);
  table->assign(size_t{p.count} * 2, 0.0f);
  uint32_t next_new = 0;
  for (size_t c = 0; c < triangles.size(); ++c) {
    std::vector<uint32_t>& list = seen[triangles[c]];
    uint32_t index;
    if (!list.empty() && in_list.Decode(*dec) != 0) {
      const uint32_t slot = dec->DecodeBits(IndexBits(static_cast<uint32_t>(list.size())));
      DDC_FAIL_IF(slot >= list.size(), kCorruptData,
                  "texture coordinate of corner " + std::to_string(c) + " is invalid");
      (*indices)[c] = list[slot];
      continue;
    }
    const bool can_be_new = next_new < p.count;
    const bool must_be_new = next_new == 0;
    if (can_be_new && (must_be_new || is_new.Decode(*dec) != 0)) {
      index = next_new++;
      for (int k = 0; k < 2; ++k) {
        const uint32_t code = PredictTexcoordCode(indices->data(), c, codes, previous, k) +
                              static_cast<uint32_t>(residual[k].Decode(*dec));
        codes[2 * size_t{index} + k] = code;
        previous[k] = code;
        if (p.bits > 0) {
          DDC_FAIL_IF(code > max_q, kCorruptData,
                      "texture coordinate " + std::to_string(index) + " is out of range");
          (*table)[2 * size_t{index} + k] =
              static_cast<float>(p.origin[k] + static_cast<double>(code) * p.step[k]);
        } else {
          float value;
          std::memcpy(&value, &code, sizeof value);
          DDC_FAIL_IF(!std::isfinite(value), kCorruptData,
                      "texture coordinate " + std::to_string(index) + " is not finite");
          (*table)[2 * size_t{index} + k] = value;
        }
      }
    } else {
      DDC_FAIL_IF(next_new == 0, kCorruptData, "texture coordinates: no index to refer to");
      index = dec->DecodeBits(IndexBits(next_new));
      DDC_FAIL_IF(index >= next_new || std::find(list.begin(), list.end(), index) != list.end(),
                  kCorruptData,
                  "texture coordinate of corner " + std::to_string(c) + " is invalid");
    }
    (*indices)[c] = index;
    list.push_back(index);
    DDC_FAIL_IF(!dec->ok(), kCorruptData, "texture coordinates: coded bytes end early");
  }
  DDC_FAIL_IF(next_new != p.count, kCorruptData,
              "texture coordinates: " + std::to_string(next_new) + " of " +
                  std::to_string(p.count) + " coordinates used");
  return OkStatus();
}

Result<std::vector<float>> DecodeColors(bitstream::RangeDecoder* dec, uint32_t num_vertices,
                                        uint32_t channels, uint32_t bits) {
  std::vector<bitstream::AdaptiveIntegerModel> delta(channels);
  std::vector<int64_t> previous(channels, 0);
  const int64_t max_q = (int64_t{1} << bits) - 1;
  std::vector<float> colors(size_t{num_vertices} * channels);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    for (uint32_t k = 0; k < channels; ++k) {
      const int64_t q = previous[k] + delta[k].Decode(*dec);
      DDC_FAIL_IF(q < 0 || q > max_q || !dec->ok(), kCorruptData,
                  "colour of vertex " + std::to_string(v) + " is out of range");
      previous[k] = q;
      colors[size_t{v} * channels + k] =
          static_cast<float>(static_cast<double>(q) / static_cast<double>(max_q));
    }
  }
  return colors;
}

// Labels and per-corner indices follow the output triangles (faces' fans).
std::vector<uint32_t> PermuteLabels(const std::vector<uint32_t>& labels,
                                    const PolygonFaces& faces) {
  std::vector<uint32_t> out(faces.source.size());
  for (size_t j = 0; j < out.size(); ++j) out[j] = labels[faces.source[j]];
  return out;
}
std::vector<uint32_t> PermuteCorners(const std::vector<uint32_t>& corners,
                                     const PolygonFaces& faces) {
  std::vector<uint32_t> out(corners.size());
  for (size_t j = 0; j < faces.source.size(); ++j) {
    for (uint32_t c = 0; c < 3; ++c) {
      out[3 * j + c] = corners[3 * size_t{faces.source[j]} + (c + faces.rotation[j]) % 3];
    }
  }
  return out;
}

}  // namespace

Result<DecodedAttributes> DecodeAttributes(const uint8_t* data, size_t size, uint32_t num_vertices,
                                           const std::vector<uint32_t>& triangles) {
  bitstream::ByteReader in(data, size);
  DDC_ASSIGN_OR_RETURN(const uint8_t content, in.ReadU8());
  DDC_FAIL_IF(content == 0 || (content & ~kKnownAttributeContent) != 0, kCorruptData,
              "unknown or empty attribute content " + std::to_string(content));
  const size_t num_triangles = triangles.size() / 3;
  TexcoordParameters texcoords;
  if (content & kHasTexcoords) {
    DDC_ASSIGN_OR_RETURN(texcoords, ReadTexcoordParameters(&in, triangles.size()));
  }
  uint32_t color_channels = 0;
  uint32_t color_bits = 0;
  if (content & kHasColors) {
    DDC_ASSIGN_OR_RETURN(const uint8_t channels, in.ReadU8());
    DDC_ASSIGN_OR_RETURN(const uint8_t bits, in.ReadU8());
    DDC_FAIL_IF(channels != 3 && channels != 4, kCorruptData,
                "colour channels " + std::to_string(channels) + " (3 or 4)");
    DDC_FAIL_IF(bits < kMinColorBits || bits > kMaxColorBits, kCorruptData,
                "colour bits " + std::to_string(bits) + " outside 1..16");
    color_channels = channels;
    color_bits = bits;
  }
  DecodedAttributes out;
  MeshAttributes& a = out.attributes;
  if (content & kHasGroups) {
    DDC_ASSIGN_OR_RETURN(a.group_names, ReadNames(&in, "group"));
  }
  if (content & kHasMaterials) {
    DDC_ASSIGN_OR_RETURN(a.material_names, ReadNames(&in, "material"));
  }
  if (content & kHasMaterialLibrary) {
    DDC_ASSIGN_OR_RETURN(const bitstream::ByteSpan library, in.ReadBlob());
    a.material_library.assign(reinterpret_cast<const char*>(library.data), library.size);
    DDC_FAIL_IF(!base::IsValidLabelName(a.material_library), kCorruptData,
                "material library name holds a control byte");
  }

  bitstream::RangeDecoder dec(in.current(), in.remaining());
  // Without polygons no edge is coded and every triangle is its own face.
  const CodedEdges edges = (content & kHasPolygons) ? FindCodedEdges(triangles) : CodedEdges{};
  std::vector<uint8_t> flags(edges.first.size(), 0);
  if (content & kHasPolygons) {
    bitstream::AdaptiveBitModel diagonal;
    for (uint8_t& flag : flags) flag = static_cast<uint8_t>(diagonal.Decode(dec));
  }
  std::vector<uint32_t> corner_texcoords;
  if (content & kHasTexcoords) {
    DDC_RETURN_IF_ERROR(
        DecodeTexcoords(&dec, texcoords, num_vertices, triangles, &corner_texcoords, &a.texcoords));
  }
  if (content & kHasColors) {
    DDC_ASSIGN_OR_RETURN(a.colors, DecodeColors(&dec, num_vertices, color_channels, color_bits));
    a.color_channels = color_channels;
  }
  std::vector<uint32_t> groups;
  std::vector<uint32_t> materials;
  if (content & kHasGroups) {
    DDC_ASSIGN_OR_RETURN(
        groups,
        DecodeLabels(&dec, num_triangles, static_cast<uint32_t>(a.group_names.size()), "group"));
  }
  if (content & kHasMaterials) {
    DDC_ASSIGN_OR_RETURN(
        materials, DecodeLabels(&dec, num_triangles, static_cast<uint32_t>(a.material_names.size()),
                                "material"));
  }
  DDC_RETURN_IF_ERROR(dec.Finish());

  PolygonFaces faces = (content & kHasPolygons) ? BuildPolygonFaces(triangles, edges, flags)
                                                : LoneTriangleFaces(triangles);
  DDC_FAIL_IF(!faces.invalid_groups.empty(), kCorruptData,
              "polygons: the triangles joined at triangle " +
                  std::to_string(faces.invalid_groups[0][0]) + " do not form a fan polygon");
  DDC_FAIL_IF((content & kHasPolygons) && !faces.has_polygons, kCorruptData,
              "polygons: no diagonal is flagged");
  if (faces.has_polygons) a.polygon_sizes = faces.sizes;
  if (!corner_texcoords.empty()) a.texcoord_indices = PermuteCorners(corner_texcoords, faces);
  if (!groups.empty()) a.face_groups = PermuteLabels(groups, faces);
  if (!materials.empty()) a.face_materials = PermuteLabels(materials, faces);
  out.triangles = std::move(faces.triangles);
  return out;
}

}  // namespace ddc::codec
