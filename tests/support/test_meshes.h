// SPDX-License-Identifier: Apache-2.0
// Meshes and animations generated in code, shared by every test folder: grids, icospheres and
// waving grid animations. Deterministic (fixed seeds, no data files).
#ifndef DDC_TESTS_SUPPORT_TEST_MESHES_H_
#define DDC_TESTS_SUPPORT_TEST_MESHES_H_

#include <cstdint>

#include "ddcodec/animation.h"
#include "ddcodec/processing.h"

namespace ddc::testing {

// How a grid cell with corners a = (x, y), b = (x + 1, y), c = (x, y + 1), d = (x + 1, y + 1)
// is split. Coders and operators see different meshes for each, so tests pin one.
enum class GridDiagonal {
  kRising,       // along a-d: triangles (a, b, d), (a, d, c)
  kFalling,      // along b-c: triangles (a, b, c), (b, d, c)
  kAlternating,  // kRising where x + y is even, kFalling where it is odd
};

// (cells_x + 1) x (cells_y + 1) vertices, row-major (vertex (x, y) is y (cells_x + 1) + x), at
// (width x / cells_x, height y / cells_y, 0); two triangles per cell, cells row by row,
// counter-clockwise seen from +z.
TriangleMesh Grid(uint32_t cells_x, uint32_t cells_y, GridDiagonal diagonal, double width = 1.0,
                  double height = 1.0);

// Unit icosphere by repeated midpoint subdivision: level 0 is the icosahedron (12 vertices),
// every level splits each triangle in four, the new vertices (edge midpoints pushed to the
// sphere) numbered in creation order. V = 10 * 4^levels + 2. Faces outward.
TriangleMesh Icosphere(int levels);

// Geodesic sphere of `radius`: every icosahedron face split into frequency^2 triangles on the
// flat face, vertices then projected to the sphere. V = 10 f^2 + 2, for any frequency f >= 1
// (frequency 2^k has Icosphere(k)'s vertex count, not its positions or order). Faces outward.
TriangleMesh GeodesicSphere(uint32_t frequency, double radius);

// The motion of WavingGrid.
enum class GridWave {
  // Spacing 1 (x = column, y = row), z = sin(0.5 x + 0.3 f), every coordinate plus seeded
  // uniform noise in [-0.05, 0.05]: varied edge lengths and motions at a known scale.
  kRipple,
  // The unit square centred at the origin (seeded jitter of 0.01), waving in z, twisting about
  // z and drifting in x over the frames, plus a small per-vertex oscillation of random
  // frequency: smooth in time like a real animation, with a gradually decaying PCA spectrum.
  kTwisting,
};

// A cols x rows vertex grid (cols, rows >= 2; vertex (x, y) is y cols + x), triangulated as
// Grid(cols - 1, rows - 1, GridDiagonal::kFalling), moving as `wave` over `frames` frames.
AnimatedMesh WavingGrid(GridWave wave, uint32_t cols, uint32_t rows, uint32_t frames,
                        uint32_t seed = 7);

}  // namespace ddc::testing

#endif  // DDC_TESTS_SUPPORT_TEST_MESHES_H_
