// SPDX-License-Identifier: Apache-2.0
#include "pca/trajectory_pca.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <new>
#include <string>

#include "base/parallel.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "pca/pca_internal.h"
#include "pca/trajectory_rows.h"

namespace ddc::pca {
namespace internal {

void NormalizeSigns(Eigen::MatrixXd* basis) {
  for (Eigen::Index j = 0; j < basis->cols(); ++j) {
    const auto column = basis->col(j);
    const double largest = column.cwiseAbs().maxCoeff();
    // Entries within a relative 1e-6 of the largest count as ties (symmetric data has exact
    // ties, which rounding would otherwise break differently on every route): the first wins.
    for (Eigen::Index i = 0; i < column.size(); ++i) {
      if (std::abs(column[i]) >= largest * (1.0 - kSignTieTolerance)) {
        if (column[i] < 0.0) basis->col(j) = -basis->col(j);
        break;
      }
    }
  }
}

Eigen::MatrixXd OrthonormalColumns(const Eigen::MatrixXd& m) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(m.rows(), m.cols());
  // Make diag(R) >= 0, so that column j of Q is the normalized part of m's column j that is
  // orthogonal to the columns before it (Gram–Schmidt's answer), not its negative.
  const auto& r = qr.matrixQR();
  for (Eigen::Index j = 0; j < m.cols() && j < m.rows(); ++j) {
    if (r(j, j) < 0.0) q.col(j) = -q.col(j);
  }
  return q;
}

Eigen::MatrixXd CentredTimesBasis(const TrajectoryRows& trajectories, const Eigen::VectorXd& mean,
                                  const Eigen::MatrixXd& basis, unsigned threads) {
  const Eigen::Index num_vertices = trajectories.rows();
  Eigen::MatrixXd product(num_vertices, basis.cols());
  // Rank 0 (a motionless animation): nothing to compute, and the blocks below would offset a
  // null data pointer (UB; found by roundtrip_fuzzer).
  if (basis.cols() == 0) return product;
  const Eigen::Index half = num_vertices / 2;
  // Rows are processed in blocks, so that no V × 3F centred copy is ever made.
  auto rows = [&](Eigen::Index begin, Eigen::Index end) {
    ForEachCentredRowBlock(trajectories, begin, end, mean,
                           [&](Eigen::Index b, const Eigen::MatrixXd& centred) {
                             product.middleRows(b, centred.rows()).noalias() = centred * basis;
                           });
  };
  RunTwo(
      threads, [&] { rows(0, half); }, [&] { rows(half, num_vertices); });
  return product;
}

}  // namespace internal

