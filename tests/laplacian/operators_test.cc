// SPDX-License-Identifier: Apache-2.0
#include "laplacian/operators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "laplacian/properties.h"
#include "tests/laplacian/test_meshes.h"

namespace ddc::laplacian {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using testing::TestMesh;

constexpr LaplacianKind kGeometricKinds[] = {LaplacianKind::kKirchhoff, LaplacianKind::kTutte,
                                             LaplacianKind::kCotan,     LaplacianKind::kCotanArea,
                                             LaplacianKind::kSymCotan,  LaplacianKind::kMeanValue};

MeshTopology Topology(const TestMesh& mesh) {
  Result<MeshTopology> topo = MeshTopology::Build(mesh.num_vertices, mesh.triangles);
  EXPECT_TRUE(topo.ok()) << topo.status().ToString();
  return std::move(topo).value();
}

SpMat Build(LaplacianKind kind, const MeshTopology& topo, const Eigen::MatrixXd& x,
            OperatorStats* stats = nullptr) {
  Result<SpMat> L = BuildLaplacian(kind, topo, x, stats);
  EXPECT_TRUE(L.ok()) << LaplacianKindName(kind) << ": " << L.status().ToString();
  return L.ok() ? std::move(L).value() : SpMat();
}

bool AllFinite(const SpMat& L) {
  for (Eigen::Index k = 0; k < L.nonZeros(); ++k) {
    if (!std::isfinite(L.valuePtr()[k])) return false;
  }
  return true;
}

// An irregular closed mesh, an open one and a flat one: each operator on each.
std::vector<TestMesh> Meshes() {
  TestMesh sphere = testing::Icosphere(2);
  testing::Jitter(&sphere, 0.03, 11);
  TestMesh tube = testing::Tube(6, 9, 0.7, 2.0);
  testing::Jitter(&tube, 0.05, 12);
  const PlanarMesh plane = MakeJitteredPlane(7, 6, 0.3, 13);
  TestMesh flat{plane.num_vertices, plane.triangles, plane.positions};
  return {sphere, tube, flat};
}

class OperatorKindTest : public ::testing::TestWithParam<LaplacianKind> {};

TEST_P(OperatorKindTest, KeepsConstantsInTheNullSpace) {
  for (const TestMesh& mesh : Meshes()) {
    const MeshTopology topo = Topology(mesh);
    const SpMat L = Build(GetParam(), topo, mesh.positions);
    ASSERT_EQ(L.rows(), mesh.num_vertices);
    EXPECT_LT((L * Eigen::VectorXd::Ones(L.cols())).norm(), 1e-12);
    EXPECT_TRUE(AllFinite(L));
  }
}

TEST_P(OperatorKindTest, IsSymmetricExactlyWhereClaimed) {
  for (const TestMesh& mesh : Meshes()) {
    const MeshTopology topo = Topology(mesh);
    const SpMat L = Build(GetParam(), topo, mesh.positions);
    if (IsSymmetricLaplacian(GetParam())) {
      EXPECT_EQ(SymmetryError(L), 0.0);
    } else {
      EXPECT_GT(SymmetryError(L), 1e-6) << "irregular meshes make these operators asymmetric";
    }
  }
}

TEST_P(OperatorKindTest, HasUnitSumsExactlyWhereClaimed) {
  for (const TestMesh& mesh : Meshes()) {
    const MeshTopology topo = Topology(mesh);
    const SpMat L = Build(GetParam(), topo, mesh.positions);
    if (HasUnitSums(GetParam())) {
      EXPECT_LT(UnitSumDeviation(L), 1e-14);
    } else {
      EXPECT_GT(UnitSumDeviation(L), 1e-3);
    }
  }
}

TEST_P(OperatorKindTest, StaysFiniteOnDegenerateGeometry) {
  // 0-1-2 a proper triangle; 1-2-3 has zero area (3 on segment 1-2's line); 2-4-5 has two
  // coincident corners (4 == 5); 6-7-8 a lone triangle (valence 2 everywhere); 9 isolated.
  Eigen::MatrixXd x(10, 3);
  x << 0, 0, 0,  //
      1, 0, 0,   //
      0, 1, 0,   //
      2, -1, 0,  //
      0, 2, 0,   //
      0, 2, 0,   //
      5, 5, 5,   //
      6, 5, 5,   //
      5, 6, 5,   //
      9, 9, 9;
  const std::vector<uint32_t> tris = {0, 1, 2, 1, 3, 2, 2, 4, 5, 6, 7, 8};
  const MeshTopology topo = Topology(TestMesh{10, tris, x});
  OperatorStats stats;
  const SpMat L = Build(GetParam(), topo, x, &stats);
  EXPECT_TRUE(AllFinite(L));
  EXPECT_LT((L * Eigen::VectorXd::Ones(10)).norm(), 1e-9 * (1.0 + L.norm()));
  for (Eigen::Index j = 0; j < 10; ++j) EXPECT_EQ(L.coeff(9, j), 0.0) << "isolated row";
  if (GetParam() != LaplacianKind::kKirchhoff && GetParam() != LaplacianKind::kTutte) {
    EXPECT_GT(stats.clamped_angles, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(AllGeometricKinds, OperatorKindTest, ::testing::ValuesIn(kGeometricKinds),
                         [](const ::testing::TestParamInfo<LaplacianKind>& param_info) {
                           std::string name = LaplacianKindName(param_info.param);
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(OperatorsTest, LinearPrecisionHoldsForMeanValueAndCotangentsOnly) {
  const PlanarMesh plane = MakeJitteredPlane(12, 10, 0.35, 21);
  const MeshTopology topo =
      Topology(TestMesh{plane.num_vertices, plane.triangles, plane.positions});
  for (LaplacianKind kind : {LaplacianKind::kMeanValue, LaplacianKind::kCotan,
                             LaplacianKind::kCotanArea, LaplacianKind::kSymCotan}) {
    const SpMat L = Build(kind, topo, plane.positions);
    EXPECT_LE(LinearPrecisionError(L, topo, plane.positions), 1e-12) << LaplacianKindName(kind);
  }
  for (LaplacianKind kind : {LaplacianKind::kTutte, LaplacianKind::kKirchhoff}) {
    const SpMat L = Build(kind, topo, plane.positions);
    EXPECT_GT(LinearPrecisionError(L, topo, plane.positions), 1e-2) << LaplacianKindName(kind);
  }
}

TEST(OperatorsTest, MeanValueWeightsArePositiveAndCotangentCanBeNegative) {
  const PlanarMesh plane = MakeJitteredPlane(12, 10, 0.45, 22);  // many obtuse triangles
  const MeshTopology topo =
      Topology(TestMesh{plane.num_vertices, plane.triangles, plane.positions});
  const SpMat mv = Build(LaplacianKind::kMeanValue, topo, plane.positions);
  const SpMat cot = Build(LaplacianKind::kSymCotan, topo, plane.positions);
  const std::vector<double> w_mv = SlotWeights(topo, mv).value();
  const std::vector<double> w_cot = SlotWeights(topo, cot).value();
  for (double w : w_mv) EXPECT_GT(w, 0.0);
  EXPECT_LT(*std::min_element(w_cot.begin(), w_cot.end()), 0.0);
}

TEST(OperatorsTest, KnownWeightsOnARightTriangleFan) {
  // A unit square split along its diagonal: the cotangent across the diagonal is
  // cot(90) + cot(90) = 0, across each side cot(45) = 1.
  Eigen::MatrixXd x(4, 3);
  x << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  const MeshTopology topo = Topology(TestMesh{4, {0, 1, 2, 0, 2, 3}, x});
  const SpMat L = Build(LaplacianKind::kSymCotan, topo, x);
  EXPECT_NEAR(L.coeff(0, 2), 0.0, 1e-15);
  EXPECT_NEAR(L.coeff(0, 1), 0.5, 1e-15);
  EXPECT_NEAR(L.coeff(1, 2), 0.5, 1e-15);
  EXPECT_NEAR(L.coeff(0, 0), -1.0, 1e-15);
  // Mean value at vertex 1 (angle 45 between sides to 0 and 2, |x0-x1| = 1, |x2-x1| = 1):
  // equal weights 1/2 each.
  const SpMat mv = Build(LaplacianKind::kMeanValue, topo, x);
  EXPECT_NEAR(mv.coeff(1, 0), 0.5, 1e-15);
  EXPECT_NEAR(mv.coeff(1, 2), 0.5, 1e-15);
  // Tutte at vertex 0 (degree 3).
  const SpMat tutte = BuildCombinatorialLaplacian(LaplacianKind::kTutte, topo).value();
  EXPECT_DOUBLE_EQ(tutte.coeff(0, 3), 1.0 / 3.0);
}

TEST(OperatorsTest, AssemblyRoundTripsSlotAndEdgeWeights) {
  TestMesh sphere = testing::Icosphere(1);
  testing::Jitter(&sphere, 0.05, 3);
  const MeshTopology topo = Topology(sphere);
  const SpMat mv = Build(LaplacianKind::kMeanValue, topo, sphere.positions);
  const SpMat rebuilt = AssembleAsymmetric(topo, SlotWeights(topo, mv).value()).value();
  EXPECT_EQ((mv - rebuilt).norm(), 0.0);
  const SpMat sym = Build(LaplacianKind::kSymCotan, topo, sphere.positions);
  std::vector<double> edge_w(topo.num_edges());
  for (uint32_t e = 0; e < topo.num_edges(); ++e)
    edge_w[e] = sym.coeff(topo.edge(e)[0], topo.edge(e)[1]);
  EXPECT_EQ((sym - AssembleSymmetric(topo, edge_w).value()).norm(), 0.0);
  EXPECT_EQ(AssembleSymmetric(topo, {1.0}).status().code(), StatusCode::kInvalidArgument);
  edge_w[0] = std::nan("");
  EXPECT_EQ(AssembleSymmetric(topo, edge_w).status().code(), StatusCode::kInvalidArgument);
}

TEST(OperatorsTest, RejectsDdKindsAndBadPositions) {
  const TestMesh sphere = testing::Icosphere(1);
  const MeshTopology topo = Topology(sphere);
  EXPECT_EQ(BuildLaplacian(LaplacianKind::kDd, topo, sphere.positions).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(
      BuildLaplacian(LaplacianKind::kCotan, topo, sphere.positions.leftCols(2)).status().code(),
      StatusCode::kInvalidArgument);
  Eigen::MatrixXd bad = sphere.positions;
  bad(3, 1) = std::nan("");
  EXPECT_EQ(BuildLaplacian(LaplacianKind::kMeanValue, topo, bad).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(BuildCombinatorialLaplacian(LaplacianKind::kCotan, topo).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(OperatorsTest, RejectsStreamAverageKindsAndUnknownValues) {
  // mv-average and cotan-average are the codec's mean-value and cotan on its average frame:
  // the frame is the caller's to pass with the plain kind.
  const TestMesh sphere = testing::Icosphere(1);
  const MeshTopology topo = Topology(sphere);
  for (LaplacianKind kind : {LaplacianKind::kMeanValueAverage, LaplacianKind::kCotanAverage,
                             static_cast<LaplacianKind>(200)}) {
    EXPECT_EQ(BuildLaplacian(kind, topo, sphere.positions).status().code(),
              StatusCode::kInvalidArgument)
        << LaplacianKindName(kind);
  }
}

TEST(OperatorsTest, SymmetricPositiveOperatorsAreDefiniteModuloConstants) {
  TestMesh sphere = testing::Icosphere(2);
  testing::Jitter(&sphere, 0.02, 5);
  const MeshTopology topo = Topology(sphere);
  for (LaplacianKind kind : {LaplacianKind::kKirchhoff, LaplacianKind::kSymCotan}) {
    const SpMat L = Build(kind, topo, sphere.positions);
    EXPECT_TRUE(IsDefiniteModuloConstants(L, topo).value()) << LaplacianKindName(kind);
  }
}

TEST(OperatorsTest, NormalMatrixIsSpdWithOneAnchorPerComponent) {
  const std::vector<uint32_t> tris = {0, 1, 2, 1, 3, 2, 4, 5, 6};
  const MeshTopology topo = Topology(TestMesh{8, tris, Eigen::MatrixXd::Zero(8, 3)});
  const SpMat L = BuildCombinatorialLaplacian(LaplacianKind::kTutte, topo).value();
  std::vector<uint32_t> anchors = topo.component_representatives();
  const SpMat N = NormalMatrix(L, anchors, 1.0).value();
  EXPECT_EQ(SymmetryError(N), 0.0);
  EXPECT_TRUE(SparseSpdSolver::Factor(N).ok());
  anchors.pop_back();  // one component without an anchor: singular
  EXPECT_EQ(SparseSpdSolver::Factor(NormalMatrix(L, anchors, 1.0).value()).status().code(),
            StatusCode::kNumericalFailure);
  EXPECT_EQ(NormalMatrix(L, {8}, 1.0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(NormalMatrix(L, {0}, 0.0).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ddc::laplacian
