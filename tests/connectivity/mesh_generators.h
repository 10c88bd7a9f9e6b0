// SPDX-License-Identifier: Apache-2.0
// Small triangle meshes generated in code for the connectivity tests (connectivity only), the
// orders and defects that real files have, and (temporary) a minimal OBJ face reader.
#ifndef DDC_TESTS_CONNECTIVITY_MESH_GENERATORS_H_
#define DDC_TESTS_CONNECTIVITY_MESH_GENERATORS_H_

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace ddc::connectivity::testing {

struct TestMesh {
  uint32_t num_vertices = 0;
  std::vector<uint32_t> triangles;  // 3 per face
  uint32_t num_faces() const { return static_cast<uint32_t>(triangles.size() / 3); }
};

// The connectivity of the shared fixtures (tests/support/test_meshes.h): a w x h cell grid
// split along its rising diagonals, and the unit icosphere subdivided `levels` times.
TestMesh Grid(uint32_t w, uint32_t h);
// An open cylinder: `rings` rings of `segments` vertices, ring by ring.
TestMesh Tube(uint32_t rings, uint32_t segments);
TestMesh Icosphere(int levels);
// Concatenation: b's vertices follow a's.
TestMesh Concatenate(const TestMesh& a, const TestMesh& b);

// Random vertex relabelling, face shuffle and per-face corner rotation (orientation kept).
TestMesh ShuffleVertices(const TestMesh& m, std::mt19937& rng);
TestMesh ShuffleFaces(const TestMesh& m, std::mt19937& rng);
TestMesh RotateCorners(const TestMesh& m, std::mt19937& rng);

// TEMPORARY until the mesh module's OBJ reader is merged: vertex count and faces of an OBJ
// file ("v ..." lines counted, "f a b c" with 1-based indices, optional /vt/vn ignored,
// polygons fanned). nullopt if the file cannot be read or an index is out of range.
std::optional<TestMesh> ReadObjConnectivity(const std::string& path);
// The first frame file of a shared sequence folder (natural sort), or "" if none.
std::string FirstFrameFile(const std::string& sequence_dir);

}  // namespace ddc::connectivity::testing

#endif  // DDC_TESTS_CONNECTIVITY_MESH_GENERATORS_H_