namespace {

Status CheckRankChoice(const RankChoice& choice, Eigen::Index max_rank) {
  switch (choice.rule) {
    case RankChoice::Rule::kExplicit:
      if (choice.rank < 0 || choice.rank > max_rank) {
        return InvalidArgument("rank " + std::to_string(choice.rank) + " outside [0, " +
                               std::to_string(max_rank) + "]");
      }
      return OkStatus();
    case RankChoice::Rule::kEnergyFraction:
      if (!(choice.energy_fraction >= 0.0 && choice.energy_fraction <= 1.0)) {
        return InvalidArgument("energy fraction " + std::to_string(choice.energy_fraction) +
                               " outside [0, 1]");
      }
      return OkStatus();
    case RankChoice::Rule::kTargetKg:
      if (!(choice.target_kg >= 0.0) || !std::isfinite(choice.target_kg)) {
        return InvalidArgument("target KG " + std::to_string(choice.target_kg) + " is not >= 0");
      }
      return OkStatus();
  }
  return InvalidArgument("unknown rank rule");
}

// Lower triangle of A = XᵀX (3F × 3F) and ‖X‖_F², X = T − 1·μᵀ, without a centred copy of T: each
// half of the rows is centred block by block (kTrajectoryBlockRows rows) and accumulated by a
// symmetric rank update; the halves' sums are added in a fixed order, so the result does not depend
// on the thread count.
Eigen::MatrixXd Autocorrelation(const TrajectoryRows& trajectories, const Eigen::VectorXd& mean,
                                unsigned threads, double* total_energy) {
  const Eigen::Index n = trajectories.cols();
  const Eigen::Index num_vertices = trajectories.rows();
  const Eigen::Index half = num_vertices / 2;
  Eigen::MatrixXd first = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd second = Eigen::MatrixXd::Zero(n, n);
  double first_energy = 0.0, second_energy = 0.0;
  auto rows = [&](Eigen::Index begin, Eigen::Index end, Eigen::MatrixXd* a, double* energy) {
    ForEachCentredRowBlock(trajectories, begin, end, mean,
                           [&](Eigen::Index, const Eigen::MatrixXd& centred) {
                             *energy += centred.squaredNorm();
                             a->selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
                           });
  };
  RunTwo(
      threads, [&] { rows(0, half, &first, &first_energy); },
      [&] { rows(half, num_vertices, &second, &second_energy); });
  first.triangularView<Eigen::Lower>() += second;
  *total_energy = first_energy + second_energy;
  return first;
}

// Lower triangle of G = X·Xᵀ (V × V) for a centred X: columns split in two halves.
Eigen::MatrixXd Gram(const Eigen::MatrixXd& centred, unsigned threads) {
  const Eigen::Index n = centred.rows();
  const Eigen::Index half = centred.cols() / 2;
  Eigen::MatrixXd first = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd second = Eigen::MatrixXd::Zero(n, n);
  RunTwo(
      threads, [&] { first.selfadjointView<Eigen::Lower>().rankUpdate(centred.leftCols(half)); },
      [&] {
        second.selfadjointView<Eigen::Lower>().rankUpdate(centred.rightCols(centred.cols() - half));
      });
  first.triangularView<Eigen::Lower>() += second;
  return first;
}

// Eigen-decomposition of a symmetric matrix given by its lower triangle; eigenvalues descending
// (clamped at 0) and the matching eigenvectors.
Status SymmetricEigen(const Eigen::MatrixXd& lower, Eigen::VectorXd* values,
                      Eigen::MatrixXd* vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(lower, Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success) {
    return Status(StatusCode::kNumericalFailure, "symmetric eigen-solver did not converge");
  }
  *values = solver.eigenvalues().reverse().cwiseMax(0.0);
  *vectors = solver.eigenvectors().rowwise().reverse();
  return OkStatus();
}

Result<PcaResult> ComputePcaImpl(const TrajectoryRows& trajectories, const PcaOptions& options) {
  const Eigen::Index num_vertices = trajectories.rows();
  const Eigen::Index width = trajectories.cols();
  if (num_vertices == 0 || width == 0) return InvalidArgument("empty trajectory matrix");
  const Eigen::Index max_rank = std::min(num_vertices, width);
  DDC_RETURN_IF_ERROR(CheckRankChoice(options.rank, max_rank));

  PcaResult result;
  result.route = options.route;
  if (result.route == PcaRoute::kAuto) {
    result.route = width <= num_vertices ? PcaRoute::kAutocorrelation : PcaRoute::kGram;
  }
  bool all_finite = true;
  result.mean = MeanTrajectory(trajectories, &all_finite);
  if (!all_finite) return InvalidArgument("trajectory matrix holds a non-finite value");

  Eigen::MatrixXd centred;  // X, only for the routes that need it whole
  Eigen::MatrixXd vectors;  // route-specific eigenvectors
  switch (result.route) {
    case PcaRoute::kAutocorrelation: {
      const Eigen::MatrixXd a =
          Autocorrelation(trajectories, result.mean, options.threads, &result.total_energy);
      DDC_RETURN_IF_ERROR(SymmetricEigen(a, &result.spectrum, &vectors));
      break;
    }
    case PcaRoute::kGram: {
      DDC_ASSIGN_OR_RETURN(centred, trajectories.Materialize());
      centred.rowwise() -= result.mean.transpose();
      result.total_energy = centred.squaredNorm();
      const Eigen::MatrixXd g = Gram(centred, options.threads);
      DDC_RETURN_IF_ERROR(SymmetricEigen(g, &result.spectrum, &vectors));
      break;
    }
    case PcaRoute::kThinSvd: {
      DDC_ASSIGN_OR_RETURN(centred, trajectories.Materialize());
      centred.rowwise() -= result.mean.transpose();
      result.total_energy = centred.squaredNorm();
      Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
      if (svd.info() != Eigen::Success) {
        return Status(StatusCode::kNumericalFailure, "thin SVD did not converge");
      }
      result.spectrum = svd.singularValues().cwiseAbs2();
      vectors = svd.matrixV();
      break;
    }
    case PcaRoute::kAuto:
      break;
  }
  // A forced route may produce more eigenvalues than min(V, 3F); the extra ones are zero.
  if (result.spectrum.size() > max_rank) {
    result.spectrum.conservativeResize(max_rank);
    vectors.conservativeResize(Eigen::NoChange, max_rank);
  }
  const int r = ChooseRank(options.rank, result.spectrum, result.total_energy);

  if (result.route == PcaRoute::kGram) {
    // Right singular vectors from left ones: Xᵀ·u_i = σ_i·v_i. Orthonormalizing (instead of
    // dividing by σ_i) keeps BᵀB = I to rounding even for tiny or zero σ_i.
    Eigen::MatrixXd raw(width, r);
    raw.noalias() = centred.transpose() * vectors.leftCols(r);
    result.basis = internal::OrthonormalColumns(raw);
  } else {
    result.basis = vectors.leftCols(r);
  }
  internal::NormalizeSigns(&result.basis);
  centred.resize(0, 0);  // free before the product (C is computed from T in row blocks)
  if (options.compute_coefficients) {
    result.coefficients =
        internal::CentredTimesBasis(trajectories, result.mean, result.basis, options.threads);
  }
  return result;
}

}  // namespace

