// SPDX-License-Identifier: Apache-2.0
// Streaming trajectory PCA for sequences that do not fit in memory: a randomized range finder
// with power iterations (Halko, Martinsson & Tropp, "Finding structure with randomness",
// SIAM Review 53(2), 2011: Algorithms 4.3/4.4 (randomized subspace iteration) and 5.1 (direct
// SVD)), that reads the frames through a FrameSource in a few passes and never holds the V × 3F
// trajectory matrix. Encoder side only. Notation and layout as in pca/trajectory_pca.h.
//
// Why passes look like this. A frame f holds, for all V vertices, the three trajectory columns
// x_f, y_f, z_f (columns f, F+f, 2F+f of T). So one pass over the frames visits X = T − 1·μᵀ
// column block by column block, and each block X_f (V × 3) can serve both products
//     Y = X·W   (V × ℓ)  accumulated as  Y += X_f · W[cols_f, :]
//     Z = Xᵀ·Q  (3F × ℓ) filled as       Z[cols_f, :] = X_fᵀ · Q
// with W (3F × ℓ) or Q (V × ℓ) fixed during the pass. Centring needs no extra pass: μ restricted
// to cols_f is frame f's centroid, known once the frame is read. With sketch size ℓ = r + p and
// q power iterations the passes are
//     1          Y = X·Ω (Ω: 3F × ℓ Rademacher, seeded), also μ and ‖X‖_F²;   Q = orth(Y)
//     2 .. 2q+1  Z = Xᵀ·Q; W = orth(Z);  Y = X·W; Q = orth(Y)      (each iteration: 2 passes)
//     2q+2       Z = Xᵀ·Q  (so Qᵀ·X = Zᵀ, an ℓ × 3F matrix whose thin SVD Zᵀ = U·Σ·Vᵀ gives
//                          B = V[:, :r] and the spectrum estimates σ_i²)
//     2q+3       C = X·B (only with compute_coefficients)
// i.e. 2q + 2 passes for the basis (4 with the default q = 1, 5 with the coefficients). Frames
// are read in blocks of b frames (3b trajectory columns at once, b ≈ ℓ/3 by default) so that the
// per-block products are matrix–matrix products of width ~ℓ.
//
// Memory: Y/Q (V × ℓ, twice during orthonormalization), Z/W (3F × ℓ), Ω (3F × ℓ), one block of
// b frames (V × 3b doubles plus V × 3 floats), the V × r coefficients: O((V + 3F)·ℓ) doubles.
//
// Accuracy: the spectrum estimates are lower bounds of the exact λ_i, and the retained energy
// ‖X·B‖_F² is at most the exact route's. On samba at r = 55 with the defaults (q = 1, p = 10) the
// retained energy is within 2e-7 (relative) of the exact route's, the residual energy within
// 1.1 % and the KG error 0.4007 % against 0.3987 % (tests/pca/streaming_pca_test.cc,
// bench/RESULTS.md). q = 0 saves two passes at KG 0.432 %; q = 2 reaches 0.3989 %.
#ifndef DDC_PCA_STREAMING_PCA_H_
#define DDC_PCA_STREAMING_PCA_H_

#include <Eigen/Core>
#include <cstdint>

#include "ddcodec/animation.h"
#include "ddcodec/status.h"
#include "pca/trajectory_pca.h"

namespace ddc::pca {

// Where the streaming PCA gets its frames. Within one pass frames are requested in increasing
// order 0 .. F−1; each pass starts again at frame 0. Implementations may read files, decode, or
// generate; they need not be thread-safe (called from one thread at a time).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual uint32_t num_vertices() const = 0;
  virtual uint32_t num_frames() const = 0;
  // Writes frame f's positions to out: num_vertices × 3 floats, (x, y, z) per vertex, the layout
  // of AnimatedMesh::frame(f). Any non-OK status aborts the computation and is returned.
  virtual Status ReadFrame(uint32_t f, float* out) = 0;
};

// A FrameSource over an AnimatedMesh in memory (which must outlive it).
class AnimatedMeshFrameSource final : public FrameSource {
 public:
  explicit AnimatedMeshFrameSource(const AnimatedMesh& animation) : animation_(animation) {}
  uint32_t num_vertices() const override { return animation_.num_vertices; }
  uint32_t num_frames() const override { return animation_.num_frames; }
  Status ReadFrame(uint32_t f, float* out) override;

 private:
  const AnimatedMesh& animation_;
};

struct StreamingPcaOptions {
  // Rank. kExplicit: r = rank.rank. kEnergyFraction / kTargetKg: the sketch is built for
  // rank.max_rank vectors (required, > 0) and r <= max_rank is chosen from the sketch's
  // spectrum, which underestimates the retained energy, so r errs on the large side.
  RankChoice rank;
  int oversampling = 10;             // p: sketch size ℓ = min(r + p, min(V, 3F))
  int power_iterations = 1;          // q >= 0; each costs two passes over the frames
  uint64_t seed = 0x5EEDu;           // for Ω (integer generator: same Ω on every platform)
  int frames_per_block = 0;          // b; 0 = ceil(ℓ / 3)
  bool compute_coefficients = true;  // one more pass for C = X·B
  unsigned threads = 0;              // as PcaOptions::threads (fixed two-way split)
};

// Statistics of a streaming run, for benchmarks.
struct StreamingPcaStats {
  int passes = 0;       // full passes over the frames
  int sketch_size = 0;  // ℓ
  int frames_per_block = 0;
};

// Randomized PCA of the trajectories of `source` (see the header comment). The result has the
// layout of ComputePca's: mean (exact), basis (3F × r, orthonormal columns), coefficients (exact
// C = X·B, or empty without compute_coefficients), spectrum (ℓ estimates, descending),
// total_energy (exact ‖X‖_F²), route = kAuto.
// Errors: kInvalidArgument for a source with no vertices or frames, a rank outside
// [0, min(V, 3F)], bad rank-rule parameters, negative oversampling or power iterations, or a
// non-finite coordinate; whatever the source returns; kNumericalFailure if the small SVD fails;
// kResourceExhausted if memory runs out. Deterministic for a given seed and source.
Result<PcaResult> ComputeStreamingPca(FrameSource& source, const StreamingPcaOptions& options = {},
                                      StreamingPcaStats* stats = nullptr);

// One pass: least-squares coefficients of the source's trajectories against mean and basis, as
// ProjectOnBasis (pca/trajectory_pca.h) does for an in-memory matrix. Errors as ProjectOnBasis,
// plus the source's.
Result<Eigen::MatrixXd> ProjectOnBasis(FrameSource& source, const Eigen::VectorXd& mean,
                                       const Eigen::MatrixXd& basis);

}  // namespace ddc::pca

#endif  // DDC_PCA_STREAMING_PCA_H_
