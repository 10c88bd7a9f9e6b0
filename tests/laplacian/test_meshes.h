// SPDX-License-Identifier: Apache-2.0
// Small procedural meshes for the laplacian tests, with Eigen positions (the shared fixtures of
// tests/support/test_meshes.h converted, and shapes only these tests use), and a minimal OBJ
// reader for the shared sequences.
#ifndef DDC_TESTS_LAPLACIAN_TEST_MESHES_H_
#define DDC_TESTS_LAPLACIAN_TEST_MESHES_H_

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ddc::laplacian::testing {

struct TestMesh {
  uint32_t num_vertices = 0;
  std::vector<uint32_t> triangles;  // counter-clockwise seen from outside
  Eigen::MatrixXd positions;        // num_vertices x 3
};

// The shared unit icosphere (tests/support/test_meshes.h) with its positions as a matrix.
TestMesh Icosphere(int level);

// Open cylinder (two boundary loops): `rings` loops of `segments` vertices along z.
TestMesh Tube(int rings, int segments, double radius, double length);

// Surface of the cube [-1, 1]^3, each face an n x n grid; vertices strictly inside a
// face move within the face's plane by up to jitter * (2 / n) (faces stay flat), with a
// fixed seed; quads split along alternating diagonals.
TestMesh PerturbedCube(int n, double jitter, uint32_t seed);

// Moves every vertex by a random vector of length <= amplitude (fixed seed).
void Jitter(TestMesh* mesh, double amplitude, uint32_t seed);

// Frames of a smooth deformation (bend + twist + breathing) of mesh positions, stacked as
// columns: V x (3 * frames).
Eigen::MatrixXd DeformedFrames(const TestMesh& mesh, int frames);

// Reads "v x y z" and "f a b c" (1-based, optional /texture/normal parts) lines.
std::optional<TestMesh> ReadObj(const std::string& path);

}  // namespace ddc::laplacian::testing

#endif  // DDC_TESTS_LAPLACIAN_TEST_MESHES_H_
