// SPDX-License-Identifier: Apache-2.0
// Pieces of ReadGltfAnimation (gltf_reader.cc) over a tinygltf::Model. Private to mesh/: the
// public headers never include tiny_gltf.h.
#ifndef DDC_MESH_GLTF_INTERNAL_H_
#define DDC_MESH_GLTF_INTERNAL_H_

// No image codec: the codec reads geometry only (and libstb is not a dependency). Every file
// including tiny_gltf.h must see the same configuration, so it is included from here only.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/status.h"
#include "mesh/mat4.h"
#include "mesh/trajectory_weld.h"

namespace ddc::mesh {

// Reads path (.glb or .gltf, told apart by content) into model. Errors name the file:
// kIoError for a missing file or buffer, kInvalidArgument otherwise.
Status LoadGltfModel(const std::string& path, tinygltf::Model* model);

// An accessor's elements as floats (count x components), sparse substitution applied,
// normalized integers mapped per the glTF spec. `what` names the use in messages.
Result<std::vector<float>> ReadFloatAccessor(const tinygltf::Model& model, int index,
                                             const std::string& what);
// An accessor of unsigned integers (indices, JOINTS_n) as uint32.
Result<std::vector<uint32_t>> ReadUintAccessor(const tinygltf::Model& model, int index,
                                               const std::string& what);

// A primitive's geometry: float32 positions (x, y, z per vertex) and triangle indices into them;
// TEXCOORD_0 (u, v as stored: origin top left) and COLOR_0 (color_channels per vertex) when the
// primitive has them.
struct PrimitiveGeometry {
  std::vector<float> positions;
  std::vector<uint32_t> triangles;
  std::vector<float> texcoords;
  std::vector<float> colors;
  uint32_t color_channels = 0;
};
// Decodes a KHR_draco_mesh_compression primitive's POSITION, faces, TEXCOORD_0 and COLOR_0.
Result<PrimitiveGeometry> DecodeDracoPrimitive(const tinygltf::Model& model,
                                               const tinygltf::Value& extension,
                                               const std::string& what);

// One animation sampler, its keys read: `width` floats per key value (CUBICSPLINE: stored as
// in-tangent, value, out-tangent per key).
struct Sampler {
  std::vector<float> times;
  std::vector<float> values;
  int width = 0;
  enum class Interpolation { kLinear, kStep, kCubic } interpolation = Interpolation::kLinear;
  bool quaternion = false;  // LINEAR means slerp; results are normalized
};
Result<Sampler> ReadSampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& s,
                            int width, bool quaternion, const std::string& what);
// The sampler's value at time t (clamped to its keys) into out[0 .. width).
void EvaluateSampler(const Sampler& sampler, double t, double* out);

}  // namespace ddc::mesh

#endif  // DDC_MESH_GLTF_INTERNAL_H_
