// SPDX-License-Identifier: Apache-2.0
// The discrete Laplacians compared in J. Dvořák's thesis ("Data Dependent Laplacian for
// dynamic mesh compression", 2018, §2.3) and used by the codec.
//
// Convention, for every operator here and in dd_fit.h:
//   L is V x V, sparse, double. L(i, j) = w_ij for each neighbour j of i (0 otherwise),
//   L(i, i) = -sum_j w_ij, so every row sums to zero and constants lie in the null space.
//   The differential ("delta") coordinates of data X (V x k) are delta = L * X, i.e.
//   delta_i = sum_j w_ij (x_j - x_i) (Sorkine's sign convention with unit-sum weights:
//   delta_i = centroid - x_i). An isolated vertex has a zero row.
//
// Kinds and the thesis's properties (S symmetric, P positive weights, LP linear precision
// at interior vertices of a planar mesh, U unit row sums, D -L positive semidefinite;
// every operator is local: w_ij != 0 only for mesh neighbours):
//   kind          weight w_ij                                    S  P  LP U  D
//   kKirchhoff    1                                              y  y  n  n  y
//   kTutte        1 / deg(i)                                     n  y  n  y  n(1)
//   kCotan        c_ij / sum_k c_ik, c_ij = cot a_ij + cot b_ij  n  n  y  y  n
//   kCotanArea    c_ij / (2 A_i), A_i mixed Voronoi area (Meyer  n  n  y  n  n(2)
//                 et al. 2003, "Discrete differential-geometry
//                 operators for triangulated 2-manifolds")
//   kSymCotan     c_ij / 2 (unit areas; Pinkall & Polthier 1993) y  n  y  n  y(3)
//   kMeanValue    (tan(a-/2) + tan(a+/2)) / |x_j - x_i|, rows    n  y  y  y  n
//                 normalized (Floater 2003, "Mean value
//                 coordinates")
//   kDd           fitted per edge (dd_fit.h, thesis §5.2)        y  n  n  y  n
//   kDdAsymmetric fitted per (vertex, neighbour) (§6.3.4)        n  n  n  y  n
// (1) similar to a PSD matrix (D^-1 K), real non-positive spectrum. (2) same, for
// non-negative cotangent weights. (3) the FEM stiffness matrix: PSD for any triangulation,
// except where degenerate triangles had their cotangents clamped (below).
// a_ij, b_ij are the angles opposite edge ij (one for a boundary edge, all of them for a
// non-manifold edge); a-, a+ are the angles at x_i of the faces on either side of ij.
// Cotangent weights are negative across obtuse angles; linear precision means
// sum_j w_ij (x_j - x_i) = 0 when x_i and its ring lie in a plane and x_i is interior.
//
// Degenerate geometry (never NaN, never Inf):
// - A zero-length side contributes nothing (its angles count as 0: cot and tan(a/2) = 0).
// - Cotangents are clamped to [-kMaxCotangent, kMaxCotangent] (angles below ~1e-5 rad or
//   above pi - 1e-5), tan(a/2) to kMaxCotangent; zero-area triangles thus stay finite.
// - Edge lengths in mean value weights are clamped below by kMinRelativeLength times the
//   mean edge length; mixed areas below by kMinRelativeArea times the mean face area.
// - A normalized row whose weight sum is not positive (e.g. cotangent rows around very
//   obtuse fans, or all faces degenerate) falls back to Tutte weights 1 / deg(i).
// OperatorStats counts each of these events.
#ifndef DDC_LAPLACIAN_OPERATORS_H_
#define DDC_LAPLACIAN_OPERATORS_H_

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "ddcodec/laplacian_kind.h"
#include "ddcodec/status.h"
#include "laplacian/mesh_topology.h"

