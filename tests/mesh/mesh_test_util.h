// SPDX-License-Identifier: Apache-2.0
// Helpers for the mesh tests: a scratch folder removed at the end, file writing, listings.
#ifndef DDC_TESTS_MESH_MESH_TEST_UTIL_H_
#define DDC_TESTS_MESH_MESH_TEST_UTIL_H_

#include <string>
#include <vector>

#include "ddcodec/animation.h"

namespace ddc::mesh::test {

// A fresh folder under the system temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  // path()/name (not created).
  std::string Sub(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Writes bytes to path (creating parent folders); aborts the test binary on failure.
void WriteFile(const std::string& path, const std::string& bytes);
// Names in a folder (including hidden ones), sorted bytewise; empty if it does not exist.
std::vector<std::string> ListDir(const std::string& dir);
bool Exists(const std::string& path);

// A tiny two-frame animation: a unit square split into two triangles, lifted in frame 1.
AnimatedMesh TwoTriangleAnimation();

// True when a and b hold the same counts, triangles, frame names and bit-identical positions.
// On a difference, *why says where.
bool SameAnimation(const AnimatedMesh& a, const AnimatedMesh& b, std::string* why);

// Each triangle corner's (u, v), 2 floats per corner in triangle order: what the attributes'
// texcoord_indices mean, whatever their table's layout.
std::vector<float> CornerTexcoords(const MeshAttributes& attributes);
// Each face's name: names[labels[t]] (face_groups / group_names, face_materials / ...).
std::vector<std::string> FaceNames(const std::vector<uint32_t>& labels,
                                   const std::vector<std::string>& names);

}  // namespace ddc::mesh::test

#endif  // DDC_TESTS_MESH_MESH_TEST_UTIL_H_
