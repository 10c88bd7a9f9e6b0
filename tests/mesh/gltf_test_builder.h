// SPDX-License-Identifier: Apache-2.0
// Builds small glTF 2.0 files in the tests: accessors appended to one binary buffer, the rest
// of the JSON written by the test; saved as .gltf (data-URI buffer) or .glb.
#ifndef DDC_TESTS_MESH_GLTF_TEST_BUILDER_H_
#define DDC_TESTS_MESH_GLTF_TEST_BUILDER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ddc::mesh::test {

class GltfBuilder {
 public:
  GltfBuilder();
  // A FLOAT accessor of `type` ("SCALAR", "VEC3", "VEC4", "MAT4") over values; returns its index.
  int AddFloats(const std::vector<float>& values, const std::string& type);
  // An UNSIGNED_SHORT accessor (indices, JOINTS_0) of `type`.
  int AddUint16(const std::vector<uint16_t>& values, const std::string& type);
  // A sparse FLOAT VEC3 accessor of `count` zeros with values substituted at indices.
  int AddSparseVec3(size_t count, const std::vector<uint16_t>& indices,
                    const std::vector<float>& values);
  // A normalized UNSIGNED_BYTE accessor of `type` ("VEC2", "VEC3", "VEC4": TEXCOORD_0, COLOR_0).
  int AddNormalizedUint8(const std::vector<uint8_t>& values, const std::string& type);
  // A normalized SHORT VEC3 accessor (a morph target's quantized displacements).
  int AddNormalizedShortVec3(const std::vector<int16_t>& values);

  nlohmann::json& json() { return json_; }
  // The file text with the buffer as a base64 data URI.
  std::string Gltf() const;
  // The binary container: JSON chunk and BIN chunk.
  std::string Glb() const;

 private:
  int AddView(const void* data, size_t bytes);
  nlohmann::json json_;
  std::string buffer_;
};

}  // namespace ddc::mesh::test

#endif  // DDC_TESTS_MESH_GLTF_TEST_BUILDER_H_
