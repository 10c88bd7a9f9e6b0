// SPDX-License-Identifier: Apache-2.0
#include "codec/attributes_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "base/mesh_attributes.h"
#include "base/status_macros.h"
#include "bitstream/byte_io.h"
#include "bitstream/range_encoder.h"
#include "codec/attributes_shared.h"
#include "codec/integer_math_shared.h"
#include "codec/polygon_faces_shared.h"

namespace ddc::codec {
namespace {

// Decoded triangle j as input triangle source[j] rotated left by rotation[j].
struct TriangleMap {
  std::vector<uint32_t> source;
  std::vector<uint8_t> rotation;
  std::vector<uint32_t> new_of_input;  // decoded vertex of input vertex v
};

Result<TriangleMap> MapTriangles(uint32_t num_vertices, const std::vector<uint32_t>& input,
                                 const DecodedOrder& order) {
  const std::vector<uint32_t>& decoded = *order.decoded_triangles;
  const size_t num_triangles = decoded.size() / 3;
  TriangleMap map;
  map.new_of_input.resize(num_vertices);
  for (uint32_t n = 0; n < num_vertices; ++n) {
    const uint32_t v = order.vertex_order->empty() ? n : (*order.vertex_order)[n];
    map.new_of_input[v] = n;
  }
  map.source.resize(num_triangles);
  map.rotation.resize(num_triangles);
  for (size_t j = 0; j < num_triangles; ++j) {
    const uint32_t i =
        order.face_order->empty() ? static_cast<uint32_t>(j) : (*order.face_order)[j];
    const uint32_t a[3] = {map.new_of_input[input[3 * size_t{i}]],
                           map.new_of_input[input[3 * size_t{i} + 1]],
                           map.new_of_input[input[3 * size_t{i} + 2]]};
    const uint32_t* d = &decoded[3 * j];
    int rotation = -1;
    for (int r = 0; r < 3 && rotation < 0; ++r) {
      if (d[0] == a[r] && d[1] == a[(r + 1) % 3] && d[2] == a[(r + 2) % 3]) rotation = r;
    }
    DDC_FAIL_IF(rotation < 0, kInternal,
                "attributes: decoded triangle " + std::to_string(j) +
                    " is not a rotation of input triangle " + std::to_string(i));
    map.source[j] = i;
    map.rotation[j] = static_cast<uint8_t>(rotation);
  }
  return map;
}

// The diagonal flags of the coded edges, for the polygons still enabled.
std::vector<uint8_t> DiagonalFlags(const std::vector<uint32_t>& decoded, const CodedEdges& edges,
                                   const std::vector<uint64_t>& diagonals) {
  std::vector<uint8_t> flags(edges.first.size(), 0);
  for (size_t i = 0; i < edges.first.size(); ++i) {
    const uint64_t key =
        EdgeKey(CornerEdgeFrom(decoded, edges.first[i]), CornerEdgeTo(decoded, edges.first[i]));
    flags[i] = std::binary_search(diagonals.begin(), diagonals.end(), key) ? 1 : 0;
  }
  return flags;
}

// The polygons' diagonal flags: the encoder rebuilds the faces as the decoder will and gives up
// (leaves triangulated) every polygon that does not come back whole; repeated until none fails.
std::vector<uint8_t> PolygonFlags(const MeshAttributes& attributes,
                                  const std::vector<uint32_t>& input, const TriangleMap& map,
                                  const std::vector<uint32_t>& decoded, const CodedEdges& edges,
                                  uint32_t* triangulated) {
  const std::vector<uint32_t>& sizes = attributes.polygon_sizes;
  std::vector<uint32_t> polygon_of_input(input.size() / 3);
  std::vector<uint32_t> first_triangle(sizes.size());
  std::vector<bool> enabled(sizes.size());
  for (size_t p = 0, t = 0; p < sizes.size(); t += sizes[p] - 2, ++p) {
    first_triangle[p] = static_cast<uint32_t>(t);
    enabled[p] = sizes[p] > 3;
    for (uint32_t k = 0; k < sizes[p] - 2; ++k) polygon_of_input[t + k] = static_cast<uint32_t>(p);
  }
  std::vector<uint32_t> corners;
  for (;;) {
    std::vector<uint64_t> diagonals;
    for (size_t p = 0; p < sizes.size(); ++p) {
      if (!enabled[p]) continue;
      base::PolygonCorners(input.data(), first_triangle[p], sizes[p], &corners);
      const uint32_t apex = map.new_of_input[corners[0]];
      for (uint32_t i = 2; i + 1 < sizes[p]; ++i) {
        const uint32_t other = map.new_of_input[corners[i]];
        diagonals.push_back(EdgeKey(apex, other));
      }
    }
    std::sort(diagonals.begin(), diagonals.end());
    std::vector<uint8_t> flags = DiagonalFlags(decoded, edges, diagonals);
    const PolygonFaces faces = BuildPolygonFaces(decoded, edges, flags);
    // A polygon comes back whole when all its triangles are in one face of its size.
    std::vector<bool> whole(sizes.size(), true);
    for (size_t j = 0; j < map.source.size(); ++j) {
      const uint32_t p = polygon_of_input[map.source[j]];
      if (faces.sizes[faces.face_of_triangle[j]] != sizes[p]) whole[p] = false;
    }
    std::vector<uint32_t> polygon_of_face(faces.sizes.size(), ~0u);
    for (size_t j = 0; j < map.source.size(); ++j) {
      const uint32_t p = polygon_of_input[map.source[j]];
      uint32_t& owner = polygon_of_face[faces.face_of_triangle[j]];
      if (owner == ~0u) owner = p;
      if (owner != p) whole[p] = whole[owner] = false;
    }
    bool changed = false;
    for (size_t p = 0; p < sizes.size(); ++p) {
      if (enabled[p] && !whole[p]) {
        enabled[p] = false;
        ++*triangulated;
        changed = true;
      }
    }
    if (!changed) return flags;
  }
}

void EncodeTexcoords(const MeshAttributes& attributes, const TriangleMap& map,
                     uint32_t num_vertices, const std::vector<uint32_t>& decoded, uint32_t bits,
                     bitstream::ByteWriter* header, bitstream::RangeEncoder* enc) {
  // Corner indices in decoded order, the table renumbered by first use.
  std::vector<uint32_t> corner(decoded.size());
  for (size_t j = 0; j < map.source.size(); ++j) {
    for (uint32_t c = 0; c < 3; ++c) {
      corner[3 * j + c] =
          attributes.texcoord_indices[3 * size_t{map.source[j]} + (c + map.rotation[j]) % 3];
    }
  }
  std::vector<uint32_t> renumbered(attributes.texcoords.size() / 2, ~0u);
  std::vector<uint32_t> used;  // input index of each new index
  for (uint32_t& index : corner) {
    if (renumbered[index] == ~0u) {
      renumbered[index] = static_cast<uint32_t>(used.size());
      used.push_back(index);
    }
    index = renumbered[index];
  }
  double origin[2] = {0, 0};
  double step[2] = {1, 1};
  if (bits > 0) {
    const double levels = static_cast<double>((uint64_t{1} << bits) - 1);
    for (int k = 0; k < 2; ++k) {
      double lo = attributes.texcoords[2 * size_t{used[0]} + k];
      double hi = lo;
      for (const uint32_t i : used) {
        lo = std::min(lo, static_cast<double>(attributes.texcoords[2 * size_t{i} + k]));
        hi = std::max(hi, static_cast<double>(attributes.texcoords[2 * size_t{i} + k]));
      }
      origin[k] = lo;
      step[k] = hi > lo ? (hi - lo) / levels : 1.0;
    }
  }
  header->WriteVarint(used.size());
  header->WriteU8(static_cast<uint8_t>(bits));
  if (bits > 0) {
    for (const double o : origin) header->WriteU64(DoubleToBits(o));
    for (const double s : step) header->WriteU64(DoubleToBits(s));
  }

  // Every used coordinate's code: its quantized integer, or its float32 bit pattern.
  const int64_t max_q = (int64_t{1} << bits) - 1;
  std::vector<uint32_t> codes(used.size() * 2);
  for (size_t i = 0; i < used.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      const float value = attributes.texcoords[2 * size_t{used[i]} + k];
      uint32_t code;
      if (bits > 0) {
        code = static_cast<uint32_t>(std::clamp<int64_t>(
            std::llround((static_cast<double>(value) - origin[k]) / step[k]), 0, max_q));
      } else {
        std::memcpy(&code, &value, sizeof code);
      }
      codes[2 * i + k] = code;
    }
  }
  bitstream::AdaptiveBitModel in_list;
  bitstream::AdaptiveBitModel is_new;
  bitstream::AdaptiveIntegerModel residual[2];
  uint32_t previous[2] = {0, 0};
  std::vector<std::vector<uint32_t>> seen(num_vertices);
  uint32_t next_new = 0;
  for (size_t c = 0; c < corner.size(); ++c) {
    std::vector<uint32_t>& list = seen[decoded[c]];
    const uint32_t index = corner[c];
    const auto slot = std::find(list.begin(), list.end(), index);
    if (!list.empty()) in_list.Encode(*enc, slot != list.end());
    if (slot != list.end()) {
      enc->EncodeBits(static_cast<uint32_t>(slot - list.begin()),
                      IndexBits(static_cast<uint32_t>(list.size())));
      continue;
    }
    const bool fresh = index == next_new;
    if (next_new < used.size() && next_new > 0) is_new.Encode(*enc, fresh);
    if (fresh) {
      ++next_new;
      for (int k = 0; k < 2; ++k) {
        const uint32_t code = codes[2 * size_t{index} + k];
        const uint32_t predicted = PredictTexcoordCode(corner.data(), c, codes, previous, k);
        residual[k].Encode(*enc, static_cast<int32_t>(code - predicted));
        previous[k] = code;
      }
    } else {
      enc->EncodeBits(index, IndexBits(next_new));
    }
    list.push_back(index);
  }
}

void EncodeColors(const MeshAttributes& attributes, const std::vector<uint32_t>& vertex_order,
                  uint32_t num_vertices, uint32_t bits, bitstream::RangeEncoder* enc) {
  const uint32_t channels = attributes.color_channels;
  std::vector<bitstream::AdaptiveIntegerModel> delta(channels);
  std::vector<int64_t> previous(channels, 0);
  const double max_q = static_cast<double>((uint64_t{1} << bits) - 1);
  for (uint32_t n = 0; n < num_vertices; ++n) {
    const uint32_t v = vertex_order.empty() ? n : vertex_order[n];
    for (uint32_t k = 0; k < channels; ++k) {
      const int64_t q =
          std::llround(static_cast<double>(attributes.colors[size_t{v} * channels + k]) * max_q);
      delta[k].Encode(*enc, static_cast<int32_t>(q - previous[k]));
      previous[k] = q;
    }
  }
}

void WriteNames(const std::vector<std::string>& names, bitstream::ByteWriter* header) {
  header->WriteVarint(names.size());
  for (const std::string& name : names) {
    header->WriteBlob(reinterpret_cast<const uint8_t*>(name.data()), name.size());
  }
}

void EncodeLabels(const std::vector<uint32_t>& labels, const TriangleMap& map, uint32_t num_names,
                  bitstream::RangeEncoder* enc) {
  bitstream::AdaptiveBitModel same;
  std::optional<bitstream::AdaptiveFrequencyModel> model;
  if (num_names <= kMaxModelledLabels) model.emplace(num_names);
  const int raw_bits = IndexBits(num_names);
  uint32_t previous = 0;
  for (size_t j = 0; j < map.source.size(); ++j) {
    const uint32_t label = labels[map.source[j]];
    if (j > 0) {
      same.Encode(*enc, label == previous);
      if (label == previous) continue;
    }
    if (model) {
      model->Encode(*enc, label);
    } else {
      enc->EncodeBits(label, raw_bits);
    }
    previous = label;
  }
}

}  // namespace

