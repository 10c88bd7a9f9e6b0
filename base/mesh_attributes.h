// SPDX-License-Identifier: Apache-2.0
// The rules of ddc::MeshAttributes (ddcodec/mesh_attributes.h), shared by ValidateAnimation,
// the readers and writers, and the stream's attribute coding (which refuses what breaks them).
#ifndef DDC_BASE_MESH_ATTRIBUTES_H_
#define DDC_BASE_MESH_ATTRIBUTES_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/mesh_attributes.h"
#include "ddcodec/status.h"

namespace ddc::base {

// kInvalidArgument naming the attribute and the first offending element unless `attributes`
// obeys its contract for V = num_vertices and the num_triangles triangles at `triangles`
// (3 indices each, already checked < num_vertices).
Status CheckMeshAttributes(const MeshAttributes& attributes, uint32_t num_vertices,
                           const uint32_t* triangles, size_t num_triangles);

// The rule for group and material names: no control bytes. Empty names are allowed.
bool IsValidLabelName(const std::string& name);

// The corners of polygon p, c0 ... c(n-1), from its n - 2 fan triangles starting at
// triangles[3 * first_triangle]. Precondition: the fan rule holds (CheckMeshAttributes).
void PolygonCorners(const uint32_t* triangles, size_t first_triangle, uint32_t size,
                    std::vector<uint32_t>* corners);

}  // namespace ddc::base

#endif  // DDC_BASE_MESH_ATTRIBUTES_H_
