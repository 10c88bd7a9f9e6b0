// SPDX-License-Identifier: Apache-2.0
// SplitForGltf and JsonString (mesh/glb_split.h).
#include "mesh/glb_split.h"

#include <unordered_map>

namespace ddc::mesh {
namespace {

uint64_t PairKey(uint32_t a, uint32_t b) { return uint64_t{a} << 32 | b; }

// The length of the well-formed UTF-8 sequence starting at text[i] (RFC 3629: no overlongs,
// no surrogates, at most U+10FFFF), 0 when there is none.
size_t Utf8Length(const std::string& text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned lead = byte(i);
  if (lead < 0x80) return 1;
  size_t length = 0;
  unsigned low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

GlbSplit SplitForGltf(uint32_t num_vertices, const std::vector<uint32_t>& triangles,
                      const MeshAttributes& attributes) {
  const bool textured = !attributes.texcoord_indices.empty();
  // Distinct (vertex, texcoord) pairs in order of first use, then counted per vertex.
  std::unordered_map<uint64_t, uint32_t> pair_of_key;
  std::vector<uint32_t> pair_vertex, pair_texcoord, pair_of_corner(triangles.size());
  std::vector<uint32_t> copies(num_vertices, 0);
  for (size_t c = 0; c < triangles.size(); ++c) {
    const uint32_t v = triangles[c];
    const uint32_t t = textured ? attributes.texcoord_indices[c] : GlbSplit::kNoTexcoord;
    const auto inserted =
        pair_of_key.emplace(PairKey(v, t), static_cast<uint32_t>(pair_vertex.size()));
    if (inserted.second) {
      pair_vertex.push_back(v);
      pair_texcoord.push_back(t);
      ++copies[v];
    }
    pair_of_corner[c] = inserted.first->second;
  }
  // Vertex v's copies start at first[v]; a vertex no corner uses still gets one (its
  // position is kept).
  std::vector<uint32_t> first(num_vertices);
  uint32_t total = 0;
  for (uint32_t v = 0; v < num_vertices; ++v) {
    first[v] = total;
    total += copies[v] == 0 ? 1 : copies[v];
  }
  GlbSplit split;
  split.source.resize(total);
  split.texcoord.assign(total, GlbSplit::kNoTexcoord);
  for (uint32_t v = 0; v < num_vertices; ++v) split.source[first[v]] = v;
  std::vector<uint32_t> gltf_of_pair(pair_vertex.size());
  std::vector<uint32_t> placed(num_vertices, 0);
  for (size_t p = 0; p < pair_vertex.size(); ++p) {
    const uint32_t v = pair_vertex[p];
    const uint32_t g = first[v] + placed[v]++;
    split.source[g] = v;
    split.texcoord[g] = pair_texcoord[p];
    gltf_of_pair[p] = g;
  }

  std::unordered_map<uint64_t, size_t> primitive_of_labels;
  for (size_t t = 0; t < triangles.size() / 3; ++t) {
    const uint32_t group = attributes.face_groups.empty() ? 0 : attributes.face_groups[t];
    const uint32_t material = attributes.face_materials.empty() ? 0 : attributes.face_materials[t];
    const auto inserted =
        primitive_of_labels.emplace(PairKey(group, material), split.primitives.size());
    if (inserted.second) split.primitives.push_back({group, material, {}});
    std::vector<uint32_t>& indices = split.primitives[inserted.first->second].indices;
    for (size_t c = 3 * t; c < 3 * t + 3; ++c) indices.push_back(gltf_of_pair[pair_of_corner[c]]);
  }
  return split;
}

std::string JsonString(const std::string& text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8Length(text, i);
    if (byte == '"' || byte == '\\') {
      out += '\\';
      out += static_cast<char>(byte);
    } else if (byte < 0x20 || byte == 0x7F) {
      out += "\\u00";
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
    } else if (length == 0) {  // Latin-1 byte as its code point, U+0080 .. U+00FF
      out += static_cast<char>(0xC0 | (byte >> 6));
      out += static_cast<char>(0x80 | (byte & 0x3F));
    } else {
      out.append(text, i, length);
      i += length;
      continue;
    }
    ++i;
  }
  return out + "\"";
}

}  // namespace ddc::mesh
