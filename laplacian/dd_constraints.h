// SPDX-License-Identifier: Apache-2.0
// The DD fit's unit-sum constraints G w = 1 (one row per non-isolated vertex, a 1 for each
// incident edge) and the data Hessian's lower triangle: the pieces the fit's KKT solvers
// (dd_fit.cc, dd_projected_cg.cc) share. Internal to laplacian/.
#ifndef DDC_LAPLACIAN_DD_CONSTRAINTS_H_
#define DDC_LAPLACIAN_DD_CONSTRAINTS_H_

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "laplacian/mesh_topology.h"

namespace ddc::laplacian::internal {

// Constraint rows, numbered in vertex order; isolated vertices have none.
struct UnitSumConstraints {
  std::vector<uint32_t> row_of_vertex;  // MeshTopology::kNone for isolated vertices
  std::vector<uint32_t> vertex_of_row;

  static UnitSumConstraints Of(const MeshTopology& topology);
  Eigen::Index rows() const { return static_cast<Eigen::Index>(vertex_of_row.size()); }
};

// G w: per constraint row, the sum of the vertex's edge weights.
Eigen::VectorXd ApplyG(const MeshTopology& topology, const UnitSumConstraints& c,
                       const Eigen::VectorXd& w);
// G^T mu: per edge, the sum of its two endpoints' multipliers.
Eigen::VectorXd ApplyGt(const MeshTopology& topology, const UnitSumConstraints& c,
                        const Eigen::VectorXd& mu);
// max over rows of |(G w)_row - 1|.
double MaxUnitSumError(const MeshTopology& topology, const UnitSumConstraints& c,
                       const Eigen::VectorXd& w);

// Triangle entries of the data Hessian, sum_i deg_i (deg_i + 1) / 2: the bound the fit checks
// against Eigen's int index before assembling.
size_t DataHessianLowerEntries(const MeshTopology& topology);

// Lower triangle (with the diagonal) of the data term's Hessian in the difference form,
// sum_i |sum_j w_ij (c_j - c_i)|^2 / scale: entry (e_b, e_a), e_b >= e_a, gets
// (c_a - c_i).(c_b - c_i) / scale for every vertex i and pair of its ring slots a, b. E x E,
// compressed, assembled in place: no triplet list and no copy of the data (the differences
// make centring unnecessary). Two edges share at most one vertex, so off-diagonal entries
// come from one vertex and diagonal entries from both endpoints.
Eigen::SparseMatrix<double> DataHessianLower(const MeshTopology& topology,
                                             const Eigen::MatrixXd& data, double scale);

}  // namespace ddc::laplacian::internal

#endif  // DDC_LAPLACIAN_DD_CONSTRAINTS_H_
