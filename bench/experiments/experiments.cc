// SPDX-License-Identifier: Apache-2.0
// Our versions of the thesis's Laplacian experiments (J. Dvořák 2018, §6.1–6.3): prints
// docs/experiments.md (Markdown) on stdout. Run through bench/experiments/run_experiments.sh.
//   experiments [--sequences DIR]   (DIR holds the unpacked shared sequences; default
//                                    $DDC_SEQUENCES or /tmp/ddc-data; missing ones are skipped)
// Deterministic: fixed seeds everywhere.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bench/laplacian/sequence.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "ddcodec/processing.h"
#include "laplacian/dd_fit.h"
#include "laplacian/mesh_topology.h"
#include "laplacian/operators.h"
#include "laplacian/properties.h"
#include "processing/operator.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace {

using ddc::LaplacianKind;
using ddc::TriangleMesh;
using SpMat = Eigen::SparseMatrix<double>;

constexpr LaplacianKind kKinds[] = {LaplacianKind::kKirchhoff, LaplacianKind::kTutte,
                                    LaplacianKind::kCotan,     LaplacianKind::kCotanArea,
                                    LaplacianKind::kSymCotan,  LaplacianKind::kMeanValue,
                                    LaplacianKind::kDd,        LaplacianKind::kDdAsymmetric};
constexpr const char* kNoThesis = "thesis value not available here";

std::string sequences_root;

template <typename T>
T OrDie(ddc::Result<T> r, const char* what) {
  if (!r.ok()) {
    std::fprintf(stderr, "experiments: %s: %s\n", what, r.status().ToString().c_str());
    std::exit(1);
  }
  return std::move(r).value();
}

ddc::LaplacianOptions Options(LaplacianKind kind, double ridge = ddc::LaplacianOptions{}.dd_ridge) {
  ddc::LaplacianOptions o;
  o.kind = kind;
  o.dd_ridge = ridge;
  return o;
}

std::string KindLabel(LaplacianKind kind) { return ddc::LaplacianKindName(kind); }

// The operator of a kind on a static mesh (DD fitted on its own positions), internal form.
ddc::processing::Operator OperatorOf(const TriangleMesh& mesh, const ddc::LaplacianOptions& o,
                                     const Eigen::MatrixXd* dd_data = nullptr) {
  const auto topology = OrDie(ddc::processing::TopologyOf(mesh), "topology");
  const Eigen::MatrixXd x = ddc::processing::ToMatrix(mesh.positions, mesh.num_vertices);
  return OrDie(ddc::processing::BuildOperator(o, topology, x, dd_data), "operator");
}

TriangleMesh FromPlanar(const ddc::laplacian::PlanarMesh& p) {
  TriangleMesh m;
  m.num_vertices = p.num_vertices;
  m.triangles = p.triangles;
  m.positions = ddc::processing::FromMatrix(p.positions);
  return m;
}

std::optional<ddc::AnimatedMesh> ReadSequence(const std::string& name) {
  auto read = ddc::ReadAnimationFolder(sequences_root + "/" + name);
  if (!read.ok()) return std::nullopt;
  return std::move(read.value().animation);
}

TriangleMesh ProceduralFrame(ddc::ProceduralKind kind, uint32_t resolution) {
  ddc::ProceduralOptions o;
  o.frames = 1;
  o.resolution = resolution;
  return ddc::MeshFromFrame(OrDie(ddc::MakeProceduralAnimation(kind, o), "procedural"), 0);
}

