// SPDX-License-Identifier: Apache-2.0
#include "laplacian/dd_fit.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "laplacian/operators.h"
#include "laplacian/properties.h"
#include "tests/laplacian/test_meshes.h"
#include "tests/support/test_paths.h"

namespace ddc::laplacian {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using testing::TestMesh;

MeshTopology Topology(const TestMesh& mesh) {
  Result<MeshTopology> topo = MeshTopology::Build(mesh.num_vertices, mesh.triangles);
  EXPECT_TRUE(topo.ok()) << topo.status().ToString();
  return std::move(topo).value();
}

DdFitOptions Exact() {
  DdFitOptions options;
  options.ridge = 0.0;
  return options;
}

DdFit FitOrDie(const MeshTopology& topo, const Eigen::MatrixXd& data, const DdFitOptions& options) {
  Result<DdFit> fit = FitSymmetricDd(topo, data, options);
  EXPECT_TRUE(fit.ok()) << fit.status().ToString();
  return std::move(fit).value();
}

// The constrained optimality condition, computed independently of the fit's own
// formulation: the gradient of f(w) = sum_i |sum_j w_ij c_j - c_i|^2 + rho s |w - w0|^2
// (raw data, c_j form) must lie in range(G^T), the span of the unit-sum constraints'
// normals. Returns |P grad| / |grad| with P the projection onto null(G).
double ProjectedGradientRatio(const MeshTopology& topo, const Eigen::MatrixXd& c,
                              const std::vector<double>& w, double rho_times_s) {
  const uint32_t E = topo.num_edges(), V = topo.num_vertices();
  // Residual per vertex r_i = sum_j w_ij c_j - c_i; df/dw_e = 2 (r_i . c_j + r_j . c_i).
  Eigen::MatrixXd r = -c;
  for (uint32_t e = 0; e < E; ++e) {
    const auto [i, j] = topo.edge(e);
    r.row(i) += w[e] * c.row(j);
    r.row(j) += w[e] * c.row(i);
  }
  Eigen::VectorXd grad(E);
  for (uint32_t e = 0; e < E; ++e) {
    const auto [i, j] = topo.edge(e);
    const double w0 = 0.5 * (1.0 / topo.degree(i) + 1.0 / topo.degree(j));
    grad[e] =
        2.0 * (r.row(i).dot(c.row(j)) + r.row(j).dot(c.row(i))) + 2.0 * rho_times_s * (w[e] - w0);
  }
  // mu = argmin |grad - G^T mu|: (G G^T) mu = G grad, G G^T the signless Laplacian.
  std::vector<Eigen::Triplet<double>> t;
  for (uint32_t e = 0; e < E; ++e) {
    t.emplace_back(topo.edge(e)[0], e, 1.0);
    t.emplace_back(topo.edge(e)[1], e, 1.0);
  }
  SpMat G(V, E);
  G.setFromTriplets(t.begin(), t.end());
  const SpMat GGt = G * SpMat(G.transpose());
  Eigen::SimplicialLDLT<SpMat> ldlt(GGt);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd mu = ldlt.solve(G * grad);
  const Eigen::VectorXd projected = grad - G.transpose() * mu;
  return projected.norm() / grad.norm();
}

double UnitSumOperatorResidual(LaplacianKind kind, const MeshTopology& topo,
                               const Eigen::MatrixXd& positions, const Eigen::MatrixXd& data) {
  const SpMat L = BuildLaplacian(kind, topo, positions).value();
  return DdDataResidual(L, data);
}

struct Case {
  std::string name;
  TestMesh mesh;
  Eigen::MatrixXd data;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  TestMesh sphere = testing::Icosphere(2);
  testing::Jitter(&sphere, 0.02, 31);
  cases.push_back({"sphere-frames", sphere, testing::DeformedFrames(sphere, 4)});
  TestMesh tube = testing::Tube(8, 12, 0.5, 2.0);
  testing::Jitter(&tube, 0.03, 32);
  cases.push_back({"tube-frames", tube, testing::DeformedFrames(tube, 3)});
  // A bumpy height field: positions only (k = 3), with a boundary.
  const PlanarMesh plane = MakeJitteredPlane(11, 9, 0.3, 33);
  TestMesh bumpy{plane.num_vertices, plane.triangles, plane.positions};
  for (Eigen::Index i = 0; i < bumpy.positions.rows(); ++i) {
    bumpy.positions(i, 2) +=
        0.4 * std::sin(0.9 * bumpy.positions(i, 0)) * std::cos(0.7 * bumpy.positions(i, 1));
  }
  cases.push_back({"bumpy-positions", bumpy, bumpy.positions});
  return cases;
}

TEST(DdFitTest, SatisfiesUnitSumsAndOptimalityExactly) {
  for (const Case& c : Cases()) {
    const MeshTopology topo = Topology(c.mesh);
    for (double ridge : {0.0, 1e-4}) {
      DdFitOptions options = Exact();
      options.ridge = ridge;
      options.auto_ridge = false;
      const DdFit fit = FitOrDie(topo, c.data, options);
      EXPECT_FALSE(fit.ridge_raised);
      EXPECT_LE(fit.max_unit_sum_error, 1e-10) << c.name;
      EXPECT_LE(UnitSumDeviation(fit.laplacian), 1e-10) << c.name;
      EXPECT_EQ(SymmetryError(fit.laplacian), 0.0);
      EXPECT_LT(ConstantNullSpaceError(fit.laplacian), 1e-12);
      EXPECT_LE(ProjectedGradientRatio(topo, c.data, fit.edge_weights, ridge * fit.scale), 1e-8)
          << c.name << " ridge " << ridge;
    }
  }
}

TEST(DdFitTest, ResidualIsNoLargerThanAnyOtherUnitSumOperator) {
  for (const Case& c : Cases()) {
    const MeshTopology topo = Topology(c.mesh);
    const DdFit fit = FitOrDie(topo, c.data, Exact());
    const Eigen::MatrixXd frame0 = c.data.leftCols(3);
    for (LaplacianKind kind :
         {LaplacianKind::kTutte, LaplacianKind::kCotan, LaplacianKind::kMeanValue}) {
      EXPECT_LE(fit.residual, UnitSumOperatorResidual(kind, topo, frame0, c.data))
          << c.name << " vs " << LaplacianKindName(kind);
    }
    // The asymmetric fit optimizes over a superset: its residual is smaller still.
    const DdAsymmetricFit asym = FitAsymmetricDd(topo, c.data, Exact()).value();
    EXPECT_LE(asym.residual, fit.residual * (1.0 + 1e-12)) << c.name;
  }
}

TEST(DdFitTest, SchurCgMatchesDirectSparseLuAndADenseKktSolve) {
  TestMesh sphere = testing::Icosphere(1);
  testing::Jitter(&sphere, 0.03, 41);
  const MeshTopology topo = Topology(sphere);
  const Eigen::MatrixXd data = testing::DeformedFrames(sphere, 3);
  DdFitOptions options = Exact();
  options.auto_ridge = false;
  const DdFit cg = FitOrDie(topo, data, options);
  options.method = DdKktMethod::kSparseLu;
  const DdFit lu = FitOrDie(topo, data, options);

  // Dense KKT in the c_j form, from the definition.
  const int E = static_cast<int>(topo.num_edges()), V = static_cast<int>(topo.num_vertices());
  const int k = static_cast<int>(data.cols());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(V * k, E);
  for (int e = 0; e < E; ++e) {
    const auto [i, j] = topo.edge(e);
    A.block(i * k, e, k, 1) = data.row(j).transpose();
    A.block(j * k, e, k, 1) = data.row(i).transpose();
  }
  Eigen::VectorXd b(V * k);
  for (int i = 0; i < V; ++i) b.segment(i * k, k) = data.row(i).transpose();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(E + V, E + V);
  K.topLeftCorner(E, E) = A.transpose() * A;
  for (int e = 0; e < E; ++e) {
    for (int m = 0; m < 2; ++m) {
      K(E + topo.edge(e)[m], e) = 1.0;
      K(e, E + topo.edge(e)[m]) = 1.0;
    }
  }
  Eigen::VectorXd rhs(E + V);
  rhs.head(E) = A.transpose() * b;
  rhs.tail(V).setOnes();
  const Eigen::VectorXd dense = K.fullPivLu().solve(rhs).head(E);
  for (int e = 0; e < E; ++e) {
    EXPECT_NEAR(cg.edge_weights[e], dense[e], 1e-8);
    EXPECT_NEAR(lu.edge_weights[e], dense[e], 1e-8);
  }
  EXPECT_GT(cg.iterations, 0);
}

// The default method (kAuto at a positive ridge: projected CG, which never factors the E x E
// Hessian) and the augmented-Lagrangian factorization solve the same strictly convex problem.
TEST(DdFitTest, ProjectedCgMatchesTheFactoredSchurMethodAtAPositiveRidge) {
  for (const Case& c : Cases()) {
    const MeshTopology topo = Topology(c.mesh);
    for (double ridge : {1e-6, kRecommendedDdRidge, 1e-2}) {
      DdFitOptions options;
      options.ridge = ridge;
      options.auto_ridge = false;
      options.method = DdKktMethod::kProjectedCg;
      const DdFit cg = FitOrDie(topo, c.data, options);
      options.method = DdKktMethod::kSchurCg;
      const DdFit schur = FitOrDie(topo, c.data, options);
      options.method = DdKktMethod::kAuto;
      const DdFit automatic = FitOrDie(topo, c.data, options);
      EXPECT_GT(cg.iterations, 0) << c.name;
      EXPECT_EQ(cg.rcond, 0.0);  // nothing factored but the mesh-sized projector
      EXPECT_GT(schur.rcond, 0.0);
      EXPECT_LE(cg.max_unit_sum_error, 1e-13) << c.name;
      EXPECT_EQ(automatic.edge_weights, cg.edge_weights) << c.name;
      double worst = 0.0;
      for (uint32_t e = 0; e < topo.num_edges(); ++e) {
        worst = std::max(worst, std::abs(cg.edge_weights[e] - schur.edge_weights[e]));
      }
      EXPECT_LE(worst, 1e-8) << c.name << " ridge " << ridge;
      EXPECT_LE(ProjectedGradientRatio(topo, c.data, cg.edge_weights, ridge * cg.scale), 1e-7)
          << c.name << " ridge " << ridge;
    }
  }
}

TEST(DdFitTest, AutoFallsBackToTheFactoredMethodWhenProjectedCgStalls) {
  const Case c = Cases().front();
  const MeshTopology topo = Topology(c.mesh);
  DdFitOptions options;
  options.auto_ridge = false;
  options.max_projected_cg_iterations = 1;
  options.method = DdKktMethod::kProjectedCg;
  const Result<DdFit> stalled = FitSymmetricDd(topo, c.data, options);
  EXPECT_EQ(stalled.status().code(), StatusCode::kNumericalFailure);
  EXPECT_NE(stalled.status().message().find("did not converge"), std::string::npos);
  options.method = DdKktMethod::kAuto;
  const DdFit fallback = FitOrDie(topo, c.data, options);
  options.method = DdKktMethod::kSchurCg;
  const DdFit schur = FitOrDie(topo, c.data, options);
  EXPECT_EQ(fallback.edge_weights, schur.edge_weights);
  EXPECT_GT(fallback.rcond, 0.0);
}

TEST(DdFitTest, ProjectedCgNeedsAPositiveRidge) {
  const Case c = Cases().front();
  const MeshTopology topo = Topology(c.mesh);
  DdFitOptions options = Exact();
  options.auto_ridge = false;
  options.method = DdKktMethod::kProjectedCg;
  EXPECT_EQ(FitSymmetricDd(topo, c.data, options).status().code(), StatusCode::kInvalidArgument);
  // kAuto takes the factored method for the thesis's unregularized fit.
  options.method = DdKktMethod::kAuto;
  EXPECT_GT(FitOrDie(topo, c.data, options).rcond, 0.0);
}

TEST(DdFitTest, RaisesTheRidgeOnRankDeficientDataAndReportsIt) {
  TestMesh sphere = testing::Icosphere(2);
  testing::Jitter(&sphere, 0.02, 51);
  const MeshTopology topo = Topology(sphere);
  // One scalar per vertex: V equations for E - V ~ 2V free weights.
  const Eigen::MatrixXd data = sphere.positions.col(2);
  DdFitOptions options = Exact();
  const DdFit fit = FitOrDie(topo, data, options);
  EXPECT_TRUE(fit.ridge_raised);
  EXPECT_GE(fit.ridge_used, kAutoRidgeStart);
  EXPECT_LE(fit.ridge_used, 1e-6);
  EXPECT_LE(fit.max_unit_sum_error, 1e-10);
  options.auto_ridge = false;
  EXPECT_EQ(FitSymmetricDd(topo, data, options).status().code(), StatusCode::kNumericalFailure);
  // Constant data: every feasible w fits perfectly; the ridge picks P(w0).
  const DdFit constant =
      FitOrDie(topo, Eigen::MatrixXd::Constant(sphere.num_vertices, 2, 3.0), Exact());
  EXPECT_TRUE(constant.ridge_raised);
  EXPECT_LE(constant.max_unit_sum_error, 1e-10);
}

TEST(DdFitTest, LargeRidgeTendsToTutteWeights) {
  // A 6-regular torus: Tutte weights 1/6 already have unit sums and are symmetric.
  const int n = 8, m = 10;
  TestMesh torus;
  torus.num_vertices = n * m;
  torus.positions.resize(n * m, 3);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      torus.positions.row(i * m + j) << (2 + 0.7 * std::cos(b)) * std::cos(a),
          (2 + 0.7 * std::cos(b)) * std::sin(a), 0.7 * std::sin(b);
      const uint32_t p = i * m + j, q = ((i + 1) % n) * m + j, r = ((i + 1) % n) * m + (j + 1) % m,
                     s = i * m + (j + 1) % m;
      torus.triangles.insert(torus.triangles.end(), {p, q, r, p, r, s});
    }
  }
  const MeshTopology topo = Topology(torus);
  DdFitOptions options = Exact();
  options.ridge = 1e8;
  const DdFit fit = FitOrDie(topo, testing::DeformedFrames(torus, 2), options);
  for (double w : fit.edge_weights) EXPECT_NEAR(w, 1.0 / 6.0, 1e-6);
}