Result<AttributeEncoding> EncodeAttributes(const MeshAttributes& attributes, uint32_t num_vertices,
                                           const std::vector<uint32_t>& input_triangles,
                                           const DecodedOrder& order, uint32_t texcoord_bits,
                                           uint32_t color_bits) {
  AttributeEncoding result;
  if (attributes.empty()) return result;
  const std::vector<uint32_t>& decoded = *order.decoded_triangles;
  DDC_ASSIGN_OR_RETURN(const TriangleMap map, MapTriangles(num_vertices, input_triangles, order));
  std::vector<uint8_t> flags;
  CodedEdges edges;
  if (!attributes.polygon_sizes.empty()) {
    edges = FindCodedEdges(decoded);
    flags = PolygonFlags(attributes, input_triangles, map, decoded, edges,
                         &result.polygons_triangulated);
  }
  const bool polygons = std::find(flags.begin(), flags.end(), 1) != flags.end();
  // Names of groups or materials no triangle uses are still sent: a label list needs names.
  const bool groups = !attributes.face_groups.empty();
  const bool materials = !attributes.face_materials.empty();
  uint8_t content = 0;
  if (polygons) content |= kHasPolygons;
  if (!attributes.texcoord_indices.empty()) content |= kHasTexcoords;
  if (!attributes.colors.empty()) content |= kHasColors;
  if (groups) content |= kHasGroups;
  if (materials) content |= kHasMaterials;
  if (!attributes.material_library.empty()) content |= kHasMaterialLibrary;
  if (content == 0) return result;  // only polygons, none of which the stream can rebuild

  bitstream::ByteWriter header;
  header.WriteU8(content);
  bitstream::ByteWriter coded;
  bitstream::RangeEncoder enc(&coded);
  if (polygons) {
    bitstream::AdaptiveBitModel diagonal;
    for (const uint8_t flag : flags) diagonal.Encode(enc, flag);
  }
  if (content & kHasTexcoords) {
    EncodeTexcoords(attributes, map, num_vertices, decoded, texcoord_bits, &header, &enc);
  }
  if (content & kHasColors) {
    header.WriteU8(static_cast<uint8_t>(attributes.color_channels));
    header.WriteU8(static_cast<uint8_t>(color_bits));
    EncodeColors(attributes, *order.vertex_order, num_vertices, color_bits, &enc);
  }
  if (groups) {
    WriteNames(attributes.group_names, &header);
    EncodeLabels(attributes.face_groups, map, static_cast<uint32_t>(attributes.group_names.size()),
                 &enc);
  }
  if (materials) {
    WriteNames(attributes.material_names, &header);
    EncodeLabels(attributes.face_materials, map,
                 static_cast<uint32_t>(attributes.material_names.size()), &enc);
  }
  if (content & kHasMaterialLibrary) {
    header.WriteBlob(reinterpret_cast<const uint8_t*>(attributes.material_library.data()),
                     attributes.material_library.size());
  }
  enc.Finish();
  result.payload = header.Take();
  const std::vector<uint8_t> coded_bytes = coded.Take();
  result.payload.insert(result.payload.end(), coded_bytes.begin(), coded_bytes.end());
  return result;
}

}  // namespace ddc::codec