// ---------------------------------------------------------------------------------------
// A disk-shaped cut-out: faces grown breadth-first from a seed face, a face being added only
// when it keeps the region a topological disk (it shares one edge with the region and brings
// a new vertex, or shares two consecutive boundary edges), until `target` vertices.
TriangleMesh DiskCutout(const TriangleMesh& mesh, uint32_t seed_face, uint32_t target) {
  const size_t nf = mesh.num_triangles();
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edge_faces;
  auto key = [](uint32_t a, uint32_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (uint32_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      edge_faces[key(mesh.triangles[3 * f + k], mesh.triangles[3 * f + (k + 1) % 3])].push_back(f);
    }
  }
  std::vector<char> in_face(nf, 0);
  std::vector<int> vertex_faces(mesh.num_vertices, 0);      // region faces at each vertex
  std::map<std::pair<uint32_t, uint32_t>, int> edge_count;  // region faces at each edge
  uint32_t num_vertices = 0;
  std::vector<uint32_t> queue = {seed_face};
  size_t head = 0;
  auto add = [&](uint32_t f) {
    in_face[f] = 1;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.triangles[3 * f + k];
      if (vertex_faces[v]++ == 0) ++num_vertices;
      ++edge_count[key(v, mesh.triangles[3 * f + (k + 1) % 3])];
    }
    for (int k = 0; k < 3; ++k) {
      for (uint32_t g :
           edge_faces[key(mesh.triangles[3 * f + k], mesh.triangles[3 * f + (k + 1) % 3])]) {
        if (!in_face[g]) queue.push_back(g);
      }
    }
  };
  add(seed_face);
  while (head < queue.size() && num_vertices < target) {
    const uint32_t f = queue[head++];
    if (in_face[f]) continue;
    int shared = 0, shared_at = -1;
    for (int k = 0; k < 3; ++k) {
      const auto e = key(mesh.triangles[3 * f + k], mesh.triangles[3 * f + (k + 1) % 3]);
      auto it = edge_count.find(e);
      const int c = it == edge_count.end() ? 0 : it->second;
      if (c >= 2) shared = 99;  // non-manifold: never
      if (c == 1) {
        ++shared;
        shared_at = k;
      }
    }
    bool ok = false;
    if (shared == 1) {  // the opposite vertex must be new
      const uint32_t c = mesh.triangles[3 * f + (shared_at + 2) % 3];
      ok = vertex_faces[c] == 0;
    } else if (shared == 2) {  // fills a notch: the common vertex becomes interior
      ok = true;
    }
    if (ok) add(f);
  }
  TriangleMesh out;
  std::vector<uint32_t> id(mesh.num_vertices, UINT32_MAX);
  for (uint32_t f = 0; f < nf; ++f) {
    if (!in_face[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.triangles[3 * f + k];
      if (id[v] == UINT32_MAX) {
        id[v] = out.num_vertices++;
        for (int c = 0; c < 3; ++c) out.positions.push_back(mesh.positions[3 * v + c]);
      }
      out.triangles.push_back(id[v]);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
void LinearPrecision() {
  std::printf("## Linear precision (Table 6.1)\n\n");
  std::printf(
      "Jittered planar grids (`laplacian::MakeJitteredPlane`, jitter 0.3, random "
      "diagonals, tilted plane), max over interior vertices of "
      "|Σ w_ij (x_j − x_i)| / Σ |w_ij| |x_j − x_i| (0 = linear precision). DD is fitted "
      "on the plane's own positions (ridge 1e-4 and 0).\n\n");
  std::printf(
      "| operator | 10×10 | 30×30 | has linear precision (thesis §2.3) |\n|---|---|---|---|\n");
  const TriangleMesh small = FromPlanar(ddc::laplacian::MakeJitteredPlane(10, 10, 0.3, 1));
  const TriangleMesh large = FromPlanar(ddc::laplacian::MakeJitteredPlane(30, 30, 0.3, 2));
  auto error = [](const TriangleMesh& m, const ddc::LaplacianOptions& o) {
    const auto op = OperatorOf(m, o);
    const auto topology = OrDie(ddc::processing::TopologyOf(m), "topology");
    return ddc::laplacian::LinearPrecisionError(
        op.L, topology, ddc::processing::ToMatrix(m.positions, m.num_vertices));
  };
  const char* expected[] = {"no", "no", "yes", "yes", "yes", "yes", "no", "no"};
  int i = 0;
  for (LaplacianKind kind : kKinds) {
    std::printf("| %s | %.3g | %.3g | %s |\n", KindLabel(kind).c_str(), error(small, Options(kind)),
                error(large, Options(kind)), expected[i++]);
  }
  for (LaplacianKind kind : {LaplacianKind::kDd, LaplacianKind::kDdAsymmetric}) {
    std::printf("| %s, ridge 0 | %.3g | %.3g | no |\n", KindLabel(kind).c_str(),
                error(small, Options(kind, 0.0)), error(large, Options(kind, 0.0)));
  }
  std::printf("\nThesis numbers: %s (the last column is the thesis's property table, §2.3).\n\n",
              kNoThesis);
}

// ---------------------------------------------------------------------------------------
void Definiteness() {
  std::printf("## Definiteness modulo constants (Table 6.2)\n\n");
  std::printf(
      "Is −(L + Lᵀ)/2, one row and column removed per component, positive definite "
      "(sparse Cholesky, `laplacian::IsDefiniteModuloConstants`)? DD fitted on each "
      "mesh's own positions (static) or, for samba, on all 175 frames.\n\n");
  struct Case {
    std::string name;
    TriangleMesh mesh;
    std::optional<Eigen::MatrixXd> frames;
  };
  std::vector<Case> cases;
  cases.push_back({"icosphere (642 v)", ddc::testing::GeodesicSphere(8, 1.0), {}});
  cases.push_back(
      {"jittered plane 20×20", FromPlanar(ddc::laplacian::MakeJitteredPlane(20, 20, 0.3, 3)), {}});
  cases.push_back({"tube (procedural)", ProceduralFrame(ddc::ProceduralKind::kTube, 24), {}});
  cases.push_back({"cloth (procedural)", ProceduralFrame(ddc::ProceduralKind::kCloth, 32), {}});
  if (auto samba = ReadSequence("samba")) {
    Eigen::MatrixXd all(samba->num_vertices, 3 * samba->num_frames);
    for (uint32_t f = 0; f < samba->num_frames; ++f) {
      for (uint32_t v = 0; v < samba->num_vertices; ++v) {
        for (int k = 0; k < 3; ++k) all(v, 3 * f + k) = samba->frame(f)[3 * v + k];
      }
    }
    cases.push_back({"samba frame 0", ddc::MeshFromFrame(*samba, 0), {}});
    cases.push_back({"samba, DD on all frames", ddc::MeshFromFrame(*samba, 0), all});
  } else {
    std::fprintf(stderr, "experiments: samba not found under %s, skipped\n",
                 sequences_root.c_str());
  }
  std::printf("| operator |");
  for (const Case& c : cases) std::printf(" %s |", c.name.c_str());
  std::printf(" thesis |\n|---|");
  for (size_t i = 0; i <= cases.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (LaplacianKind kind : kKinds) {
    std::printf("| %s |", KindLabel(kind).c_str());
    for (const Case& c : cases) {
      const bool dd = kind == LaplacianKind::kDd || kind == LaplacianKind::kDdAsymmetric;
      if (c.frames && !dd) {
        std::printf(" (as frame 0) |");
        continue;
      }
      const auto op = OperatorOf(c.mesh, Options(kind), c.frames ? &*c.frames : nullptr);
      const auto topology = OrDie(ddc::processing::TopologyOf(c.mesh), "topology");
      const bool definite = OrDie(ddc::laplacian::IsDefiniteModuloConstants(op.L, topology), "def");
      std::printf(" %s |", definite ? "yes" : "**no**");
    }
    std::printf(" %s |\n", kNoThesis);
  }
  std::printf("\n");
}

// ---------------------------------------------------------------------------------------
double Peaks(double x, double y) {
  return 3.0 * (1 - x) * (1 - x) * std::exp(-x * x - (y + 1) * (y + 1)) -
         10.0 * (x / 5 - x * x * x - std::pow(y, 5)) * std::exp(-x * x - y * y) -
         std::exp(-(x + 1) * (x + 1) - y * y) / 3.0;
}

// Exact mean curvature of the graph z = f(x, y) in this library's convention (H > 0 where the
// surface bends away from its upward normal, like a sphere seen from outside): minus the
// usual ((1 + f_y²) f_xx − 2 f_x f_y f_xy + (1 + f_x²) f_yy) / (2 (1 + f_x² + f_y²)^{3/2}).
// Derivatives by central differences (h = 1e-4 and 1e-3; errors ~1e-8).
double PeaksMeanCurvature(double x, double y) {
  const double h1 = 1e-4, h2 = 1e-3;
  const double fx = (Peaks(x + h1, y) - Peaks(x - h1, y)) / (2 * h1);
  const double fy = (Peaks(x, y + h1) - Peaks(x, y - h1)) / (2 * h1);
  const double f0 = Peaks(x, y);
  const double fxx = (Peaks(x + h2, y) - 2 * f0 + Peaks(x - h2, y)) / (h2 * h2);
  const double fyy = (Peaks(x, y + h2) - 2 * f0 + Peaks(x, y - h2)) / (h2 * h2);
  const double fxy = (Peaks(x + h2, y + h2) - Peaks(x + h2, y - h2) - Peaks(x - h2, y + h2) +
                      Peaks(x - h2, y - h2)) /
                     (4 * h2 * h2);
  const double w2 = 1 + fx * fx + fy * fy;
  return -((1 + fy * fy) * fxx - 2 * fx * fy * fxy + (1 + fx * fx) * fyy) / (2 * std::pow(w2, 1.5));
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

void CurvatureCorrelation() {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
  constexpr uint32_t kSamples = 10000;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::vector<std::pair<K::Point_2, uint32_t>> points;
  TriangleMesh mesh;
  mesh.num_vertices = kSamples;
  for (uint32_t i = 0; i < kSamples; ++i) {
    const double x = u(rng), y = u(rng);
    points.emplace_back(K::Point_2(x, y), i);
    mesh.positions.insert(mesh.positions.end(), {x, y, Peaks(x, y)});
  }
  const Delaunay dt(points.begin(), points.end());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    for (int k = 0; k < 3; ++k) mesh.triangles.push_back(f->vertex(k)->info());  // CCW
  }
  std::vector<uint32_t> inner;  // vertices at least 0.2 from the square's border
  std::vector<double> exact;
  for (uint32_t v = 0; v < kSamples; ++v) {
    const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1];
    if (std::abs(x) > 3.8 || std::abs(y) > 3.8) continue;
    inner.push_back(v);
    exact.push_back(PeaksMeanCurvature(x, y));
  }
  std::printf("## Mean curvature on the peaks function (Table 6.3)\n\n");
  std::printf(
      "z = 3(1−x)² e^(−x²−(y+1)²) − 10(x/5 − x³ − y⁵) e^(−x²−y²) − e^(−(x+1)²−y²)/3 "
      "sampled at %u uniform random points of [−4, 4]² (seed 6), Delaunay triangulation "
      "(CGAL, %zu triangles). H estimated per vertex by `EstimateMeanCurvature` "
      "(processing/README.md: δ normalized by the operator's row sum and the squared edge "
      "length, cotan-area exactly), compared with the exact mean curvature of the height "
      "field at the %zu vertices at least 0.2 from the border. DD fitted on the surface's "
      "own positions.\n\n",
      kSamples, mesh.num_triangles(), inner.size());
  std::printf(
      "| operator | Pearson r | RMS error of H | r of −δ·n (normal component) | thesis r |\n"
      "|---|---|---|---|---|\n");
  const Eigen::MatrixXd x = ddc::processing::ToMatrix(mesh.positions, mesh.num_vertices);
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(mesh.num_vertices, 3);
  for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
    const uint32_t a = mesh.triangles[t], b = mesh.triangles[t + 1], c = mesh.triangles[t + 2];
    const Eigen::Vector3d pa = x.row(a), pb = x.row(b), pc = x.row(c);
    const Eigen::RowVector3d n = (pb - pa).cross(pc - pa).transpose();
    normals.row(a) += n;
    normals.row(b) += n;
    normals.row(c) += n;
  }
  for (LaplacianKind kind : kKinds) {
    const auto h = OrDie(ddc::EstimateMeanCurvature(mesh, Options(kind)), "curvature");
    const Eigen::MatrixXd delta = OperatorOf(mesh, Options(kind)).L * x;
    std::vector<double> estimate, projected;
    double se = 0.0;
    for (size_t i = 0; i < inner.size(); ++i) {
      const uint32_t v = inner[i];
      estimate.push_back(h[v]);
      projected.push_back(-delta.row(v).dot(normals.row(v).normalized()));
      se += (h[v] - exact[i]) * (h[v] - exact[i]);
    }
    std::printf("| %s | %.4f | %.3g | %.4f | %s |\n", KindLabel(kind).c_str(),
                Pearson(estimate, exact), std::sqrt(se / inner.size()), Pearson(projected, exact),
                kNoThesis);
  }
  std::printf(
      "\nThe last measured column correlates the raw normal component of δ (no per-vertex "
      "normalization) with H: it shows how much of each operator's error is its "
      "tangential part and its scale.\n");
  std::printf("\n");
}

// ---------------------------------------------------------------------------------------
void Parameterization() {
  std::printf("## Parameterization angle distortion (Tables 6.4–6.6)\n\n");
  std::printf(
      "Barycentric mapping (`ParameterizeDisk`: boundary on the unit circle by arc "
      "length, interior rows of L). Angle distortion over all triangle corners, "
      "|α_3D − α_uv| in radians: sum / max / mean; flipped = triangles with planar "
      "signed area ≤ 0. Disk-shaped cut-outs grown face by face from a seed face "
      "(bench/experiments/experiments.cc, `DiskCutout`). DD fitted on the cut-out's "
      "positions.\n\n");
  struct Case {
    std::string name;
    TriangleMesh mesh;
  };
  std::vector<Case> cases;
  cases.push_back({"cloth (procedural, whole)", ProceduralFrame(ddc::ProceduralKind::kCloth, 32)});
  {
    TriangleMesh sphere = ProceduralFrame(ddc::ProceduralKind::kSphere, 16);
    cases.push_back({"lobed sphere cut-out (1000 v)", DiskCutout(sphere, 0, 1000)});
    TriangleMesh tube = ProceduralFrame(ddc::ProceduralKind::kTube, 32);
    cases.push_back({"tube cut-out (800 v)", DiskCutout(tube, 500, 800)});
  }
  for (const char* name : {"samba", "horse-gallop"}) {
    const std::optional<ddc::AnimatedMesh> seq = ReadSequence(name);
    if (!seq) {
      std::fprintf(stderr, "experiments: %s not found, skipped\n", name);
      continue;
    }
    const TriangleMesh frame = ddc::MeshFromFrame(*seq, 0);
    cases.push_back({std::string(name) + " frame 0 cut-out (2000 v)", DiskCutout(frame, 0, 2000)});
  }
  for (const Case& c : cases) {
    std::printf("**%s**: %u vertices, %zu triangles\n\n", c.name.c_str(), c.mesh.num_vertices,
                c.mesh.num_triangles());
    std::printf("| operator | sum | max | mean | flipped | thesis |\n|---|---|---|---|---|---|\n");
    for (LaplacianKind kind : kKinds) {
      const auto p = ddc::ParameterizeDisk(c.mesh, Options(kind));
      if (!p.ok()) {
        std::printf("| %s | %s | | | | |\n", KindLabel(kind).c_str(),
                    p.status().ToString().c_str());
        continue;
      }
      const auto& d = p.value().angle_distortion;
      std::printf("| %s | %.1f | %.3f | %.4f | %u | %s |\n", KindLabel(kind).c_str(), d.sum, d.max,
                  d.mean, p.value().flipped_triangles, kNoThesis);
    }
    std::printf("\n");
  }
}

// ---------------------------------------------------------------------------------------
void LsMeshesAndEditing() {
  std::printf(
      "## Least-squares meshes and editing: angle and area differences (Tables 6.13–6.16)\n\n");
  std::printf(
      "`CompareShapes` of the result against the original: mean |Δ angle| over corners "
      "(rad), mean |ΔA|/A over triangles, RMS vertex distance / bbox diagonal. "
      "Least-squares meshes: controls = 5 %% of the vertices by farthest-point sampling, "
      "weight 1 (relative to the operator scale), operator built on the original "
      "(DD fitted on its positions). Editing: the top 5 %% of the vertices (by y) moved "
      "by 10 %% of the bounding-box height in +y and the bottom 20 %% fixed, hard "
      "handles; the differences measure how much the edit distorts the surface.\n\n");
  struct Case {
    std::string name;
    TriangleMesh mesh;
  };
  std::vector<Case> cases;
  cases.push_back({"tube (procedural)", ProceduralFrame(ddc::ProceduralKind::kTube, 24)});
  cases.push_back({"lobed sphere (procedural)", ProceduralFrame(ddc::ProceduralKind::kSphere, 12)});
  if (auto read = ddc::ReadMeshFile(sequences_root + "/samba/mesh_0000.obj"); read.ok()) {
    cases.push_back({"samba frame 0", ddc::MeshFromFrame(read.value().animation, 0)});
  }
  for (const Case& c : cases) {
    const uint32_t n = c.mesh.num_vertices;
    const auto controls = OrDie(ddc::FarthestPointSamples(c.mesh, std::max(1u, n / 20)), "fps");
    std::vector<uint32_t> order(n);
    for (uint32_t v = 0; v < n; ++v) order[v] = v;
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
      return c.mesh.positions[3 * a + 1] < c.mesh.positions[3 * b + 1] ||
             (c.mesh.positions[3 * a + 1] == c.mesh.positions[3 * b + 1] && a < b);
    });
    const double height =
        c.mesh.positions[3 * order.back() + 1] - c.mesh.positions[3 * order[0] + 1];
    ddc::EditOptions edit;
    for (uint32_t i = 0; i < n / 5; ++i) edit.fixed.push_back(order[i]);
    for (uint32_t i = n - n / 20; i < n; ++i) {
      const uint32_t v = order[i];
      edit.handles.push_back(v);
      edit.handle_positions.insert(
          edit.handle_positions.end(),
          {c.mesh.positions[3 * v], c.mesh.positions[3 * v + 1] + 0.1 * height,
           c.mesh.positions[3 * v + 2]});
    }
    std::printf("**%s** (%u vertices, %zu controls, %zu handles, %zu fixed)\n\n", c.name.c_str(), n,
                controls.size(), edit.handles.size(), edit.fixed.size());
    std::printf(
        "| operator | LS mesh Δangle | LS ΔA/A | LS RMS | edit Δangle | edit ΔA/A | thesis |\n"
        "|---|---|---|---|---|---|---|\n");
    for (LaplacianKind kind : kKinds) {
      ddc::LsMeshOptions ls;
      ls.laplacian = Options(kind);
      ls.controls = controls;
      const auto lsm = ddc::LeastSquaresMesh(c.mesh, ls);
      edit.laplacian = Options(kind);
      const auto edited = ddc::EditMesh(c.mesh, edit);
      std::printf("| %s |", KindLabel(kind).c_str());
      if (lsm.ok()) {
        const auto d = OrDie(ddc::CompareShapes(c.mesh, lsm.value()), "compare");
        std::printf(" %.4f | %.4f | %.2e |", d.mean_angle_difference,
                    d.mean_relative_area_difference, d.rms_distance);
      } else {
        std::printf(" %s | | |", lsm.status().ToString().c_str());
      }
      if (edited.ok()) {
        const auto d = OrDie(ddc::CompareShapes(c.mesh, edited.value()), "compare");
        std::printf(" %.4f | %.4f |", d.mean_angle_difference, d.mean_relative_area_difference);
      } else {
        std::printf(" %s | |", edited.status().ToString().c_str());
      }
      std::printf(" %s |\n", kNoThesis);
    }
    std::printf("\n");
  }
}

