// SPDX-License-Identifier: Apache-2.0
// The decoder's least-squares reconstruction of PCA coefficients from δ-trajectories and
// anchors (Váša et al. 2014 §3; thesis §4.2.2). Shared: the encoder runs it too, to report
// the distortion the decoder will see.
//
//   L̃ = [ L ; ω·P ]   ((V + A) x V; P selects the A anchor vertices)
//   N = L̃ᵀL̃ = LᵀL + ω²·PᵀP   (V x V, SPD when every component holds an anchor)
//   N·C = Lᵀ·D + ω²·Pᵀ·C_anchors   (all r columns at once, one factorization)
#ifndef DDC_CODEC_ANCHORED_SOLVER_SHARED_H_
#define DDC_CODEC_ANCHORED_SOLVER_SHARED_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <functional>
#include <vector>

#include "ddcodec/status.h"
#include "laplacian/sparse_solver.h"

namespace ddc::codec {

// The lower triangle of N = LᵀL + ω²·PᵀP, compressed (what SparseSpdSolver reads in place).
// kInvalidArgument for an anchor index >= V.
Result<Eigen::SparseMatrix<double>> AnchoredNormalMatrix(const Eigen::SparseMatrix<double>& L,
                                                         const std::vector<uint32_t>& anchors,
                                                         double anchor_weight);

class AnchoredSolver {
 public:
  // L: V x V (any sign convention; rows with zero sums); anchors: distinct, < V.
  // Errors: kNumericalFailure when N is not positive definite (a component without an
  // anchor, or a degenerate operator).
  static Result<AnchoredSolver> Factor(
      Eigen::SparseMatrix<double> L, const std::vector<uint32_t>& anchors, double anchor_weight,
      laplacian::SolverBackend backend = laplacian::SolverBackend::kDefault);

  // deltas: V x r and anchor_values: A x r, quantized, in units of `step` (the decoder's
  // δ̃ = step · deltas). Returns C = N⁻¹ (Lᵀ δ̃ + ω² Pᵀ ã), V x r. kInvalidArgument for
  // wrong shapes; whatever the factor's solve returns. Blocks of kColumnsPerSolve columns
  // are solved on `threads` workers (0 = all cores); C does not depend on the count.
  Result<Eigen::MatrixXd> Solve(const Eigen::MatrixXi& deltas, const Eigen::MatrixXi& anchor_values,
                                double step, unsigned threads = 1) const;

  // The same columns of C, kColumnsPerSolve at a time: visit(first_column, block) with block
  // V x n, for callers that consume C block by block (the encoder's self-check). Blocks are
  // solved on `threads` workers (0 = all cores), so visits of distinct blocks may run
  // concurrently: visit must only touch what belongs to its columns. Each block is the same
  // whatever the thread count. Errors as Solve's; a failed block is not visited.
  static constexpr Eigen::Index kColumnsPerSolve = 8;
  Status SolveBlocks(const Eigen::MatrixXi& deltas, const Eigen::MatrixXi& anchor_values,
                     double step, unsigned threads,
                     const std::function<void(Eigen::Index, const Eigen::MatrixXd&)>& visit) const;

 private:
  Status CheckShapes(const Eigen::MatrixXi& deltas, const Eigen::MatrixXi& anchor_values) const;
  // Columns [c0, c0 + kColumnsPerSolve) of C, fewer in the last block.
  Status SolveBlock(const Eigen::MatrixXi& deltas, const Eigen::MatrixXi& anchor_values,
                    double step, Eigen::Index c0, Eigen::MatrixXd* solution) const;

  AnchoredSolver(Eigen::SparseMatrix<double> L, std::vector<uint32_t> anchors, double anchor_weight,
                 laplacian::SparseSpdSolver solver)
      : L_(std::move(L)),
        anchors_(std::move(anchors)),
        anchor_weight_(anchor_weight),
        solver_(std::move(solver)) {}

  Eigen::SparseMatrix<double> L_;
  std::vector<uint32_t> anchors_;
  double anchor_weight_;
  laplacian::SparseSpdSolver solver_;
};

}  // namespace ddc::codec

#endif  // DDC_CODEC_ANCHORED_SOLVER_SHARED_H_