namespace ddc::laplacian {

// Kinds are ddc::LaplacianKind (ddcodec/laplacian_kind.h). The stream kinds mv-average and
// cotan-average are kMeanValue and kCotan built on a frame the codec chooses; here they are
// rejected so that the frame stays the caller's explicit choice.
// Rows sum to one off the diagonal (kTutte, kCotan, kMeanValue, both DD kinds, and the
// stream kinds built from them).
bool HasUnitSums(LaplacianKind kind);

inline constexpr double kMaxCotangent = 1e5;
inline constexpr double kMinRelativeLength = 1e-9;
inline constexpr double kMinRelativeArea = 1e-12;

struct OperatorStats {
  uint64_t clamped_angles = 0;   // cotangents or half-angle tangents clamped
  uint64_t clamped_lengths = 0;  // mean value edge lengths clamped
  uint64_t clamped_areas = 0;    // mixed Voronoi areas clamped
  uint64_t fallback_rows = 0;    // normalized rows that fell back to 1 / deg
};

// Builds a geometric Laplacian (every kind but the DD ones, which come from dd_fit.h).
// positions: V x 3 (one row per vertex, V = topology.num_vertices()); the operators use
// the geometry only through angles, lengths and areas. kKirchhoff and kTutte ignore the
// positions (pass any V x 3 matrix, or use BuildCombinatorialLaplacian()).
// Returns V x V with the convention above; stats (optional) counts degenerate events.
// Errors (kInvalidArgument): positions not V x 3, a non-finite coordinate, a DD kind, a
// stream *-average kind, a value outside the enum.
// Thread-safe; O(F + E).
Result<Eigen::SparseMatrix<double>> BuildLaplacian(LaplacianKind kind, const MeshTopology& topology,
                                                   const Eigen::MatrixXd& positions,
                                                   OperatorStats* stats = nullptr);

// kKirchhoff or kTutte without positions. Precondition: one of those two kinds (any other
// kind yields kInvalidArgument).
Result<Eigen::SparseMatrix<double>> BuildCombinatorialLaplacian(LaplacianKind kind,
                                                                const MeshTopology& topology);

// Assembly from weights, in this file's convention (used by the DD fit and by the decoder
// to rebuild L from decoded weights; bit-identical on both sides for identical weights and
// platform: the diagonal is -sum_j w_ij summed in ring slot order).
// AssembleSymmetric: edge_weights[e] for edge e = (i, j) sets L(i, j) = L(j, i) = w_e.
// AssembleAsymmetric: slot_weights[s] for slot s of ring(i) holding neighbour j sets
// L(i, j) = w_s (MeshTopology slot layout).
// Errors (kInvalidArgument): wrong count (num_edges() resp. 2 * num_edges()), a non-finite
// weight. Thread-safe.
Result<Eigen::SparseMatrix<double>> AssembleSymmetric(const MeshTopology& topology,
                                                      const std::vector<double>& edge_weights);
Result<Eigen::SparseMatrix<double>> AssembleAsymmetric(const MeshTopology& topology,
                                                       const std::vector<double>& slot_weights);

// Per-slot weights w_ij (MeshTopology slot layout) read back from the off-diagonal entries
// of L (0 where L has no entry). Entries of L outside the mesh's edges are ignored.
// Errors (kInvalidArgument): L not V x V.
Result<std::vector<double>> SlotWeights(const MeshTopology& topology,
                                        const Eigen::SparseMatrix<double>& L);

// The decoder's normal matrix of the anchored least-squares problem (thesis §3, §6.3.3):
//   L~ = [L; w * E_a] with one row e_a^T per anchor a, N = L~^T L~ = L^T L + w^2 sum e_a e_a^T.
// V x V, symmetric, positive definite when every connected component has an anchor and
// L's kernel is the constants per component. anchors: vertex indices (duplicates add
// up); anchor_weight: w. Errors (kInvalidArgument): L not square, an anchor >= V, w not
// finite or <= 0. Thread-safe.
Result<Eigen::SparseMatrix<double>> NormalMatrix(const Eigen::SparseMatrix<double>& L,
                                                 const std::vector<uint32_t>& anchors,
                                                 double anchor_weight);

}  // namespace ddc::laplacian

#endif  // DDC_LAPLACIAN_OPERATORS_H_