// ---------------------------------------------------------------------------------------
void Conditioning() {
  std::printf("## Normal-matrix conditioning Δ on samba (Table 6.19)\n\n");
  const std::string dir = sequences_root + "/samba";
  auto seq = ddc::laplacian::bench::ReadSequence(dir, "samba");
  if (!seq) {
    std::printf("samba not found under %s: skipped.\n\n", sequences_root.c_str());
    return;
  }
  const uint32_t n = seq->num_vertices;
  TriangleMesh frame0;
  frame0.num_vertices = n;
  frame0.triangles = seq->triangles;
  frame0.positions = ddc::processing::FromMatrix(seq->frames[0]);
  const auto pca = ddc::laplacian::bench::TrajectoryPca(*seq, 55);
  const auto anchors = OrDie(ddc::FarthestPointSamples(frame0, n / 50), "anchors");
  std::printf(
      "N = LᵀL + s² Σ_a e_a e_aᵀ with %zu farthest-point anchors on samba, s = mean |L_ii| "
      "(1 for the unit-sum kinds) "
      "(V = %u, %zu frames). Δ = |x − x′| / |x| for N x′ = N x + e, |e| = 1e-6 |N x| "
      "(random x and e, 3 columns, `laplacian::NormalMatrixPerturbation`); the "
      "amplification Δ / 1e-6 is a lower bound on cond(N); cond(N) by Lanczos "
      "(`laplacian::EstimateCondition`). Geometric operators on frame 0; DD fitted on "
      "the trajectory PCA coefficients (r = 55, as the codec does) or on all frames' "
      "positions.\n\n",
      anchors.size(), n, seq->frames.size());
  std::printf(
      "| operator | Δ | amplification | cond(N) (Lanczos) | thesis Δ |\n|---|---|---|---|---|\n");
  struct Row {
    std::string name;
    ddc::LaplacianOptions options;
    const Eigen::MatrixXd* data;
  };
  Eigen::MatrixXd all(n, 3 * seq->frames.size());
  for (size_t f = 0; f < seq->frames.size(); ++f) all.middleCols(3 * f, 3) = seq->frames[f];
  std::vector<Row> rows;
  for (LaplacianKind kind :
       {LaplacianKind::kKirchhoff, LaplacianKind::kTutte, LaplacianKind::kCotan,
        LaplacianKind::kCotanArea, LaplacianKind::kSymCotan, LaplacianKind::kMeanValue}) {
    rows.push_back({KindLabel(kind), Options(kind), nullptr});
  }
  for (double ridge : {0.0, 1e-4}) {
    const std::string r = ridge == 0.0 ? "ridge 0 (thesis DD)" : "ridge 1e-4";
    rows.push_back({"dd, PCA r=55, " + r, Options(LaplacianKind::kDd, ridge), &pca.coefficients});
    rows.push_back({"dd-asym, PCA r=55, " + r, Options(LaplacianKind::kDdAsymmetric, ridge),
                    &pca.coefficients});
  }
  rows.push_back({"dd, all frames, ridge 1e-4", Options(LaplacianKind::kDd), &all});
  for (const Row& row : rows) {
    const auto op = OperatorOf(frame0, row.options, row.data);
    const SpMat N = OrDie(ddc::laplacian::NormalMatrix(op.L, anchors, op.scale), "normal matrix");
    const auto p = ddc::laplacian::NormalMatrixPerturbation(N, 1e-6, 19, 3);
    const auto cond = ddc::laplacian::EstimateCondition(N);
    std::printf("| %s |", row.name.c_str());
    if (p.ok()) {
      std::printf(" %.3g | %.3g |", p.value().delta, p.value().amplification);
    } else {
      std::printf(" %s | |", p.status().ToString().c_str());
    }
    if (cond.ok()) {
      std::printf(" %.3g |", cond.value().condition);
    } else {
      std::printf(" %s |", cond.status().ToString().c_str());
    }
    std::printf(" %s |\n", kNoThesis);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("DDC_SEQUENCES");
  sequences_root = env != nullptr ? env : "/tmp/ddc-data";
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--sequences") sequences_root = argv[i + 1];
  }
  const auto start = std::chrono::steady_clock::now();
  auto section = [&](const char* name, void (*run)()) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    std::fflush(stdout);
    std::fprintf(stderr, "experiments: %s done in %.1f s\n", name,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  section("linear precision", LinearPrecision);
  section("definiteness", Definiteness);
  section("curvature", CurvatureCorrelation);
  section("parameterization", Parameterization);
  section("ls meshes and editing", LsMeshesAndEditing);
  section("conditioning", Conditioning);
  std::fprintf(stderr, "experiments: total %.1f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
