// SPDX-License-Identifier: Apache-2.0
#include "codec/anchored_solver_shared.h"

#include <algorithm>

#include "base/parallel.h"
#include "base/status_macros.h"

namespace ddc::codec {

Result<Eigen::SparseMatrix<double>> AnchoredNormalMatrix(const Eigen::SparseMatrix<double>& L,
                                                         const std::vector<uint32_t>& anchors,
                                                         double anchor_weight) {
  const Eigen::Index n = L.rows();
  // Only N's lower triangle is kept: the solver reads it in place, and the full product is
  // gone before the factorization allocates.
  Eigen::SparseMatrix<double> normal;
  {
    const Eigen::SparseMatrix<double> full = L.transpose() * L;
    normal = full.triangularView<Eigen::Lower>();
  }
  const double w2 = anchor_weight * anchor_weight;
  for (uint32_t a : anchors) {
    DDC_FAIL_IF(static_cast<Eigen::Index>(a) >= n, kInvalidArgument, "anchor index out of range");
    normal.coeffRef(a, a) += w2;
  }
  normal.makeCompressed();
  return normal;
}

Result<AnchoredSolver> AnchoredSolver::Factor(Eigen::SparseMatrix<double> L,
                                              const std::vector<uint32_t>& anchors,
                                              double anchor_weight,
                                              laplacian::SolverBackend backend) {
  DDC_ASSIGN_OR_RETURN(const Eigen::SparseMatrix<double> normal,
                       AnchoredNormalMatrix(L, anchors, anchor_weight));
  DDC_ASSIGN_OR_RETURN(laplacian::SparseSpdSolver solver,
                       laplacian::SparseSpdSolver::Factor(normal, backend));
  return AnchoredSolver(std::move(L), anchors, anchor_weight, std::move(solver));
}

Status AnchoredSolver::CheckShapes(const Eigen::MatrixXi& deltas,
                                   const Eigen::MatrixXi& anchor_values) const {
  DDC_FAIL_IF(deltas.rows() != L_.rows() ||
                  anchor_values.rows() != static_cast<Eigen::Index>(anchors_.size()) ||
                  anchor_values.cols() != deltas.cols(),
              kInvalidArgument, "anchored solve: deltas or anchor values of the wrong shape");
  return OkStatus();
}

Status AnchoredSolver::SolveBlock(const Eigen::MatrixXi& deltas,
                                  const Eigen::MatrixXi& anchor_values, double step,
                                  Eigen::Index c0, Eigen::MatrixXd* solution) const {
  const double w2 = anchor_weight_ * anchor_weight_;
  const Eigen::Index n = std::min(kColumnsPerSolve, deltas.cols() - c0);
  const Eigen::MatrixXd scaled = deltas.middleCols(c0, n).cast<double>() * step;
  Eigen::MatrixXd rhs = L_.transpose() * scaled;
  for (size_t a = 0; a < anchors_.size(); ++a) {
    rhs.row(anchors_[a]) +=
        w2 * (anchor_values.block(static_cast<Eigen::Index>(a), c0, 1, n).cast<double>() * step);
  }
  return solver_.Solve(rhs, solution);
}

Status AnchoredSolver::SolveBlocks(
    const Eigen::MatrixXi& deltas, const Eigen::MatrixXi& anchor_values, double step,
    unsigned threads,
    const std::function<void(Eigen::Index, const Eigen::MatrixXd&)>& visit) const {
  DDC_RETURN_IF_ERROR(CheckShapes(deltas, anchor_values));
  // A few columns at a time: the right-hand sides and CHOLMOD's solution and workspace then
  // cost O(V · kColumnsPerSolve) doubles per worker instead of several more V x r matrices
  // next to the factor. Each column's solve is independent of the others.
  const size_t num_blocks =
      static_cast<size_t>((deltas.cols() + kColumnsPerSolve - 1) / kColumnsPerSolve);
  return ParallelFor(num_blocks, threads, [&](size_t block, unsigned) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(block) * kColumnsPerSolve;
    Eigen::MatrixXd solution;
    DDC_RETURN_IF_ERROR(SolveBlock(deltas, anchor_values, step, c0, &solution));
    visit(c0, solution);
    return OkStatus();
  });
}

Result<Eigen::MatrixXd> AnchoredSolver::Solve(const Eigen::MatrixXi& deltas,
                                              const Eigen::MatrixXi& anchor_values, double step,
                                              unsigned threads) const {
  DDC_RETURN_IF_ERROR(CheckShapes(deltas, anchor_values));
  Eigen::MatrixXd coefficients(deltas.rows(), deltas.cols());
  // The same blocks of kColumnsPerSolve columns whatever the thread count (each block's
  // numbers do not depend on which thread solves it, nor when).
  const size_t num_blocks =
      static_cast<size_t>((deltas.cols() + kColumnsPerSolve - 1) / kColumnsPerSolve);
  const Status solved = ParallelFor(num_blocks, threads, [&](size_t block, unsigned) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(block) * kColumnsPerSolve;
    Eigen::MatrixXd solution;
    DDC_RETURN_IF_ERROR(SolveBlock(deltas, anchor_values, step, c0, &solution));
    coefficients.middleCols(c0, solution.cols()) = solution;
    return OkStatus();
  });
  DDC_RETURN_IF_ERROR(solved);
  return coefficients;
}

}  // namespace ddc::codec
