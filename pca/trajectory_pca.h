// SPDX-License-Identifier: Apache-2.0
// Exact trajectory PCA (CODDYAC: Váša & Skala, "CODDYAC: Connectivity Driven Dynamic Mesh
// Compression", 3DTV 2007): every vertex trajectory is expressed as the mean trajectory plus a
// combination of r principal trajectories. Encoder side only.
//
// Notation (dimensions; layout of T in pca/trajectory_layout.h):
//   T   V × 3F   trajectory matrix, row v = [x_1..x_F, y_1..y_F, z_1..z_F] of vertex v
//   μ   3F       mean trajectory, μ = Tᵀ·1 / V (the per-frame centroid)
//   X   V × 3F   centred trajectories, X = T − 1·μᵀ
//   A   3F × 3F  autocorrelation matrix of the centred trajectories, A = Xᵀ·X (not divided by V)
//   λ_i          eigenvalues of A, descending (= squared singular values of X); "energy" below is
//                always a sum of such λ, i.e. a squared Frobenius norm, never a variance
//   B   3F × r   basis: the eigenvectors of A for λ_1..λ_r, orthonormal columns (BᵀB = I)
//   C   V × r    coefficients, C = X·B; the reconstruction is T' = 1·μᵀ + C·Bᵀ
//
// Sign convention: eigenvectors are defined up to sign; every basis column is flipped so that its
// entry of largest magnitude is positive, and C follows. Magnitudes within a relative 1e-6 of the
// largest are ties, decided by the first such entry, so symmetric data gets the same signs on
// every route. Columns for
// repeated eigenvalues are any orthonormal basis of their eigenspace.
//
// KG error at rank r (PCA alone, no quantization), relative to the per-frame centroid:
//   KG(r) = 100 · ‖T − T'_r‖_F / ‖T − 1·μᵀ‖_F = 100 · sqrt(Σ_{i>r} λ_i / Σ_i λ_i).
#ifndef DDC_PCA_TRAJECTORY_PCA_H_
#define DDC_PCA_TRAJECTORY_PCA_H_

#include <Eigen/Core>
#include <vector>

#include "ddcodec/status.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_rows.h"

namespace ddc::pca {

// How the exact eigen-decomposition is computed. All three give the same basis up to rounding
// (and up to rotations inside repeated eigenvalues).
enum class PcaRoute {
  kAuto = 0,             // kAutocorrelation when 3F <= V, else kGram (the cheaper product)
  kAutocorrelation = 1,  // A = XᵀX (3F × 3F), O(V·(3F)²) + O((3F)³)
  kGram = 2,             // G = X·Xᵀ (V × V), O(3F·V²) + O(V³); B = orth(Xᵀ·U_r)
  kThinSvd = 3,          // divide-and-conquer thin SVD of X (Eigen::BDCSVD); slowest, but it
                         // resolves eigenvalues below eps·λ_1 that the squared products lose
};

// How many basis vectors to keep.
struct RankChoice {
  enum class Rule {
    kExplicit = 0,        // r = rank
    kEnergyFraction = 1,  // smallest r with Σ_{i<=r} λ_i >= energy_fraction · Σ λ_i
    kTargetKg = 2,        // smallest r with KG(r) <= target_kg (percent)
  };
  Rule rule = Rule::kExplicit;
  int rank = 0;
  double energy_fraction = 0.0;
  double target_kg = 0.0;
  // Upper bound on r for the two searching rules (<= 0: no bound beyond min(V, 3F)).
  int max_rank = 0;

  static RankChoice Explicit(int r) { return {Rule::kExplicit, r, 0.0, 0.0, 0}; }
  static RankChoice EnergyFraction(double fraction, int max_rank = 0) {
    return {Rule::kEnergyFraction, 0, fraction, 0.0, max_rank};
  }
  static RankChoice TargetKg(double kg_percent, int max_rank = 0) {
    return {Rule::kTargetKg, 0, 0.0, kg_percent, max_rank};
  }
};

struct PcaOptions {
  PcaRoute route = PcaRoute::kAuto;
  RankChoice rank;
  // Threads for the big symmetric product and for C = X·B, counted as everywhere
  // (base/parallel.h: 0 = hardware concurrency). The work is always split into the same two
  // halves, summed in a fixed order (RunTwo), so the result is bit-identical for every thread
  // count; for the same reason no more than two threads are ever busy.
  unsigned threads = 0;
  // One more pass for C = X·B (as StreamingPcaOptions). Off for callers that project on
  // another basis anyway, e.g. the encoder's dequantized one.
  bool compute_coefficients = true;
};

struct PcaResult {
  Eigen::VectorXd mean;          // μ, 3F
  Eigen::MatrixXd basis;         // B, 3F × r, orthonormal columns
  Eigen::MatrixXd coefficients;  // C = X·B, V × r (empty without compute_coefficients)
  // λ_i, descending, clamped at 0. Exact routes: all min(V, 3F) eigenvalues (the others are 0).
  // Streaming route (pca/streaming_pca.h): the sketch's r + p leading estimates, lower bounds.
  Eigen::VectorXd spectrum;
  double total_energy = 0.0;         // ‖X‖_F² = Σ_i λ_i, computed directly from X
  PcaRoute route = PcaRoute::kAuto;  // the exact route used (kAuto for the streaming path)

