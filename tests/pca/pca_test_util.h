// SPDX-License-Identifier: Apache-2.0
// Test-local generators for pca/ tests: exactly low-rank trajectory matrices (the waving,
// twisting grid animation is the shared WavingGrid of tests/support/test_meshes.h).
// Deterministic for a given seed.
#ifndef DDC_TESTS_PCA_PCA_TEST_UTIL_H_
#define DDC_TESTS_PCA_PCA_TEST_UTIL_H_

#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>
#include <cstdint>
#include <random>

namespace ddc::pca::testing {

// Uniform [-1, 1) matrix from a fixed-seed generator.
inline Eigen::MatrixXd RandomMatrix(Eigen::Index rows, Eigen::Index cols, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = dist(rng);
  }
  return m;
}

// T = 1·μᵀ + C·Bᵀ with B (3F × rank) orthonormal and the coefficient columns scaled by
// 2^-j (well separated singular values), so its centred rank is exactly `rank` (for rank < V).
inline Eigen::MatrixXd MakeLowRankTrajectories(Eigen::Index num_vertices, Eigen::Index num_frames,
                                               Eigen::Index rank, uint32_t seed) {
  const Eigen::Index width = 3 * num_frames;
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(RandomMatrix(width, rank, seed)).householderQ() *
      Eigen::MatrixXd::Identity(width, rank);
  Eigen::MatrixXd c = RandomMatrix(num_vertices, rank, seed + 1);
  for (Eigen::Index j = 0; j < rank; ++j) c.col(j) *= 10.0 * std::pow(0.5, double(j));
  c.rowwise() -= c.colwise().mean();  // centred coefficients: μ is exactly the column mean
  const Eigen::VectorXd mean = 5.0 * RandomMatrix(width, 1, seed + 2);
  Eigen::MatrixXd t = c * q.transpose();
  t.rowwise() += mean.transpose();
  return t;
}

}  // namespace ddc::pca::testing

#endif  // DDC_TESTS_PCA_PCA_TEST_UTIL_H_
