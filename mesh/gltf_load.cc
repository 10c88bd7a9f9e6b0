// SPDX-License-Identifier: Apache-2.0
// LoadGltfModel: the file read whole, then parsed by tinygltf. Debian's tinygltf 2.7 rejects
// an "indices" accessor without a bufferView, which is exactly what a
// KHR_draco_mesh_compression primitive has (its indices are in the Draco buffer), so such
// primitives' "indices" are dropped from the JSON first (the Draco decoder gives the faces).
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "base/status_builders.h"
#include "mesh/gltf_internal.h"

namespace ddc::mesh {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"

uint32_t Le32(const unsigned char* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}
void PutLe32(std::string* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

// Drops "indices" from Draco-compressed primitives. Returns whether the JSON changed.
bool DropDracoIndices(nlohmann::json* root) {
  bool changed = false;
  if (!root->is_object() || !root->contains("meshes") || !(*root)["meshes"].is_array()) {
    return false;
  }
  for (nlohmann::json& mesh : (*root)["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) {
      continue;
    }
    for (nlohmann::json& primitive : mesh["primitives"]) {
      if (primitive.is_object() && primitive.contains("extensions") &&
          primitive["extensions"].is_object() &&
          primitive["extensions"].contains("KHR_draco_mesh_compression") &&
          primitive.contains("indices")) {
        primitive.erase("indices");
        changed = true;
      }
    }
  }
  return changed;
}

// The JSON text with Draco primitives' indices dropped; `text` unchanged when none.
Status Rewrite(const std::string& path, std::string* text) {
  nlohmann::json root = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return InvalidArgument(path + ": the glTF JSON does not parse");
  if (DropDracoIndices(&root)) *text = root.dump();
  return OkStatus();
}

// A .glb with its JSON chunk rewritten; the other chunks are kept byte for byte.
Status RewriteGlb(const std::string& path, std::string* bytes) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes->data());
  if (bytes->size() < 20 || Le32(p) != kGlbMagic) {
    return InvalidArgument(path + ": not a glTF binary (no 'glTF' header)");
  }
  if (Le32(p + 4) != 2) {
    return InvalidArgument(path + ": glTF binary version " + std::to_string(Le32(p + 4)) +
                           " (only 2 is read)");
  }
  const uint32_t total = Le32(p + 8);
  const uint32_t json_length = Le32(p + 12);
  if (total != bytes->size() || Le32(p + 16) != kJsonChunk || json_length > total - 20) {
    return InvalidArgument(path + ": truncated or malformed glTF binary (header says " +
                           std::to_string(total) + " bytes, file has " +
                           std::to_string(bytes->size()) + ")");
  }
  std::string json = bytes->substr(20, json_length);
  const std::string rest = bytes->substr(20 + size_t{json_length});
  const std::string original = json;
  Status rewritten = Rewrite(path, &json);
  if (!rewritten.ok()) return rewritten;
  if (json == original) return OkStatus();
  while (json.size() % 4 != 0) json.push_back(' ');
  std::string out;
  PutLe32(&out, kGlbMagic);
  PutLe32(&out, 2);
  PutLe32(&out, static_cast<uint32_t>(20 + json.size() + rest.size()));
  PutLe32(&out, static_cast<uint32_t>(json.size()));
  PutLe32(&out, kJsonChunk);
  out += json;
  out += rest;
  *bytes = std::move(out);
  return OkStatus();
}

// Images are not decoded: the codec reads geometry only.
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

}  // namespace

Status LoadGltfModel(const std::string& path, tinygltf::Model* model) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return IoError(path + ": no such file (or not a regular file)");
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return IoError(path + ": cannot be read");
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  Status rewritten = binary ? RewriteGlb(path, &bytes) : Rewrite(path, &bytes);
  if (!rewritten.ok()) return rewritten;

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(SkipImage, nullptr);
  std::string error, warning;
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(model, &error, &warning,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(model, &error, &warning, bytes.data(),
                                          static_cast<unsigned>(bytes.size()), base_dir);
  while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
  if (ok) return OkStatus();
  const std::string message = path + ": not a readable glTF " + (binary ? "binary" : "file") +
                              (error.empty() ? "" : ": " + error);
  if (error.find("File not found") != std::string::npos ||
      error.find("File read error") != std::string::npos) {
    return IoError(message);
  }
  return InvalidArgument(message);
}

}  // namespace ddc::mesh
