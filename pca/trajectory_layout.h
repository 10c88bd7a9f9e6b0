// SPDX-License-Identifier: Apache-2.0
// The trajectory matrix: the one data layout every function of pca/ works on, and the
// conversions between it and ddc::AnimatedMesh. Shared by encoder and decoder.
//
// Layout (CODDYAC, Váša & Skala 2007, §3). For an animation of V vertices and F frames the
// trajectory matrix T is V × 3F, double precision, and row v is vertex v's trajectory
//
//     T(v, :) = [x_1 .. x_F, y_1 .. y_F, z_1 .. z_F],   i.e.  T(v, k·F + f) = coordinate k
//                                                            (0 = x, 1 = y, 2 = z) of vertex v
//                                                            in frame f (0-based).
//
// The x, y and z "thirds" of a trajectory are contiguous and each is ordered by time. Every
// 3F-vector of pca/ (the mean trajectory, each basis vector) uses the same indexing k·F + f.
// The mean trajectory E(T) (the column means of T) is the per-frame centroid: entry k·F + f
// is the mean of coordinate k over all vertices of frame f.
#ifndef DDC_PCA_TRAJECTORY_LAYOUT_H_
#define DDC_PCA_TRAJECTORY_LAYOUT_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/status.h"

namespace ddc::pca {

// Column of T holding coordinate k (0..2) of frame f, for an animation of num_frames frames.
inline Eigen::Index TrajectoryColumn(uint32_t num_frames, int k, uint32_t f) {
  return static_cast<Eigen::Index>(k) * num_frames + f;
}

// Builds the V × 3F trajectory matrix of an animation (float positions widened to double).
// Only num_vertices, num_frames and positions are read; the triangles are not.
// Errors: kInvalidArgument when num_vertices or num_frames is 0 or positions.size() differs
// from num_frames·num_vertices·3. Non-finite coordinates are copied, not rejected (use
// ddc::ValidateAnimation first). kResourceExhausted when the V·3F doubles cannot be allocated.
// Thread-safe; reads only its argument.
Result<Eigen::MatrixXd> BuildTrajectoryMatrix(const AnimatedMesh& animation);

// The inverse: frame-major float positions (AnimatedMesh::positions layout,
// positions[(f·V + v)·3 + k] = float(T(v, k·F + f))) of a V × 3F trajectory matrix.
// Precondition: trajectories.cols() == 3·num_frames (checked: kInvalidArgument otherwise).
Result<std::vector<float>> TrajectoriesToPositions(const Eigen::MatrixXd& trajectories,
                                                   uint32_t num_frames);

// The PCA reconstruction T' = 1·meanᵀ + C·Bᵀ (V × 3F), for mean (3F), basis B (3F × r) and
// coefficients C (V × r). Precondition: the dimensions agree (asserted, not checked: callers
// build these from sizes they validated).
Eigen::MatrixXd ReconstructTrajectories(const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis,
                                        const Eigen::MatrixXd& coefficients);

// The KG error of Karni & Gotsman (2004), in percent, as used throughout the dynamic-mesh
// literature: KG = 100 · ‖A − A'‖_F / ‖A − E(A)‖_F, where A is the original (here T), A' its
// reconstruction and E(A) the per-frame centroid repeated for every vertex (for T: the column
// means, i.e. the mean trajectory). Both arguments are V × 3F in the layout above. Returns 0
// when A equals A', +infinity when A is constant per frame but A' differs.
// Precondition: equal dimensions (asserted).
double KgError(const Eigen::MatrixXd& original, const Eigen::MatrixXd& reconstructed);

// KgError(original, ReconstructTrajectories(mean, basis, coefficients)), computed by row
// blocks without holding the reconstruction (the TrajectoryRows overload of
// pca/trajectory_rows.h): O(1024 · 3F) extra memory instead of O(V · 3F).
double KgErrorOfModel(const Eigen::MatrixXd& original, const Eigen::VectorXd& mean,
                      const Eigen::MatrixXd& basis, const Eigen::MatrixXd& coefficients);

}  // namespace ddc::pca

#endif  // DDC_PCA_TRAJECTORY_LAYOUT_H_
