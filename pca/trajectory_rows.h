// SPDX-License-Identifier: Apache-2.0
// Row blocks of the trajectory matrix T (V × 3F, layout of pca/trajectory_layout.h) without
// holding T. The encoder's input is frame-major float positions; widening them into T would
// cost V·3F doubles, twice the input again (samba: 42 MB next to the 21 MB input). Every pass
// of the exact PCA route, the projection on the basis and the error measurement only ever
// touch T a block of rows at a time, so they gather those rows on demand instead.
//
// Two sources, one interface: a TrajectoryRows over an existing matrix (the pca/ functions
// that take a MatrixXd wrap it in one, so there is a single implementation of each
// computation) and one over an animation's positions (an AnimatedMesh's or a caller's buffer
// seen through an AnimationView), optionally through a vertex order.
#ifndef DDC_PCA_TRAJECTORY_ROWS_H_
#define DDC_PCA_TRAJECTORY_ROWS_H_

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/status.h"

namespace ddc::pca {

class TrajectoryRows {
 public:
  // Rows of `trajectories` itself (which must outlive this object).
  static TrajectoryRows OfMatrix(const Eigen::MatrixXd& trajectories);

  // Rows gathered from the viewed positions (which must outlive this object; the view itself
  // need not): row v is the trajectory of input vertex order[v], or of vertex v when `order` is
  // empty. Errors: kInvalidArgument when the animation has no vertices or frames, its positions
  // are null, or `order` is neither empty nor a permutation of 0..V−1.
  static Result<TrajectoryRows> OfAnimation(const AnimationView& animation,
                                            std::vector<uint32_t> order = {});
  // The same over an AnimatedMesh, also kInvalidArgument when positions.size() is not F·V·3.
  static Result<TrajectoryRows> OfAnimation(const AnimatedMesh& animation,
                                            std::vector<uint32_t> order = {});

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  uint32_t num_frames() const { return static_cast<uint32_t>(cols_ / 3); }

  // *block = T.middleRows(first_row, count) (resized as needed). Precondition:
  // 0 <= first_row, count >= 0, first_row + count <= rows() (asserted). Thread-safe: const and
  // touches nothing but *block.
  void Gather(Eigen::Index first_row, Eigen::Index count, Eigen::MatrixXd* block) const;

  // *column = T.col(column). Precondition: 0 <= column < cols() (asserted). Thread-safe.
  void GatherColumn(Eigen::Index column, Eigen::VectorXd* out) const;

  // The wrapped matrix, or null for an animation source (for routes that need T whole).
  const Eigen::MatrixXd* matrix() const { return matrix_; }

  // T whole (a copy for either source). kResourceExhausted when it cannot be allocated.
  Result<Eigen::MatrixXd> Materialize() const;

 private:
  TrajectoryRows() = default;

  const Eigen::MatrixXd* matrix_ = nullptr;
  const float* positions_ = nullptr;  // frame-major, of an animation source
  std::vector<uint32_t> order_;
  Eigen::Index rows_ = 0;
  Eigen::Index cols_ = 0;
};

// Rows per block for every pass over T: 128 × 3F doubles (samba: 0.54 MB) per buffer, one per
// thread. Measured on samba (ddenc default preset): 1024 rows cost the encoder 10 MB more at its
// PCA peak than 256, and 128 another 1.5 MB less RSS than 256 and a faster PCA stage (0.28 s
// against 0.37 s; the blocks stay in cache). One value for all passes, so that every sum over
// row blocks (mean, autocorrelation, projection, KG) is taken in the same grouping whichever
// function computes it.
inline constexpr Eigen::Index kTrajectoryBlockRows = 128;

// Calls visit(first_row, block) for consecutive row blocks of at most kTrajectoryBlockRows
// rows covering [begin, end), in increasing order, reusing one buffer.
template <typename Visit>
void ForEachRowBlock(const TrajectoryRows& rows, Eigen::Index begin, Eigen::Index end,
                     Visit&& visit) {
  Eigen::MatrixXd block;
  for (Eigen::Index b = begin; b < end; b += kTrajectoryBlockRows) {
    const Eigen::Index count = std::min(kTrajectoryBlockRows, end - b);
    rows.Gather(b, count, &block);
    visit(b, static_cast<const Eigen::MatrixXd&>(block));
  }
}

// ForEachRowBlock for T - 1·meanᵀ: each block is centred in its own buffer, in place, so a
// pass holds one block per thread and no centred copy.
template <typename Visit>
void ForEachCentredRowBlock(const TrajectoryRows& rows, Eigen::Index begin, Eigen::Index end,
                            const Eigen::VectorXd& mean, Visit&& visit) {
  Eigen::MatrixXd block;
  for (Eigen::Index b = begin; b < end; b += kTrajectoryBlockRows) {
    const Eigen::Index count = std::min(kTrajectoryBlockRows, end - b);
    rows.Gather(b, count, &block);
    block.rowwise() -= mean.transpose();
    visit(b, static_cast<const Eigen::MatrixXd&>(block));
  }
}

// Column means of T (the mean trajectory μ, 3F), summed over row blocks in a fixed order;
// *all_finite tells whether every entry of T is finite.
Eigen::VectorXd MeanTrajectory(const TrajectoryRows& trajectories, bool* all_finite);

// The two sums behind the KG error (pca/trajectory_layout.h) of the model 1·meanᵀ + C·Bᵀ:
// error = |T - 1·meanᵀ - C·Bᵀ|_F², spread = |T - 1·centroidᵀ|_F² (centroid: T's column means).
struct KgSums {
  double error = 0.0;
  double spread = 0.0;
};
// centroid: MeanTrajectory(original), which a caller after ComputePca already has (its mean),
// so it is not computed again. One pass over row blocks: O(block · 3F) extra memory.
// Precondition: dimensions agree (asserted).
KgSums KgSumsOfModel(const TrajectoryRows& original, const Eigen::VectorXd& centroid,
                     const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis,
                     const Eigen::MatrixXd& coefficients);
// 100·sqrt(error / spread); 0 for a zero error, infinity for a zero spread.
double KgFromSums(const KgSums& sums);
// KgFromSums(KgSumsOfModel(original, MeanTrajectory(original), ...)): two passes.
double KgErrorOfModel(const TrajectoryRows& original, const Eigen::VectorXd& mean,
                      const Eigen::MatrixXd& basis, const Eigen::MatrixXd& coefficients);

}  // namespace ddc::pca

#endif  // DDC_PCA_TRAJECTORY_ROWS_H_