Result<PcaResult> ComputePca(const Eigen::MatrixXd& trajectories, const PcaOptions& options) {
  return ComputePca(TrajectoryRows::OfMatrix(trajectories), options);
}

Result<PcaResult> ComputePca(const TrajectoryRows& trajectories, const PcaOptions& options) {
  try {
    return ComputePcaImpl(trajectories, options);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in trajectory PCA");
  }
}

CentredEnergies CentredEnergiesOf(const TrajectoryRows& trajectories,
                                  const std::vector<uint8_t>& kept) {
  assert(kept.size() == static_cast<size_t>(trajectories.rows()));
  bool finite = true;
  const Eigen::VectorXd mean = MeanTrajectory(trajectories, &finite);
  CentredEnergies energies;
  ForEachCentredRowBlock(trajectories, 0, trajectories.rows(), mean,
                         [&](Eigen::Index first, const Eigen::MatrixXd& block) {
                           for (Eigen::Index i = 0; i < block.rows(); ++i) {
                             const double e = block.row(i).squaredNorm();
                             energies.total += e;
                             if (kept[static_cast<size_t>(first + i)]) energies.kept += e;
                           }
                         });
  return energies;
}

double ResidualEnergy(const Eigen::VectorXd& spectrum, double total_energy, int r) {
  r = std::clamp<int>(r, 0, static_cast<int>(spectrum.size()));
  return std::max(0.0, total_energy - spectrum.head(r).sum());
}

double RetainedEnergyFraction(const Eigen::VectorXd& spectrum, double total_energy, int r) {
  if (total_energy <= 0.0) return 1.0;
  return 1.0 - ResidualEnergy(spectrum, total_energy, r) / total_energy;
}

double PcaKgError(const Eigen::VectorXd& spectrum, double total_energy, int r) {
  if (total_energy <= 0.0) return 0.0;
  return 100.0 * std::sqrt(ResidualEnergy(spectrum, total_energy, r) / total_energy);
}

