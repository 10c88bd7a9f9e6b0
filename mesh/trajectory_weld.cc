// SPDX-License-Identifier: Apache-2.0
// WeldByTrajectory (mesh/trajectory_weld.h), shared by the glTF and Assimp readers.
#include "mesh/trajectory_weld.h"

#include <cstring>
#include <unordered_map>
#include <vector>

namespace ddc::mesh {
namespace {

uint64_t TrajectoryHash(const std::vector<float>& positions, uint32_t vertex, uint32_t num_input,
                        uint32_t num_frames) {
  uint64_t hash = 1469598103934665603ull;  // FNV-1a over the float bits
  for (uint32_t f = 0; f < num_frames; ++f) {
    uint32_t bits[3];
    std::memcpy(bits, positions.data() + (size_t{f} * num_input + vertex) * 3, sizeof bits);
    for (uint32_t b : bits) hash = (hash ^ b) * 1099511628211ull;
  }
  return hash;
}

bool SameTrajectory(const std::vector<float>& positions, uint32_t a, uint32_t b, uint32_t num_input,
                    uint32_t num_frames) {
  for (uint32_t f = 0; f < num_frames; ++f) {
    const float* pa = positions.data() + (size_t{f} * num_input + a) * 3;
    const float* pb = positions.data() + (size_t{f} * num_input + b) * 3;
    if (std::memcmp(pa, pb, 3 * sizeof(float)) != 0) return false;
  }
  return true;
}

}  // namespace

std::vector<uint32_t> WeldByTrajectory(const std::vector<float>& positions, uint32_t num_input,
                                       uint32_t num_frames, uint32_t* num_welded,
                                       std::vector<float>* welded_positions) {
  std::vector<uint32_t> welded_of_input(num_input);
  std::vector<uint32_t> representative;  // welded vertex -> its first input vertex
  std::unordered_multimap<uint64_t, uint32_t> by_hash;
  for (uint32_t v = 0; v < num_input; ++v) {
    const uint64_t hash = TrajectoryHash(positions, v, num_input, num_frames);
    uint32_t found = UINT32_MAX;
    const auto range = by_hash.equal_range(hash);
    for (auto it = range.first; it != range.second; ++it) {
      if (SameTrajectory(positions, representative[it->second], v, num_input, num_frames)) {
        found = it->second;
        break;
      }
    }
    if (found == UINT32_MAX) {
      found = static_cast<uint32_t>(representative.size());
      representative.push_back(v);
      by_hash.emplace(hash, found);
    }
    welded_of_input[v] = found;
  }
  const uint32_t n = static_cast<uint32_t>(representative.size());
  *num_welded = n;
  welded_positions->resize(size_t{num_frames} * n * 3);
  for (uint32_t f = 0; f < num_frames; ++f) {
    for (uint32_t w = 0; w < n; ++w) {
      std::memcpy(welded_positions->data() + (size_t{f} * n + w) * 3,
                  positions.data() + (size_t{f} * num_input + representative[w]) * 3,
                  3 * sizeof(float));
    }
  }
  return welded_of_input;
}

}  // namespace ddc::mesh