  int rank() const { return static_cast<int>(basis.cols()); }
};

// Exact PCA of a V × 3F trajectory matrix (layout in pca/trajectory_layout.h).
// Errors: kInvalidArgument when T is empty or holds a non-finite value, for an explicit rank
// outside [0, min(V, 3F)], an energy fraction outside [0, 1] or a negative target KG;
// kNumericalFailure if the eigen-solver does not converge; kResourceExhausted if memory runs out.
// Memory beyond T, in doubles: autocorrelation ~4·(3F)² + 2·1024·3F + V·r (T is centred in row
// blocks); Gram ~V·3F + 4·V²; thin SVD ~2·V·3F. Thread-safe (no shared state).
Result<PcaResult> ComputePca(const Eigen::MatrixXd& trajectories, const PcaOptions& options = {});
// The same from row blocks (pca/trajectory_rows.h): with an animation source, the
// autocorrelation route never holds T (the Gram and thin-SVD routes materialize it).
// Bit-identical to the matrix overload on the same values.
Result<PcaResult> ComputePca(const TrajectoryRows& trajectories, const PcaOptions& options = {});

// The energy of the centred trajectories, ‖T − 1·μᵀ‖_F² with μ the mean of all rows (the PCA's
// mean), in total and over the rows with kept[v] != 0 alone: a KG that counts only those rows
// is KG · sqrt(total / kept) at any rank. kept has one entry per row (asserted). Thread-safe.
struct CentredEnergies {
  double total = 0.0;
  double kept = 0.0;
};
CentredEnergies CentredEnergiesOf(const TrajectoryRows& trajectories,
                                  const std::vector<uint8_t>& kept);

// --- Spectrum queries, for rate control. spectrum: λ descending; total_energy: Σ λ (= ‖X‖_F²).
// Residual energy ‖X − X·B_r·B_rᵀ‖_F² = total − Σ_{i<=r} λ_i, clamped at 0. r is clamped to
// [0, spectrum.size()].
double ResidualEnergy(const Eigen::VectorXd& spectrum, double total_energy, int r);
// Σ_{i<=r} λ_i / total (1 when total is 0).
double RetainedEnergyFraction(const Eigen::VectorXd& spectrum, double total_energy, int r);
// KG(r) in percent (0 when total is 0).
double PcaKgError(const Eigen::VectorXd& spectrum, double total_energy, int r);
// KG(r) for r = 0 .. spectrum.size() (size spectrum.size() + 1, non-increasing).
std::vector<double> PcaKgErrorPerRank(const Eigen::VectorXd& spectrum, double total_energy);
// Smallest r in [0, min(spectrum.size(), max_rank)] whose retained fraction reaches `fraction`
// (resp. whose KG(r) is at most `kg_percent`); the upper bound when none does.
// max_rank <= 0 means spectrum.size().
int RankForEnergyFraction(const Eigen::VectorXd& spectrum, double total_energy, double fraction,
                          int max_rank = 0);
int RankForTargetKg(const Eigen::VectorXd& spectrum, double total_energy, double kg_percent,
                    int max_rank = 0);
// Applies a RankChoice to a spectrum (explicit ranks are returned as given, clamped to
// [0, spectrum.size()]).
int ChooseRank(const RankChoice& choice, const Eigen::VectorXd& spectrum, double total_energy);

// Least-squares coefficients of T against a mean and a basis that need not be orthonormal (the
// dequantized ones: pca/basis_shared.h), so that encoder and decoder agree on what C means:
//   C = argmin ‖T − 1·meanᵀ − C·basisᵀ‖_F = (T − 1·meanᵀ) · basis · (basisᵀ·basis)⁻¹.  (V × r)
// Errors: kInvalidArgument when dimensions disagree (T: V × 3F, mean: 3F, basis: 3F × r);
// kNumericalFailure when basisᵀ·basis is not positive definite (linearly dependent columns, e.g.
// a basis vector quantized to zero). Thread-safe.
Result<Eigen::MatrixXd> ProjectOnBasis(const Eigen::MatrixXd& trajectories,
                                       const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis);
Result<Eigen::MatrixXd> ProjectOnBasis(const TrajectoryRows& trajectories,
                                       const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis);

}  // namespace ddc::pca

#endif  // DDC_PCA_TRAJECTORY_PCA_H_
