// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the exact (trajectory_pca.cc) and streaming (streaming_pca.cc) PCA.
#ifndef DDC_PCA_PCA_INTERNAL_H_
#define DDC_PCA_PCA_INTERNAL_H_

#include <Eigen/Core>

#include "ddcodec/status.h"
#include "pca/trajectory_rows.h"

namespace ddc::pca::internal {

// Flips each column so that its entry of largest magnitude is positive; entries within a
// relative kSignTieTolerance of the largest magnitude are ties, and the first of them decides.
constexpr double kSignTieTolerance = 1e-6;
void NormalizeSigns(Eigen::MatrixXd* basis);

// Orthonormal columns spanning m's leading columns (thin Householder QR, rows >= cols), signed
// so that diag(R) >= 0: column j is Gram–Schmidt's normalized new direction of m's column j.
Eigen::MatrixXd OrthonormalColumns(const Eigen::MatrixXd& m);

// (T − 1·meanᵀ)·basis (V × r), in row blocks, the two halves of the rows on two threads.
Eigen::MatrixXd CentredTimesBasis(const TrajectoryRows& trajectories, const Eigen::VectorXd& mean,
                                  const Eigen::MatrixXd& basis, unsigned threads);

// C = product·(basisᵀ·basis)⁻¹ (least-squares coefficients from product = X·basis).
// kNumericalFailure when basisᵀ·basis is not positive definite.
Result<Eigen::MatrixXd> SolveAgainstGram(const Eigen::MatrixXd& basis, Eigen::MatrixXd product);

}  // namespace ddc::pca::internal

#endif  // DDC_PCA_PCA_INTERNAL_H_