TEST(DdFitTest, LambdaPullsTowardTheReferenceOperator) {
  TestMesh sphere = testing::Icosphere(2);
  testing::Jitter(&sphere, 0.03, 61);
  const MeshTopology topo = Topology(sphere);
  const Eigen::MatrixXd data = testing::DeformedFrames(sphere, 3);
  const SpMat mv = BuildLaplacian(LaplacianKind::kMeanValue, topo, sphere.positions).value();
  double previous_residual = 0.0, previous_distance = 1e300;
  for (double lambda : {0.0, 1e-5, 1e-3, 1e-1}) {
    DdFitOptions options = Exact();
    options.lambda = lambda;
    options.reference = &mv;
    const DdFit fit = FitOrDie(topo, data, options);
    double distance = 0.0;
    for (uint32_t e = 0; e < topo.num_edges(); ++e) {
      const auto [i, j] = topo.edge(e);
      distance += std::pow(fit.edge_weights[e] - 0.5 * (mv.coeff(i, j) + mv.coeff(j, i)), 2);
    }
    EXPECT_GE(fit.residual, previous_residual * (1.0 - 1e-9)) << lambda;
    EXPECT_LE(distance, previous_distance * (1.0 + 1e-9)) << lambda;
    previous_residual = fit.residual;
    previous_distance = distance;
  }
}

