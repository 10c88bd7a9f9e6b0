// SPDX-License-Identifier: Apache-2.0
#include "tests/mesh/gltf_test_builder.h"

#include <cstring>

namespace ddc::mesh::test {
namespace {

std::string Base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t word = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) word |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) word |= static_cast<unsigned char>(bytes[i + 2]);
    out.push_back(kDigits[(word >> 18) & 63]);
    out.push_back(kDigits[(word >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kDigits[(word >> 6) & 63] : '=');
    out.push_back(i + 2 < bytes.size() ? kDigits[word & 63] : '=');
  }
  return out;
}

void PutLe32(std::string* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

}  // namespace

GltfBuilder::GltfBuilder() {
  json_["asset"]["version"] = "2.0";
  json_["accessors"] = nlohmann::json::array();
  json_["bufferViews"] = nlohmann::json::array();
}

int GltfBuilder::AddView(const void* data, size_t bytes) {
  while (buffer_.size() % 4 != 0) buffer_.push_back('\0');
  nlohmann::json view;
  view["buffer"] = 0;
  view["byteOffset"] = buffer_.size();
  view["byteLength"] = bytes;
  buffer_.append(static_cast<const char*>(data), bytes);
  json_["bufferViews"].push_back(view);
  return static_cast<int>(json_["bufferViews"].size()) - 1;
}

int GltfBuilder::AddFloats(const std::vector<float>& values, const std::string& type) {
  const size_t width = type == "SCALAR" ? 1
                       : type == "VEC2" ? 2
                       : type == "VEC3" ? 3
                       : type == "VEC4" ? 4
                                        : 16;
  nlohmann::json accessor;
  accessor["bufferView"] = AddView(values.data(), values.size() * sizeof(float));
  accessor["componentType"] = 5126;
  accessor["count"] = values.size() / width;
  accessor["type"] = type;
  if (type == "SCALAR") {  // animation inputs need min / max
    accessor["min"] = {values.front()};
    accessor["max"] = {values.back()};
  }
  json_["accessors"].push_back(accessor);
  return static_cast<int>(json_["accessors"].size()) - 1;
}

int GltfBuilder::AddUint16(const std::vector<uint16_t>& values, const std::string& type) {
  const size_t width = type == "SCALAR" ? 1 : 4;
  nlohmann::json accessor;
  accessor["bufferView"] = AddView(values.data(), values.size() * sizeof(uint16_t));
  accessor["componentType"] = 5123;
  accessor["count"] = values.size() / width;
  accessor["type"] = type;
  json_["accessors"].push_back(accessor);
  return static_cast<int>(json_["accessors"].size()) - 1;
}

int GltfBuilder::AddNormalizedUint8(const std::vector<uint8_t>& values, const std::string& type) {
  const size_t width = type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
  nlohmann::json accessor;
  accessor["bufferView"] = AddView(values.data(), values.size());
  accessor["componentType"] = 5121;
  accessor["normalized"] = true;
  accessor["count"] = values.size() / width;
  accessor["type"] = type;
  json_["accessors"].push_back(accessor);
  return static_cast<int>(json_["accessors"].size()) - 1;
}

int GltfBuilder::AddSparseVec3(size_t count, const std::vector<uint16_t>& indices,
                               const std::vector<float>& values) {
  nlohmann::json accessor;
  accessor["componentType"] = 5126;
  accessor["count"] = count;
  accessor["type"] = "VEC3";
  accessor["sparse"]["count"] = indices.size();
  accessor["sparse"]["indices"]["bufferView"] =
      AddView(indices.data(), indices.size() * sizeof(uint16_t));
  accessor["sparse"]["indices"]["componentType"] = 5123;
  accessor["sparse"]["values"]["bufferView"] = AddView(values.data(), values.size() * 4);
  json_["accessors"].push_back(accessor);
  return static_cast<int>(json_["accessors"].size()) - 1;
}

int GltfBuilder::AddNormalizedShortVec3(const std::vector<int16_t>& values) {
  // Each VEC3 of shorts padded to 8 bytes (glTF's 4-byte element alignment).
  std::vector<int16_t> padded;
  for (size_t i = 0; i < values.size(); i += 3) {
    padded.insert(padded.end(), {values[i], values[i + 1], values[i + 2], 0});
  }
  nlohmann::json accessor;
  const int view = AddView(padded.data(), padded.size() * sizeof(int16_t));
  json_["bufferViews"][view]["byteStride"] = 8;
  accessor["bufferView"] = view;
  accessor["componentType"] = 5122;
  accessor["normalized"] = true;
  accessor["count"] = values.size() / 3;
  accessor["type"] = "VEC3";
  json_["accessors"].push_back(accessor);
  return static_cast<int>(json_["accessors"].size()) - 1;
}

std::string GltfBuilder::Gltf() const {
  nlohmann::json out = json_;
  out["buffers"] = {{{"byteLength", buffer_.size()},
                     {"uri", "data:application/octet-stream;base64," + Base64(buffer_)}}};
  return out.dump();
}

std::string GltfBuilder::Glb() const {
  nlohmann::json out = json_;
  out["buffers"] = {{{"byteLength", buffer_.size()}}};
  std::string text = out.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  std::string bin = buffer_;
  while (bin.size() % 4 != 0) bin.push_back('\0');
  std::string glb;
  PutLe32(&glb, 0x46546C67);
  PutLe32(&glb, 2);
  PutLe32(&glb, static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  PutLe32(&glb, static_cast<uint32_t>(text.size()));
  PutLe32(&glb, 0x4E4F534A);
  glb += text;
  PutLe32(&glb, static_cast<uint32_t>(bin.size()));
  PutLe32(&glb, 0x004E4942);
  glb += bin;
  return glb;
}

}  // namespace ddc::mesh::test