std::vector<double> PcaKgErrorPerRank(const Eigen::VectorXd& spectrum, double total_energy) {
  std::vector<double> kg(static_cast<size_t>(spectrum.size()) + 1);
  double retained = 0.0;
  for (size_t r = 0; r < kg.size(); ++r) {
    if (r > 0) retained += spectrum[static_cast<Eigen::Index>(r) - 1];
    kg[r] = total_energy <= 0.0
                ? 0.0
                : 100.0 * std::sqrt(std::max(0.0, total_energy - retained) / total_energy);
  }
  // Rounding cannot make a sum of non-negative terms decrease, but keep the promise explicit.
  for (size_t r = 1; r < kg.size(); ++r) kg[r] = std::min(kg[r], kg[r - 1]);
  return kg;
}

namespace {
int UpperRank(const Eigen::VectorXd& spectrum, int max_rank) {
  const int n = static_cast<int>(spectrum.size());
  return max_rank > 0 ? std::min(n, max_rank) : n;
}
}  // namespace

int RankForEnergyFraction(const Eigen::VectorXd& spectrum, double total_energy, double fraction,
                          int max_rank) {
  const int upper = UpperRank(spectrum, max_rank);
  if (total_energy <= 0.0) return 0;
  double retained = 0.0;
  for (int r = 0; r < upper; ++r) {
    if (retained >= fraction * total_energy) return r;
    retained += spectrum[r];
  }
  return upper;
}

int RankForTargetKg(const Eigen::VectorXd& spectrum, double total_energy, double kg_percent,
                    int max_rank) {
  const int upper = UpperRank(spectrum, max_rank);
  const std::vector<double> kg = PcaKgErrorPerRank(spectrum, total_energy);
  for (int r = 0; r < upper; ++r) {
    if (kg[r] <= kg_percent) return r;
  }
  return upper;
}

int ChooseRank(const RankChoice& choice, const Eigen::VectorXd& spectrum, double total_energy) {
  switch (choice.rule) {
    case RankChoice::Rule::kExplicit:
      return std::clamp<int>(choice.rank, 0, static_cast<int>(spectrum.size()));
    case RankChoice::Rule::kEnergyFraction:
      return RankForEnergyFraction(spectrum, total_energy, choice.energy_fraction, choice.max_rank);
    case RankChoice::Rule::kTargetKg:
      return RankForTargetKg(spectrum, total_energy, choice.target_kg, choice.max_rank);
  }
  return 0;
}

namespace internal {

Result<Eigen::MatrixXd> SolveAgainstGram(const Eigen::MatrixXd& basis, Eigen::MatrixXd product) {
  if (basis.cols() == 0) return product;
  const Eigen::MatrixXd gram = basis.transpose() * basis;
  const Eigen::LLT<Eigen::MatrixXd> llt(gram);
  if (llt.info() != Eigen::Success) {
    return Status(StatusCode::kNumericalFailure,
                  "basis columns are linearly dependent (basis^T basis not positive definite)");
  }
  // C = P·G⁻¹ = (G⁻¹·Pᵀ)ᵀ, G symmetric: solved in place on a transposed view of P, so the
  // V × r result takes no second and third V × r buffer.
  Eigen::Transpose<Eigen::MatrixXd> coefficients_transposed = product.transpose();
  llt.solveInPlace(coefficients_transposed);
  return product;
}

}  // namespace internal

Result<Eigen::MatrixXd> ProjectOnBasis(const Eigen::MatrixXd& trajectories,
                                       const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis) {
  return ProjectOnBasis(TrajectoryRows::OfMatrix(trajectories), mean, basis);
}

Result<Eigen::MatrixXd> ProjectOnBasis(const TrajectoryRows& trajectories,
                                       const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis) {
  if (trajectories.cols() != mean.size() || basis.rows() != mean.size()) {
    return InvalidArgument(
        "ProjectOnBasis: trajectories are " + std::to_string(trajectories.rows()) + " x " +
        std::to_string(trajectories.cols()) + ", mean has " + std::to_string(mean.size()) +
        " entries, basis " + std::to_string(basis.rows()) + " rows");
  }
  try {
    Eigen::MatrixXd product = internal::CentredTimesBasis(trajectories, mean, basis, /*threads=*/0);
    return internal::SolveAgainstGram(basis, std::move(product));
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in ProjectOnBasis");
  }
}

}  // namespace ddc::pca
