// SPDX-License-Identifier: Apache-2.0
#include "tests/mesh/mesh_test_util.h"

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace ddc::mesh::test {
namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "ddc-mesh-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::perror("mkdtemp");
    std::abort();
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  // Restore permissions a test may have removed, so everything can be deleted.
  for (auto it = fs::recursive_directory_iterator(path_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code perm_ec;
    if (!it->is_symlink(perm_ec))
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, perm_ec);
  }
  fs::remove_all(path_, ec);
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::abort();
  }
}

std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    names.push_back(it->path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool Exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}

AnimatedMesh TwoTriangleAnimation() {
  AnimatedMesh a;
  a.num_vertices = 4;
  a.num_frames = 2;
  a.triangles = {0, 1, 2, 0, 2, 3};
  a.positions = {0, 0, 0,    1, 0, 0,    1, 1, 0,     0, 1, 0,
                 0, 0, 0.5f, 1, 0, 0.5f, 1, 1, 0.25f, 0, 1, 0.125f};
  return a;
}

bool SameAnimation(const AnimatedMesh& a, const AnimatedMesh& b, std::string* why) {
  if (a.num_vertices != b.num_vertices || a.num_frames != b.num_frames) {
    *why = "counts differ: V " + std::to_string(a.num_vertices) + " vs " +
           std::to_string(b.num_vertices) + ", F " + std::to_string(a.num_frames) + " vs " +
           std::to_string(b.num_frames);
    return false;
  }
  if (a.triangles != b.triangles) {
    *why = "triangles differ";
    return false;
  }
  if (a.frame_names != b.frame_names) {
    *why = "frame names differ";
    return false;
  }
  if (a.positions.size() != b.positions.size()) {
    *why = "position array sizes differ";
    return false;
  }
  for (size_t i = 0; i < a.positions.size(); ++i) {
    if (std::memcmp(&a.positions[i], &b.positions[i], sizeof(float)) != 0) {
      *why = "position " + std::to_string(i) + " differs: " + std::to_string(a.positions[i]) +
             " vs " + std::to_string(b.positions[i]);
      return false;
    }
  }
  return true;
}

std::vector<float> CornerTexcoords(const MeshAttributes& attributes) {
  std::vector<float> out;
  for (const uint32_t entry : attributes.texcoord_indices) {
    out.push_back(attributes.texcoords.at(2 * size_t{entry}));
    out.push_back(attributes.texcoords.at(2 * size_t{entry} + 1));
  }
  return out;
}

std::vector<std::string> FaceNames(const std::vector<uint32_t>& labels,
                                   const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const uint32_t label : labels) out.push_back(names.at(label));
  return out;
}

}  // namespace ddc::mesh::test