TEST(DdFitTest, AsymmetricFitSatisfiesPerVertexOptimality) {
  TestMesh sphere = testing::Icosphere(2);
  testing::Jitter(&sphere, 0.02, 71);
  const MeshTopology topo = Topology(sphere);
  const Eigen::MatrixXd data = testing::DeformedFrames(sphere, 4);
  const DdAsymmetricFit fit = FitAsymmetricDd(topo, data, Exact()).value();
  EXPECT_LE(fit.max_unit_sum_error, 1e-14);
  EXPECT_LE(UnitSumDeviation(fit.laplacian), 1e-14);
  EXPECT_LT(ConstantNullSpaceError(fit.laplacian), 1e-12);
  EXPECT_EQ(fit.rank_deficient_vertices, 0u);
  // Per vertex: the gradient of |sum_j w_j c_j - c_i|^2 is constant across the ring.
  const auto& off = topo.ring_offsets();
  for (uint32_t v = 0; v < topo.num_vertices(); ++v) {
    Eigen::RowVectorXd r = -data.row(v);
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) {
      r += fit.slot_weights[s] * data.row(topo.ring_neighbors()[s]);
    }
    Eigen::VectorXd g(topo.degree(v));
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) {
      g[s - off[v]] = r.dot(data.row(topo.ring_neighbors()[s]));
    }
    const double scale = r.norm() * data.rowwise().norm().maxCoeff();
    EXPECT_LE((g.array() - g.mean()).abs().maxCoeff(), 1e-8 * scale + 1e-14) << v;
  }
  // k = 1: rank deficient everywhere; the minimal-norm solution is still feasible.
  const DdAsymmetricFit thin = FitAsymmetricDd(topo, data.col(0), Exact()).value();
  EXPECT_GT(thin.rank_deficient_vertices, 0u);
  EXPECT_LE(thin.max_unit_sum_error, 1e-14);
}

