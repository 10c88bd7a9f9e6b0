// SPDX-License-Identifier: Apache-2.0
// Procedural meshes for the processing tests and experiments, as ddc::TriangleMesh, besides the
// shared grids and spheres of tests/support/test_meshes.h.
#ifndef DDC_TESTS_PROCESSING_PROCESSING_MESHES_H_
#define DDC_TESTS_PROCESSING_PROCESSING_MESHES_H_

#include <cstdint>
#include <vector>

#include "ddcodec/processing.h"

namespace ddc::processing::testing {

// Polar disk of radius 1 in z = 0: a centre vertex, `rings` rings of `sectors` vertices at
// radii k / rings (odd rings turned by half a sector), boundary = the last ring (a regular
// polygon inscribed in the unit circle). Faces counter-clockwise seen from +z.
TriangleMesh PolarDisk(uint32_t rings, uint32_t sectors);

// Adds `amplitude` * sin(3x) cos(2y) + ... to z: a bumpy, non-planar height field.
void AddBumps(TriangleMesh* mesh, double amplitude);
// Moves every coordinate (or only z when z_only) by a uniform random amount in
// [-amplitude, amplitude], fixed seed.
void AddNoise(TriangleMesh* mesh, double amplitude, uint32_t seed, bool z_only);
// Keeps the triangles whose three vertices satisfy keep(v), then drops unused vertices.
TriangleMesh Submesh(const TriangleMesh& mesh, const std::vector<bool>& keep);
// Reverses every triangle's orientation.
TriangleMesh Flipped(TriangleMesh mesh);

// Enclosed signed volume (divergence theorem; positive for outward faces).
double Volume(const TriangleMesh& mesh);
// Largest |a_i - b_i| over the positions.
double MaxDifference(const TriangleMesh& a, const TriangleMesh& b);
// Population variance of the z coordinates.
double HeightVariance(const TriangleMesh& mesh);

}  // namespace ddc::processing::testing

#endif  // DDC_TESTS_PROCESSING_PROCESSING_MESHES_H_
