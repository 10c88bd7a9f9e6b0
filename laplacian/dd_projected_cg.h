// SPDX-License-Identifier: Apache-2.0
// The DD fit's memory-lean KKT solver: projected preconditioned conjugate gradients (Gould,
// Hribar & Nocedal, "On the solution of equality constrained quadratic programming problems
// arising in optimization", SIAM J. Sci. Comput. 23(4), 2001, algorithm II with the residual
// update). Internal to laplacian/; dd_fit.h documents the method choice.
//
// Minimizes  1/2 w^T (H + shift I) w - g^T w  subject to  G w = 1,  for shift > 0 (so the
// objective is strictly convex and the minimizer unique) and H the data Hessian given by its
// lower triangle. Every iterate stays on the constraint set: the search directions are
// projected onto null(G) in the metric of the Jacobi preconditioner D = diag(H) + shift,
// which takes one solve with the V' x V' matrix M = G D^-1 G^T (a weighted signless
// Laplacian: SPD on a triangle mesh, whose components are never bipartite), factored once.
// Memory: H is only multiplied, never factored, so beyond H the solver holds M's factor
// (mesh-sized, like the decoder's) and a few E-vectors; the E x E factor of the
// augmented-Lagrangian method (kSchurCg) is about seven times H's lower triangle.
#ifndef DDC_LAPLACIAN_DD_PROJECTED_CG_H_
#define DDC_LAPLACIAN_DD_PROJECTED_CG_H_

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "ddcodec/status.h"
#include "laplacian/dd_constraints.h"
#include "laplacian/mesh_topology.h"
#include "laplacian/sparse_solver.h"

namespace ddc::laplacian::internal {

struct ProjectedCgOptions {
  // Stop when the projected, preconditioned gradient's D^-1-norm has fallen by this factor.
  double relative_tolerance = 1e-10;
  int max_iterations = 2000;
  // Target for max_i |sum_j w_ij - 1| of the returned weights.
  double unit_sum_tolerance = 1e-13;
  SolverBackend backend = SolverBackend::kDefault;
};

struct ProjectedCgSolution {
  Eigen::VectorXd w;
  int iterations = 0;
};

// start: E-vector, need not be feasible (it is projected first). Errors: kInvalidArgument
// (shift <= 0 or not finite, sizes), kNumericalFailure (M not SPD, a direction of
// non-positive curvature, no convergence within max_iterations, unit sums not reached),
// kResourceExhausted. Deterministic: a fixed sequence of floating-point operations.
Result<ProjectedCgSolution> SolveProjectedCg(const MeshTopology& topology,
                                             const UnitSumConstraints& c,
                                             const Eigen::SparseMatrix<double>& hessian_lower,
                                             double shift, const Eigen::VectorXd& g,
                                             const Eigen::VectorXd& start,
                                             const ProjectedCgOptions& options);

}  // namespace ddc::laplacian::internal

#endif  // DDC_LAPLACIAN_DD_PROJECTED_CG_H_
