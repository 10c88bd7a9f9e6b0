// SPDX-License-Identifier: Apache-2.0
#include "codec/anchored_solver_shared.h"

#include <algorithm>

#include "base/status_macros.h"

namespace ddc::codec {

Result<AnchoredSolver> AnchoredSolver::Factor(const Eigen::SparseMatrix<double>& L,
                                              const std::vector<uint32_t>& anchors,
                                              double anchor_weight,
                                              laplacian::SolverBackend backend) {
  const Eigen::Index n = L.rows();
  Eigen::SparseMatrix<double> normal = L.transpose() * L;
  const double w2 = anchor_weight * anchor_weight;
  for (uint32_t a : anchors) {
    DDC_FAIL_IF(a >= n, kInvalidArgument, "anchor index out of range");
    normal.coeffRef(a, a) += w2;
  }
  normal.makeCompressed();
  DDC_ASSIGN_OR_RETURN(laplacian::SparseSpdSolver solver,
                       laplacian::SparseSpdSolver::Factor(normal, backend));
  return AnchoredSolver(L, anchors, anchor_weight, std::move(solver));
}

Result<Eigen::MatrixXd> AnchoredSolver::Solve(const Eigen::MatrixXi& deltas,
                                              const Eigen::MatrixXi& anchor_values, double step) const {
  DDC_FAIL_IF(deltas.rows() != L_.rows() || anchor_values.rows() != static_cast<Eigen::Index>(anchors_.size()) ||
                  anchor_values.cols() != deltas.cols(),
              kInvalidArgument, "anchored solve: deltas or anchor values of the wrong shape");
  const double w2 = anchor_weight_ * anchor_weight_;
  Eigen::MatrixXd coefficients(deltas.rows(), deltas.cols());
  // A few columns at a time: the right-hand sides and CHOLMOD's solution then cost
  // O(V · kColumnsPerSolve) doubles instead of three more V x r matrices next to the factor.
  constexpr Eigen::Index kColumnsPerSolve = 16;
  Eigen::MatrixXd rhs, solution;
  for (Eigen::Index c0 = 0; c0 < deltas.cols(); c0 += kColumnsPerSolve) {
    const Eigen::Index n = std::min(kColumnsPerSolve, deltas.cols() - c0);
    rhs.noalias() = L_.transpose() * (deltas.middleCols(c0, n).cast<double>() * step);
    for (size_t a = 0; a < anchors_.size(); ++a) {
      rhs.row(anchors_[a]) +=
          w2 * (anchor_values.block(static_cast<Eigen::Index>(a), c0, 1, n).cast<double>() * step);
    }
    DDC_RETURN_IF_ERROR(solver_.Solve(rhs, &solution));
    coefficients.middleCols(c0, n) = solution;
  }
  return coefficients;
}

}  // namespace ddc::codec
