// SPDX-License-Identifier: Apache-2.0
// The Data Dependent (DD) Laplacian: weights fitted to per-vertex data (J. Dvořák, "Data
// Dependent Laplacian for dynamic mesh compression", thesis 2018, §5.2 symmetric, §6.3.4
// asymmetric; after Váša et al. 2014). Encoder side: the decoder rebuilds L from decoded
// weights with AssembleSymmetric / AssembleAsymmetric (operators.h). How the fit is solved,
// what it costs and why the ridge is on by default: laplacian/README.md ("The DD fit").
//
// Problem (symmetric). Data C is V x k (PCA coefficients of the trajectories, positions of
// a static mesh, or several frames side by side as columns). Unknowns: one weight w_e per
// mesh edge (E = num_edges()), w_ij = w_ji = w_e. Minimize
//     f(w) = sum_i || sum_{j in N(i)} w_ij c_j - c_i ||^2                        (data)
//          + rho * s * || w - w0 ||^2  +  lambda * s * || w - r ||^2          (options)
//   subject to sum_{j in N(i)} w_ij = 1 for every non-isolated vertex i,
// where s = mean over edges of (|c_i|^2 + |c_j|^2) for the column-centred data (the mean
// diagonal of A^T A, A the E-column design matrix of the data term), w0_e = (1/deg i +
// 1/deg j) / 2 (Tutte, symmetrized) and r_e = (R_ij + R_ji) / 2 for a reference operator R.
// On the unit-sum set the ridge pulls toward the symmetric unit-sum weights closest to w0
// (1/6 everywhere on a 6-regular mesh). rho = lambda = 0 is the thesis's DD.
// The result is L = AssembleSymmetric(w): L(i, j) = w_ij, L(i, i) = -sum_j w_ij = -1,
// delta = L * C (operators.h's convention): symmetric (symmetric fit only), unit row sums,
// local; weights may be negative, no linear precision (it reproduces its training data best
// instead), definiteness not guaranteed. Every method (DdKktMethod) drives the unit-sum
// error max_i |sum_j w_ij - 1| below options.tolerance, re-checked on the final w.
//
// Memory: no V x V or E x E dense matrix is formed. kProjectedCg holds H = A^T A + ridge
// terms as its lower triangle (O(sum_i deg_i^2) entries) and a V' x V' sparse factor (V' the
// non-isolated vertices); kSchurCg also holds a sparse Cholesky factor of an E x E matrix
// with A^T A's sparsity, several times H's lower triangle.
//
// Rank deficiency. Without a ridge the minimizer need not be unique (planar regions with
// positions as data, k small, a constant column...); kSchurCg detects it as a factorization
// that is not positive definite or has a reciprocal condition estimate below min_rcond. With
// auto_ridge, every numerical failure raises rho to max(10 rho, kAutoRidgeStart) and fits
// again, up to kAutoRidgeMax; the value used is reported in DdFit::ridge_used.
#ifndef DDC_LAPLACIAN_DD_FIT_H_
#define DDC_LAPLACIAN_DD_FIT_H_

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "ddcodec/status.h"
#include "laplacian/mesh_topology.h"
#include "laplacian/sparse_solver.h"

