// SPDX-License-Identifier: Apache-2.0
#include "laplacian/dd_projected_cg.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::laplacian::internal {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// The D-metric projection onto null(G) and the feasibility restoration, both through one
// factorization of M = G D^-1 G^T.
class ConstraintProjector {
 public:
  static Result<ConstraintProjector> Make(const MeshTopology& topology, const UnitSumConstraints& c,
                                          Eigen::VectorXd inverse_diagonal, SolverBackend backend) {
    std::vector<Eigen::Triplet<double>> lower;
    lower.reserve(static_cast<size_t>(c.rows()) + topology.num_edges());
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(c.rows());
    for (uint32_t e = 0; e < topology.num_edges(); ++e) {
      const uint32_t a = c.row_of_vertex[topology.edge(e)[0]];
      const uint32_t b = c.row_of_vertex[topology.edge(e)[1]];
      diagonal[a] += inverse_diagonal[e];
      diagonal[b] += inverse_diagonal[e];
      lower.emplace_back(std::max(a, b), std::min(a, b), inverse_diagonal[e]);
    }
    for (Eigen::Index r = 0; r < c.rows(); ++r) lower.emplace_back(r, r, diagonal[r]);
    SpMat m(c.rows(), c.rows());
    m.setFromTriplets(lower.begin(), lower.end());
    std::vector<Eigen::Triplet<double>>().swap(lower);
    DDC_ASSIGN_OR_RETURN(SparseSpdSolver solver, SparseSpdSolver::Factor(m, backend));
    return ConstraintProjector(topology, c, std::move(inverse_diagonal), std::move(solver));
  }

  // z = P r = D^-1 (r - G^T v) with v = M^-1 G D^-1 r; then r -= G^T v (Gould et al.'s
  // residual update: same z, a residual without its range(G^T) part, which keeps r^T z
  // accurate as the iteration proceeds).
  Status ProjectResidual(Eigen::VectorXd* r, Eigen::VectorXd* z) const {
    DDC_RETURN_IF_ERROR(
        solver_.Solve(ApplyG(topology_, c_, r->cwiseProduct(inverse_diagonal_)), &v_));
    r->noalias() -= ApplyGt(topology_, c_, v_.col(0));
    *z = r->cwiseProduct(inverse_diagonal_);
    return OkStatus();
  }

  // w -= D^-1 G^T M^-1 (G w - 1): the D-nearest point of the constraint set.
  Status RestoreFeasibility(Eigen::VectorXd* w) const {
    const Eigen::VectorXd defect = ApplyG(topology_, c_, *w) - Eigen::VectorXd::Ones(c_.rows());
    DDC_RETURN_IF_ERROR(solver_.Solve(defect, &v_));
    w->noalias() -= ApplyGt(topology_, c_, v_.col(0)).cwiseProduct(inverse_diagonal_);
    return OkStatus();
  }

 private:
  ConstraintProjector(const MeshTopology& topology, const UnitSumConstraints& c,
                      Eigen::VectorXd inverse_diagonal, SparseSpdSolver solver)
      : topology_(topology),
        c_(c),
        inverse_diagonal_(std::move(inverse_diagonal)),
        solver_(std::move(solver)) {}

  const MeshTopology& topology_;
  const UnitSumConstraints& c_;
  Eigen::VectorXd inverse_diagonal_;
  SparseSpdSolver solver_;
  mutable Eigen::MatrixXd v_;  // solve output, reused (the projector is local to one solve)
};

}  // namespace

Result<ProjectedCgSolution> SolveProjectedCg(const MeshTopology& topology,
                                             const UnitSumConstraints& c,
                                             const SpMat& hessian_lower, double shift,
                                             const Eigen::VectorXd& g, const Eigen::VectorXd& start,
                                             const ProjectedCgOptions& options) {
  const Eigen::Index E = topology.num_edges();
  DDC_FAIL_IF(!(shift > 0.0) || !std::isfinite(shift), kInvalidArgument,
              "projected CG needs a positive ridge (the objective must be strictly convex)");
  DDC_FAIL_IF(
      hessian_lower.rows() != E || hessian_lower.cols() != E || g.size() != E || start.size() != E,
      kInvalidArgument, "projected CG: sizes do not match the topology's edges");
  // Jacobi preconditioner: the diagonal is each column's first stored entry.
  Eigen::VectorXd inverse_diagonal(E);
  for (Eigen::Index e = 0; e < E; ++e) {
    SpMat::InnerIterator it(hessian_lower, e);
    const double diagonal = (it && it.row() == e ? it.value() : 0.0) + shift;
    if (!(diagonal > 0.0) || !std::isfinite(diagonal))
      return NumericalFailure("DD fit: Hessian diagonal not positive");
    inverse_diagonal[e] = 1.0 / diagonal;
  }
  DDC_ASSIGN_OR_RETURN(
      const ConstraintProjector projector,
      ConstraintProjector::Make(topology, c, std::move(inverse_diagonal), options.backend));
  const auto hessian = hessian_lower.selfadjointView<Eigen::Lower>();
  auto multiply = [&](const Eigen::VectorXd& p, Eigen::VectorXd* out) {
    out->noalias() = hessian * p;
    out->noalias() += shift * p;
  };

  ProjectedCgSolution out;
  Eigen::VectorXd w = start;
  DDC_RETURN_IF_ERROR(projector.RestoreFeasibility(&w));
  DDC_RETURN_IF_ERROR(projector.RestoreFeasibility(&w));
  Eigen::VectorXd r, z, hp;
  multiply(w, &r);
  r -= g;
  DDC_RETURN_IF_ERROR(projector.ProjectResidual(&r, &z));
  double rz = r.dot(z);
  const double stop = options.relative_tolerance * options.relative_tolerance * rz;
  bool converged = !(rz > 0.0);  // the start is already optimal
  Eigen::VectorXd p = -z;
  while (!converged && out.iterations < options.max_iterations) {
    multiply(p, &hp);
    const double curvature = p.dot(hp);
    if (!(curvature > 0.0))
      return NumericalFailure("DD fit: projected CG met non-positive curvature");
    const double alpha = rz / curvature;
    w.noalias() += alpha * p;
    r.noalias() += alpha * hp;
    DDC_RETURN_IF_ERROR(projector.ProjectResidual(&r, &z));
    ++out.iterations;
    const double rz_next = r.dot(z);
    if (!std::isfinite(rz_next)) return NumericalFailure("DD fit: projected CG diverged");
    if (rz_next <= stop) {
      converged = true;
      break;
    }
    p = (rz_next / rz) * p - z;
    rz = rz_next;
  }
  if (!converged) {
    return NumericalFailure("DD fit: projected CG did not converge in " +
                            std::to_string(options.max_iterations) + " iterations");
  }
  // Rounding drifts the iterate off the constraint set by a few ulps per step; put it back.
  for (int pass = 0; pass < 3 && MaxUnitSumError(topology, c, w) > options.unit_sum_tolerance;
       ++pass) {
    DDC_RETURN_IF_ERROR(projector.RestoreFeasibility(&w));
  }
  if (!w.allFinite()) return NumericalFailure("DD fit produced non-finite weights");
  const double err = MaxUnitSumError(topology, c, w);
  if (!(err <= options.unit_sum_tolerance))
    return NumericalFailure("DD fit: unit sums reached only " + std::to_string(err));
  out.w = std::move(w);
  return out;
}

}  // namespace ddc::laplacian::internal
