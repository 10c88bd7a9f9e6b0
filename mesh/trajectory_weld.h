// SPDX-License-Identifier: Apache-2.0
// Welding sampled vertices whose positions are bit-identical in every frame, so that the
// unwelded triangle soups many exporters write (glTF, FBX, Collada) get the connectivity the
// codec needs. Free of any importer's headers.
#ifndef DDC_MESH_TRAJECTORY_WELD_H_
#define DDC_MESH_TRAJECTORY_WELD_H_

#include <cstdint>
#include <vector>

namespace ddc::mesh {

// Input vertices whose trajectories (all frames, bitwise float32) are equal become one.
// positions: num_frames x num_input x 3. Returns welded_of_input; *num_welded is set and
// *welded_positions holds num_frames x num_welded x 3. Welded vertices are numbered in order
// of first appearance.
std::vector<uint32_t> WeldByTrajectory(const std::vector<float>& positions, uint32_t num_input,
                                       uint32_t num_frames, uint32_t* num_welded,
                                       std::vector<float>* welded_positions);

}  // namespace ddc::mesh

#endif  // DDC_MESH_TRAJECTORY_WELD_H_