namespace ddc::laplacian {

inline constexpr double kRecommendedDdRidge = 1e-4;
inline constexpr double kAutoRidgeStart = 1e-12;
inline constexpr double kAutoRidgeMax = 1.0;

enum class DdKktMethod {
  kAuto,         // kProjectedCg when the ridge is positive, else (or on a stall) kSchurCg
  kProjectedCg,  // projected preconditioned CG on H's lower triangle; needs rho + lambda > 0
  kSchurCg,      // augmented Lagrangian + Schur-complement CG on one sparse Cholesky of H_g
  kSparseLu,     // direct sparse LU of the full KKT matrix (Eigen::SparseLU)
};

struct DdFitOptions {
  // rho >= 0, relative to s (see above). 0 with lambda = 0 is the thesis's DD, fragile on
  // real data (laplacian/README.md); kRecommendedDdRidge is the default.
  double ridge = kRecommendedDdRidge;
  // Raise the ridge when the problem is numerically rank deficient (see above).
  bool auto_ridge = true;
  // lambda >= 0, relative to s: pull toward a reference operator (experiments).
  double lambda = 0.0;
  // V x V operator in operators.h's convention whose off-diagonal entries give r
  // (symmetrized for the symmetric fit); nullptr = Tutte. Only read when lambda > 0.
  const Eigen::SparseMatrix<double>* reference = nullptr;
  DdKktMethod method = DdKktMethod::kAuto;
  SolverBackend backend = SolverBackend::kDefault;
  // Target for max_i |sum_j w_ij - 1|.
  double tolerance = 1e-13;
  // Smallest acceptable SparseSpdSolver::ReciprocalConditionEstimate() of H_g; negative
  // means E * machine epsilon (SparseSpdSolver's default singularity test).
  double min_rcond = -1.0;
  // kSchurCg: cap on CG iterations per refinement pass (3 passes at most).
  int max_cg_iterations = 500;
  // kProjectedCg: cap on its iterations (kAuto then falls back to kSchurCg).
  int max_projected_cg_iterations = 2000;
};

struct DdFit {
  std::vector<double> edge_weights;       // per MeshTopology edge
  Eigen::SparseMatrix<double> laplacian;  // AssembleSymmetric(topology, edge_weights)
  double ridge_used = 0.0;                // rho actually used (>= options.ridge)
  bool ridge_raised = false;              // auto_ridge had to raise it
  double scale = 0.0;                     // s (1 when the data are constant)
  double residual = 0.0;                  // sum_i |sum_j w_ij c_j - c_i|^2, on the caller's data
  double relative_residual = 0.0;         // sqrt(residual) / |C - mean|_F (0 when C is constant)
  double max_unit_sum_error = 0.0;        // max_i |sum_j w_ij - 1| over non-isolated vertices
  double rcond = 0.0;                     // of the factored H_g (kSchurCg), else 0
  int iterations = 0;  // CG iterations (kProjectedCg, kSchurCg) or refinement steps (kSparseLu)
};

// Fits the symmetric DD Laplacian. data: V x k, k >= 1, finite, V = num_vertices().
// Errors: kInvalidArgument (shape, non-finite data, negative or non-finite ridge/lambda,
// reference not V x V, kProjectedCg with rho + lambda = 0), kNumericalFailure (singular
// even at kAutoRidgeMax, or without auto_ridge; CG did not reach the tolerance),
// kResourceExhausted (out of memory, or sum_i deg_i^2 beyond Eigen's int index range).
// Thread-safe (no shared state); O(sum_i deg_i^2 k) to assemble, then per ridge tried
// either CG iterations of O(sum_i deg_i^2) each or one sparse Cholesky.
Result<DdFit> FitSymmetricDd(const MeshTopology& topology, const Eigen::MatrixXd& data,
                             const DdFitOptions& options = {});

// Asymmetric variant (§6.3.4): independent per-vertex problems, for each vertex i
//   minimize |sum_j w_ij c_j - c_i|^2 + rho s_a |w_i - 1/deg_i|^2 + lambda s_a |w_i - r_i|^2
//   subject to sum_j w_ij = 1,
// with s_a = s / 2 (the mean diagonal of the per-vertex design matrices) and r_i row i of
// the reference. Solved exactly in the null space of the constraint (w_i = 1/deg + Z y, Z
// an orthonormal basis of 1^perp, a (deg-1)^2 symmetric eigenproblem). Where that matrix
// is singular (rank-deficient data, ridge 0) the minimizer closest to 1/deg is taken (the
// rho -> 0+ limit), counted in rank_deficient_vertices; options.auto_ridge, method, backend,
// min_rcond and max_cg_iterations are not used.
struct DdAsymmetricFit {
  std::vector<double> slot_weights;       // per MeshTopology ring slot
  Eigen::SparseMatrix<double> laplacian;  // AssembleAsymmetric(topology, slot_weights)
  double scale = 0.0;                     // s, as above
  double residual = 0.0;
  double relative_residual = 0.0;
  double max_unit_sum_error = 0.0;
  uint32_t rank_deficient_vertices = 0;
};
Result<DdAsymmetricFit> FitAsymmetricDd(const MeshTopology& topology, const Eigen::MatrixXd& data,
                                        const DdFitOptions& options = {});

// The DD objective's data term for any operator L in operators.h's convention:
// sum_i |sum_{j != i} L(i, j) c_j - c_i|^2 over the rows of L with an off-diagonal entry
// (isolated vertices are skipped); the diagonal is ignored. For unit-sum operators this is
// |L C|_F^2 restricted to those rows. Precondition: L is V x V, data has V rows.
double DdDataResidual(const Eigen::SparseMatrix<double>& L, const Eigen::MatrixXd& data);

}  // namespace ddc::laplacian

#endif  // DDC_LAPLACIAN_DD_FIT_H_