TEST(DdFitTest, RejectsBadArguments) {
  const TestMesh sphere = testing::Icosphere(1);
  const MeshTopology topo = Topology(sphere);
  EXPECT_EQ(FitSymmetricDd(topo, sphere.positions.topRows(5)).status().code(),
            StatusCode::kInvalidArgument);
  Eigen::MatrixXd bad = sphere.positions;
  bad(0, 0) = std::nan("");
  EXPECT_EQ(FitSymmetricDd(topo, bad).status().code(), StatusCode::kInvalidArgument);
  DdFitOptions options;
  options.ridge = -1.0;
  EXPECT_EQ(FitSymmetricDd(topo, sphere.positions, options).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(FitAsymmetricDd(topo, bad).status().code(), StatusCode::kInvalidArgument);
}

TEST(DdFitTest, HandlesIsolatedVerticesAndLoneTriangles) {
  Eigen::MatrixXd x(8, 3);
  x << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.3, 5, 5, 5, 6, 5, 5, 5, 6, 5, 9, 9, 9;
  const MeshTopology topo = Topology(TestMesh{8, {0, 1, 2, 1, 3, 2, 4, 5, 6}, x});
  const DdFit fit = FitOrDie(topo, x, DdFitOptions());
  EXPECT_LE(fit.max_unit_sum_error, 1e-10);
  for (Eigen::Index j = 0; j < 8; ++j) EXPECT_EQ(fit.laplacian.coeff(7, j), 0.0);
  // A lone triangle's unit sums force w = 1/2 on each of its edges.
  EXPECT_NEAR(fit.laplacian.coeff(4, 5), 0.5, 1e-12);
  const DdAsymmetricFit asym = FitAsymmetricDd(topo, x).value();
  EXPECT_LE(asym.max_unit_sum_error, 1e-14);
}

// Thesis Table 6.1: at a vertex that is not the barycentre of its ring, on a flat part of a
// perturbed cube, the operators with linear precision leave (almost) nothing, the DD
// Laplacian fitted to the cube leaves little, Tutte more, and Kirchhoff (unnormalized)
// the most.
TEST(DdFitTest, OrdersDeltaMagnitudesAsThesisTable61) {
  const TestMesh cube = testing::PerturbedCube(6, 0.3, 81);
  const MeshTopology topo = Topology(cube);
  const Eigen::MatrixXd& x = cube.positions;
  // The face-interior vertex farthest from its ring's barycentre.
  uint32_t probe = 0;
  double worst = -1.0;
  for (uint32_t v = 0; v < topo.num_vertices(); ++v) {
    int on_faces = 0;
    for (int k = 0; k < 3; ++k) on_faces += std::abs(std::abs(x(v, k)) - 1.0) < 1e-12;
    if (on_faces != 1) continue;
    bool ring_flat = true;
    Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
    for (uint32_t s = topo.ring_offsets()[v]; s < topo.ring_offsets()[v + 1]; ++s) {
      const uint32_t j = topo.ring_neighbors()[s];
      centroid += x.row(j) / topo.degree(v);
      for (int k = 0; k < 3; ++k) {
        if (std::abs(std::abs(x(v, k)) - 1.0) < 1e-12)
          ring_flat &= std::abs(x(j, k) - x(v, k)) < 1e-12;
      }
    }
    const double off_centre = (centroid - x.row(v)).norm();
    if (ring_flat && off_centre > worst) {
      worst = off_centre;
      probe = v;
    }
  }
  ASSERT_GT(worst, 0.0);
  auto delta = [&](const SpMat& L) { return (L.row(probe) * x).norm(); };
  const double mv = delta(BuildLaplacian(LaplacianKind::kMeanValue, topo, x).value());
  const double cot = delta(BuildLaplacian(LaplacianKind::kCotan, topo, x).value());
  const double tutte = delta(BuildLaplacian(LaplacianKind::kTutte, topo, x).value());
  const double kirchhoff = delta(BuildLaplacian(LaplacianKind::kKirchhoff, topo, x).value());
  RecordProperty("probe", static_cast<int>(probe));
  RecordProperty("mv", std::to_string(mv));
  RecordProperty("cotan", std::to_string(cot));
  RecordProperty("tutte", std::to_string(tutte));
  RecordProperty("kirchhoff", std::to_string(kirchhoff));
  EXPECT_LT(tutte, kirchhoff);
  // The thesis's DD (ridge 0, raised automatically if the flat faces make the fit rank
  // deficient) and the default ridge.
  for (const double ridge : {0.0, kRecommendedDdRidge}) {
    DdFitOptions options;
    options.ridge = ridge;
    const DdFit fit = FitOrDie(topo, x, options);
    const double dd = delta(fit.laplacian);
    RecordProperty(ridge == 0.0 ? "dd" : "dd_ridge", std::to_string(dd));
    EXPECT_LT(mv, 1e-3 * dd) << ridge;
    EXPECT_LT(cot, 1e-3 * dd) << ridge;
    EXPECT_LT(dd, 0.3 * tutte) << ridge;
  }
}

TEST(DdFitTest, FitsASambaFrameBetterThanEveryUnitSumOperator) {
  const auto dir = ddc::testing::UnpackedSequenceDir("samba");
  if (!dir) GTEST_SKIP() << ddc::testing::MissingSequenceMessage("samba");
  const auto mesh = testing::ReadObj(*dir + "/mesh_0000.obj");
  ASSERT_TRUE(mesh.has_value());
  ASSERT_EQ(mesh->num_vertices, 9971u);
  const MeshTopology topo = Topology(*mesh);
  const DdFit fit = FitOrDie(topo, mesh->positions, Exact());
  EXPECT_LE(fit.max_unit_sum_error, 1e-10);
  for (LaplacianKind kind :
       {LaplacianKind::kTutte, LaplacianKind::kCotan, LaplacianKind::kMeanValue}) {
    EXPECT_LE(fit.residual, UnitSumOperatorResidual(kind, topo, mesh->positions, mesh->positions))
        << LaplacianKindName(kind);
  }
  EXPECT_LE(
      ProjectedGradientRatio(topo, mesh->positions, fit.edge_weights, fit.ridge_used * fit.scale),
      1e-8);
}

}  // namespace
}  // namespace ddc::laplacian
