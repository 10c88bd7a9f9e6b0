// SPDX-License-Identifier: Apache-2.0
#include "tests/laplacian/test_meshes.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <utility>

#include "tests/support/test_meshes.h"

namespace ddc::laplacian::testing {

TestMesh Icosphere(int level) {
  const TriangleMesh sphere = ddc::testing::Icosphere(level);
  TestMesh mesh;
  mesh.num_vertices = sphere.num_vertices;
  mesh.triangles = sphere.triangles;
  mesh.positions = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      sphere.positions.data(), sphere.num_vertices, 3);
  return mesh;
}

TestMesh Tube(int rings, int segments, double radius, double length) {
  TestMesh mesh;
  mesh.num_vertices = static_cast<uint32_t>(rings * segments);
  mesh.positions.resize(mesh.num_vertices, 3);
  const double kPi = 3.14159265358979323846;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      // Alternate rings are rotated by half a segment: a less regular triangulation.
      const double a = 2.0 * kPi * (s + 0.5 * (r % 2)) / segments;
      mesh.positions.row(r * segments + s) << radius * std::cos(a), radius * std::sin(a),
          length * r / (rings - 1);
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = r * segments + s, b = r * segments + (s + 1) % segments;
      const uint32_t c = (r + 1) * segments + (s + 1) % segments, d = (r + 1) * segments + s;
      mesh.triangles.insert(mesh.triangles.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

TestMesh PerturbedCube(int n, double jitter, uint32_t seed) {
  TestMesh mesh;
  std::map<std::array<int, 3>, uint32_t> index;
  std::vector<Eigen::Vector3d> points;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  auto vertex = [&](std::array<int, 3> g) {
    auto it = index.find(g);
    if (it != index.end()) return it->second;
    Eigen::Vector3d p(2.0 * g[0] / n - 1.0, 2.0 * g[1] / n - 1.0, 2.0 * g[2] / n - 1.0);
    int on_faces = 0, fixed_axis = 0;
    for (int k = 0; k < 3; ++k) {
      if (g[k] == 0 || g[k] == n) {
        ++on_faces;
        fixed_axis = k;
      }
    }
    if (on_faces == 1) {  // strictly inside one face: move within its plane
      for (int k = 0; k < 3; ++k) {
        if (k != fixed_axis) p[k] += offset(rng) * 2.0 / n;
      }
    }
    points.push_back(p);
    const uint32_t id = static_cast<uint32_t>(points.size() - 1);
    index.emplace(g, id);
    return id;
  };
  // Each face: fixed axis a at value 0 or n; (u, w) the other axes, ordered so that
  // u x w points outward.
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      int u = (a + 1) % 3, w = (a + 2) % 3;
      if (side == 0) std::swap(u, w);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          auto grid = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[a] = side * n;
            g[u] = i + di;
            g[w] = j + dj;
            return vertex(g);
          };
          const uint32_t p00 = grid(0, 0), p10 = grid(1, 0), p11 = grid(1, 1), p01 = grid(0, 1);
          if ((i + j) % 2 == 0) {
            mesh.triangles.insert(mesh.triangles.end(), {p00, p10, p11, p00, p11, p01});
          } else {
            mesh.triangles.insert(mesh.triangles.end(), {p00, p10, p01, p10, p11, p01});
          }
        }
      }
    }
  }
  mesh.num_vertices = static_cast<uint32_t>(points.size());
  mesh.positions.resize(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) mesh.positions.row(i) = points[i].transpose();
  return mesh;
}

void Jitter(TestMesh* mesh, double amplitude, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (Eigen::Index i = 0; i < mesh->positions.rows(); ++i) {
    Eigen::Vector3d d(unit(rng), unit(rng), unit(rng));
    if (d.norm() > 1.0) d.normalize();
    mesh->positions.row(i) += amplitude * d.transpose();
  }
}

Eigen::MatrixXd DeformedFrames(const TestMesh& mesh, int frames) {
  const Eigen::Index V = mesh.positions.rows();
  Eigen::MatrixXd out(V, 3 * frames);
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
    for (Eigen::Index i = 0; i < V; ++i) {
      const Eigen::Vector3d p = mesh.positions.row(i).transpose();
      const double twist = 0.8 * t * p.z();
      const double breathe = 1.0 + 0.15 * t * std::sin(3.0 * p.x() + 2.0 * p.y());
      Eigen::Vector3d q(std::cos(twist) * p.x() - std::sin(twist) * p.y(),
                        std::sin(twist) * p.x() + std::cos(twist) * p.y(), p.z());
      q *= breathe;
      q.x() += 0.3 * t * q.z() * q.z();  // bend
      out.block(i, 3 * f, 1, 3) = q.transpose();
    }
  }
  return out;
}

std::optional<TestMesh> ReadObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::vector<Eigen::Vector3d> points;
  TestMesh mesh;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      s >> p.x() >> p.y() >> p.z();
      points.push_back(p);
    } else if (tag == "f") {
      std::string item;
      std::vector<uint32_t> corners;
      while (s >> item) corners.push_back(static_cast<uint32_t>(std::stoul(item)) - 1);
      if (corners.size() != 3) return std::nullopt;
      mesh.triangles.insert(mesh.triangles.end(), corners.begin(), corners.end());
    }
  }
  mesh.num_vertices = static_cast<uint32_t>(points.size());
  mesh.positions.resize(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) mesh.positions.row(i) = points[i].transpose();
  return mesh;
}

}  // namespace ddc::laplacian::testing
