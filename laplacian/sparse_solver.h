// SPDX-License-Identifier: Apache-2.0
// Sparse symmetric positive definite factorization, factor once, solve many right-hand
// sides. Owns CHOLMOD behind a PIMPL (cholmod.h appears in no header), with Eigen's
// SimplicialLDLT as the fallback backend (geometry-central's linear_solvers.h shape).
//
// Licensing: CHOLMOD's Supernodal module is GPL-2.0+; a build with DDC_WITH_CHOLMOD=ON
// therefore carries GPL-2.0+ obligations. The Eigen backend is MPL-2.0.
#ifndef DDC_LAPLACIAN_SPARSE_SOLVER_H_
#define DDC_LAPLACIAN_SPARSE_SOLVER_H_

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <memory>

#include "ddcodec/status.h"

namespace ddc::laplacian {

enum class SolverBackend {
  kDefault,    // kCholmod when built with DDC_WITH_CHOLMOD, else kEigenLdlt
  kCholmod,    // CHOLMOD supernodal LL^T (only in builds with DDC_WITH_CHOLMOD)
  kEigenLdlt,  // Eigen::SimplicialLDLT with AMD ordering
};

// True when this build has the CHOLMOD backend.
bool CholmodAvailable();
// The backend kDefault resolves to in this build.
SolverBackend DefaultSolverBackend();
const char* SolverBackendName(SolverBackend backend);

// A factorization A = P^T L L^T P (CHOLMOD) or P^T L D L^T P (Eigen) of a sparse SPD
// matrix A (n x n). Move-only.
//
// Thread safety: Solve() may be called concurrently on one instance, and such calls run in
// parallel (each brings its own workspace; the factor is only read; no global state).
class SparseSpdSolver {
 public:
  // spd: square, n >= 1, symmetric; only its lower triangle (including the diagonal) is
  // read, in place when spd is compressed and holds nothing above the diagonal (else from a
  // copy). min_rcond: factorizations with ReciprocalConditionEstimate() below it are
  // rejected as numerically singular; negative (default) means n * machine epsilon, which
  // catches singular positive semidefinite matrices (e.g. a Laplacian without anchors,
  // whose last pivot comes out as rounding noise of either sign); 0 disables the check.
  // Errors: kInvalidArgument (not square, empty, non-finite value, kCholmod asked for in a
  // build without it), kNumericalFailure (not positive definite: a pivot <= 0 or not
  // finite, or numerically singular as above), kResourceExhausted (out of memory). Never
  // crashes on a bad matrix.
  static Result<SparseSpdSolver> Factor(const Eigen::SparseMatrix<double>& spd,
                                        SolverBackend backend = SolverBackend::kDefault,
                                        double min_rcond = -1.0);

  SparseSpdSolver(SparseSpdSolver&&) noexcept;
  SparseSpdSolver& operator=(SparseSpdSolver&&) noexcept;
  ~SparseSpdSolver();

  // x = A^{-1} rhs for rhs of size n x m (m >= 1 columns solved together); x is resized.
  // Errors: kInvalidArgument (rhs.rows() != n, x null), kNumericalFailure,
  // kResourceExhausted.
  Status Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const;

  int64_t size() const;
  SolverBackend backend() const;
  // Cheap reciprocal condition estimate from the factor's diagonal:
  // (min diag L / max diag L)^2 for LL^T (CHOLMOD's cholmod_rcond), min D / max D for
  // LDL^T (the same quantity). An upper bound on the true 1/cond(A); a value near
  // machine epsilon means A is numerically singular.
  double ReciprocalConditionEstimate() const;

 private:
  struct Impl;
  explicit SparseSpdSolver(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ddc::laplacian

#endif  // DDC_LAPLACIAN_SPARSE_SOLVER_H_
