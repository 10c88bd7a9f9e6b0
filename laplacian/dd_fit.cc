// SPDX-License-Identifier: Apache-2.0
#include "laplacian/dd_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Householder>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "base/status_macros.h"
#include "laplacian/dd_constraints.h"
#include "laplacian/dd_projected_cg.h"
#include "laplacian/operators.h"

namespace ddc::laplacian {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

Status ValidateInputs(const MeshTopology& topology, const Eigen::MatrixXd& data,
                      const DdFitOptions& options) {
  if (data.rows() != topology.num_vertices() || data.cols() < 1) {
    return InvalidArgument("data is " + std::to_string(data.rows()) + "x" +
                           std::to_string(data.cols()) + ", expected " +
                           std::to_string(topology.num_vertices()) + "xk with k >= 1");
  }
  if (!data.allFinite()) return InvalidArgument("data contain a non-finite value");
  if (!(options.ridge >= 0.0) || !std::isfinite(options.ridge)) {
    return InvalidArgument("ridge must be finite and >= 0");
  }
  if (!(options.lambda >= 0.0) || !std::isfinite(options.lambda)) {
    return InvalidArgument("lambda must be finite and >= 0");
  }
  if (options.lambda > 0.0 && options.reference != nullptr &&
      (options.reference->rows() != topology.num_vertices() ||
       options.reference->cols() != topology.num_vertices())) {
    return InvalidArgument("reference operator is not V x V");
  }
  if (!(options.tolerance > 0.0)) return InvalidArgument("tolerance must be > 0");
  // Eigen's int storage index bounds the Hessian's non-zeros.
  if (internal::DataHessianLowerEntries(topology) >
      static_cast<size_t>(std::numeric_limits<int>::max() / 2)) {
    return Status(StatusCode::kResourceExhausted, "mesh too large for the DD fit's index type");
  }
  return OkStatus();
}

// s and |C - mean|_F^2 of the column-centred data, without a centred copy: the fit's
// Hessian takes differences c_j - c_i, which the centring does not change.
struct DataScale {
  double scale = 1.0;
  double centered_norm2 = 0.0;
};

DataScale ScaleOf(const MeshTopology& topology, const Eigen::MatrixXd& data) {
  DataScale p;
  const Eigen::RowVectorXd mean = data.colwise().mean();
  Eigen::VectorXd row_norm2(data.rows());
  for (Eigen::Index i = 0; i < data.rows(); ++i) row_norm2[i] = (data.row(i) - mean).squaredNorm();
  p.centered_norm2 = row_norm2.sum();
  double s = 0.0;
  for (const auto& [i, j] : topology.edges()) s += row_norm2[i] + row_norm2[j];
  s = topology.num_edges() > 0 ? s / topology.num_edges() : 0.0;
  p.scale = (s > 0.0 && std::isfinite(s)) ? s : 1.0;
  return p;
}

// Per-slot reference weights: the reference operator's, or Tutte's.
Result<std::vector<double>> ReferenceSlots(const MeshTopology& topology,
                                           const DdFitOptions& options) {
  if (options.reference != nullptr) return SlotWeights(topology, *options.reference);
  std::vector<double> w(topology.ring_neighbors().size());
  const auto& off = topology.ring_offsets();
  for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) w[s] = 1.0 / topology.degree(v);
  }
  return w;
}

struct Attempt {
  Eigen::VectorXd w;
  double rcond = 0.0;
  int iterations = 0;
};

// Number of endpoints edges a and b share: (GᵀG)(a, b) for the unit-sum constraint matrix G
// (one row per vertex, a 1 for each incident edge).
double SharedEndpoints(const MeshTopology& topology, Eigen::Index a, Eigen::Index b) {
  const auto& ea = topology.edge(static_cast<uint32_t>(a));
  const auto& eb = topology.edge(static_cast<uint32_t>(b));
  return static_cast<double>((ea[0] == eb[0]) + (ea[0] == eb[1]) + (ea[1] == eb[0]) +
                             (ea[1] == eb[1]));
}

// One solve of the KKT system for a fixed ridge, by the augmented Schur-complement CG.
// hessian_lower: the data term's Hessian, lower triangle; shift: the ridge added to its
// diagonal (normalized units); g: the linear term. The augmented matrix H + γ·GᵀG is made in one
// copy of hessian_lower, in place: GᵀG's pattern (edges sharing a vertex) is the data Hessian's,
// and the values are those of (H + shift·I) + γ·GᵀG evaluated as sparse sums would, so the fit is
// the same as with separate matrices, at a third of their memory. The copy dies once factored.
Result<Attempt> SolveSchurCg(const MeshTopology& topology, const internal::UnitSumConstraints& c,
                             const SpMat& hessian_lower, double shift, const Eigen::VectorXd& g,
                             const DdFitOptions& options) {
  SpMat h_aug = hessian_lower;
  h_aug.makeCompressed();
  // Row sums of |H| from its lower triangle: an off-diagonal entry counts in its row and in
  // its column's row.
  Eigen::VectorXd abs_row_sums = Eigen::VectorXd::Zero(h_aug.rows());
  for (Eigen::Index col = 0; col < h_aug.outerSize(); ++col) {
    for (SpMat::InnerIterator it(h_aug, col); it; ++it) {
      if (it.row() == col) it.valueRef() += shift;
      abs_row_sums[it.row()] += std::abs(it.value());
      if (it.row() != col) abs_row_sums[col] += std::abs(it.value());
    }
  }
  double norm_inf = h_aug.rows() > 0 ? abs_row_sums.maxCoeff() : 0.0;
  abs_row_sums = Eigen::VectorXd();
  if (!(norm_inf > 0.0)) norm_inf = 1.0;
  const double gamma = 10.0 * norm_inf;
  for (Eigen::Index col = 0; col < h_aug.outerSize(); ++col) {
    for (SpMat::InnerIterator it(h_aug, col); it; ++it) {
      const double shared = SharedEndpoints(topology, it.row(), col);
      if (shared > 0.0) it.valueRef() += gamma * shared;
    }
  }
  Result<SparseSpdSolver> factored =
      SparseSpdSolver::Factor(h_aug, options.backend, options.min_rcond);
  h_aug = SpMat();
  DDC_ASSIGN_OR_RETURN(SparseSpdSolver solver, std::move(factored));
  Attempt out;
  out.rcond = solver.ReciprocalConditionEstimate();
  Eigen::MatrixXd rhs = g + gamma * internal::ApplyGt(topology, c, Eigen::VectorXd::Ones(c.rows()));
  Eigen::MatrixXd sol;
  DDC_RETURN_IF_ERROR(solver.Solve(rhs, &sol));
  Eigen::VectorXd w = sol.col(0);

  // Refinement passes: CG on S delta = G w - 1, S = G H_g^-1 G^T; w -= H_g^-1 G^T delta.
  const double stop = 0.1 * options.tolerance;
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::VectorXd r = internal::ApplyG(topology, c, w) - Eigen::VectorXd::Ones(c.rows());
    if (r.lpNorm<Eigen::Infinity>() <= stop) break;
    Eigen::VectorXd p = r;
    Eigen::VectorXd dw = Eigen::VectorXd::Zero(w.size());
    double rr = r.squaredNorm();
    for (int it = 0; it < options.max_cg_iterations; ++it) {
      DDC_RETURN_IF_ERROR(solver.Solve(internal::ApplyGt(topology, c, p), &sol));
      const Eigen::VectorXd q = internal::ApplyG(topology, c, sol.col(0));
      const double pq = p.dot(q);
      ++out.iterations;
      if (!(pq > 0.0)) break;
      const double alpha = rr / pq;
      dw.noalias() -= alpha * sol.col(0);
      r.noalias() -= alpha * q;
      if (r.lpNorm<Eigen::Infinity>() <= stop) break;
      const double rr_next = r.squaredNorm();
      p = r + (rr_next / rr) * p;
      rr = rr_next;
    }
    w += dw;
  }
  if (!w.allFinite())
    return Status(StatusCode::kNumericalFailure, "DD fit produced non-finite weights");
  const double err = internal::MaxUnitSumError(topology, c, w);
  if (!(err <= options.tolerance)) {
    return Status(StatusCode::kNumericalFailure,
                  "DD fit: unit sums reached only " + std::to_string(err));
  }
  out.w = std::move(w);
  return out;
}

// One solve of the full KKT matrix by sparse LU, with two steps of iterative refinement.
Result<Attempt> SolveSparseLu(const MeshTopology& topology, const internal::UnitSumConstraints& c,
                              const SpMat& hessian_lower, double shift, const Eigen::VectorXd& g,
                              const DdFitOptions& options) {
  const Eigen::Index E = topology.num_edges();
  const Eigen::Index R = c.rows();
  std::vector<Triplet> triplets;
  triplets.reserve(2 * static_cast<size_t>(hessian_lower.nonZeros()) + 4 * static_cast<size_t>(E));
  for (Eigen::Index col = 0; col < hessian_lower.outerSize(); ++col) {
    for (SpMat::InnerIterator it(hessian_lower, col); it; ++it) {
      if (it.row() == col) {
        triplets.emplace_back(col, col, it.value() + shift);
      } else {
        triplets.emplace_back(it.row(), col, it.value());
        triplets.emplace_back(col, it.row(), it.value());
      }
    }
  }
  for (uint32_t e = 0; e < E; ++e) {
    for (int k = 0; k < 2; ++k) {
      const Eigen::Index row = E + c.row_of_vertex[topology.edge(e)[k]];
      triplets.emplace_back(row, e, 1.0);
      triplets.emplace_back(e, row, 1.0);
    }
  }
  SpMat kkt(E + R, E + R);
  kkt.setFromTriplets(triplets.begin(), triplets.end());
  kkt.makeCompressed();
  Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(kkt);
  lu.factorize(kkt);
  if (lu.info() != Eigen::Success) {
    return Status(StatusCode::kNumericalFailure, "KKT matrix is singular (SparseLU)");
  }
  Eigen::VectorXd rhs(E + R);
  rhs.head(E) = g;
  rhs.tail(R).setOnes();
  Eigen::VectorXd x = lu.solve(rhs);
  Attempt out;
  for (int step = 0; step < 2; ++step) {
    const Eigen::VectorXd res = rhs - kkt * x;
    x += lu.solve(res);
    ++out.iterations;
  }
  out.w = x.head(E);
  if (!out.w.allFinite())
    return Status(StatusCode::kNumericalFailure, "SparseLU: non-finite weights");
  const double err = internal::MaxUnitSumError(topology, c, out.w);
  if (!(err <= options.tolerance)) {
    return Status(StatusCode::kNumericalFailure,
                  "DD fit (SparseLU): unit sums reached only " + std::to_string(err));
  }
  return out;
}

// The memory-lean method (dd_projected_cg.h), started from the Tutte-like w0.
Result<Attempt> SolveProjected(const MeshTopology& topology, const internal::UnitSumConstraints& c,
                               const SpMat& hessian_lower, double shift, const Eigen::VectorXd& g,
                               const Eigen::VectorXd& start, const DdFitOptions& options) {
  internal::ProjectedCgOptions cg;
  cg.max_iterations = options.max_projected_cg_iterations;
  cg.unit_sum_tolerance = options.tolerance;
  cg.backend = options.backend;
  DDC_ASSIGN_OR_RETURN(internal::ProjectedCgSolution solution,
                       internal::SolveProjectedCg(topology, c, hessian_lower, shift, g, start, cg));
  Attempt out;
  out.w = std::move(solution.w);
  out.iterations = solution.iterations;
  return out;
}

double UnitSumErrorOfSlots(const MeshTopology& topology, const std::vector<double>& w) {
  double worst = 0.0;
  const auto& off = topology.ring_offsets();
  for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
    if (off[v] == off[v + 1]) continue;
    double sum = 0.0;
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) sum += w[s];
    worst = std::max(worst, std::abs(sum - 1.0));
  }
  return worst;
}

}  // namespace

double DdDataResidual(const SpMat& L, const Eigen::MatrixXd& data) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = L;
  double total = 0.0;
  Eigen::RowVectorXd acc(data.cols());
  for (Eigen::Index i = 0; i < rows.outerSize(); ++i) {
    acc = -data.row(i);
    bool any = false;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it) {
      if (it.col() == i) continue;
      acc += it.value() * data.row(it.col());
      any = true;
    }
    if (any) total += acc.squaredNorm();
  }
  return total;
}

Result<DdFit> FitSymmetricDd(const MeshTopology& topology, const Eigen::MatrixXd& data,
                             const DdFitOptions& options) {
  DDC_RETURN_IF_ERROR(ValidateInputs(topology, data, options));
  try {
    const uint32_t E = topology.num_edges();
    DdFit fit;
    const DataScale prep = ScaleOf(topology, data);
    fit.scale = prep.scale;
    const internal::UnitSumConstraints c = internal::UnitSumConstraints::Of(topology);

    // Linear term direction: rho w0 + lambda r (normalized units, s = 1).
    Eigen::VectorXd w0(E), ref = Eigen::VectorXd::Zero(E);
    for (uint32_t e = 0; e < E; ++e) {
      w0[e] = 0.5 * (1.0 / topology.degree(topology.edge(e)[0]) +
                     1.0 / topology.degree(topology.edge(e)[1]));
    }
    if (options.lambda > 0.0) {
      DDC_ASSIGN_OR_RETURN(const std::vector<double> slots, ReferenceSlots(topology, options));
      for (uint32_t e = 0; e < E; ++e) {
        ref[e] = 0.5 * (slots[topology.edge_slots(e)[0]] + slots[topology.edge_slots(e)[1]]);
      }
    }

    Eigen::VectorXd w = Eigen::VectorXd::Zero(E);
    if (E > 0) {
      const SpMat hessian_lower = internal::DataHessianLower(topology, data, prep.scale);
      double rho = options.ridge;
      for (;;) {
        const double shift = rho + options.lambda;
        const Eigen::VectorXd g = rho * w0 + options.lambda * ref;
        Result<Attempt> attempt = Status(StatusCode::kInternal, "no KKT method");
        const bool projected = options.method == DdKktMethod::kProjectedCg ||
                               (options.method == DdKktMethod::kAuto && shift > 0.0);
        if (projected) {
          attempt = SolveProjected(topology, c, hessian_lower, shift, g, w0, options);
        }
        const bool fall_back =
            options.method == DdKktMethod::kAuto &&
            (!projected || attempt.status().code() == StatusCode::kNumericalFailure);
        if (options.method == DdKktMethod::kSchurCg || fall_back) {
          attempt = SolveSchurCg(topology, c, hessian_lower, shift, g, options);
        } else if (options.method == DdKktMethod::kSparseLu) {
          attempt = SolveSparseLu(topology, c, hessian_lower, shift, g, options);
        }
        if (attempt.ok()) {
          w = attempt.value().w;
          fit.rcond = attempt.value().rcond;
          fit.iterations = attempt.value().iterations;
          break;
        }
        if (attempt.status().code() != StatusCode::kNumericalFailure || !options.auto_ridge) {
          return attempt.status();
        }
        rho = std::max(10.0 * rho, kAutoRidgeStart);
        if (rho > kAutoRidgeMax) {
          return Status(StatusCode::kNumericalFailure, "DD fit stays singular up to ridge " +
                                                           std::to_string(kAutoRidgeMax) + ": " +
                                                           attempt.status().message());
        }
        fit.ridge_raised = true;
      }
      fit.ridge_used = rho;
    } else {
      fit.ridge_used = options.ridge;
    }

    fit.edge_weights.assign(w.data(), w.data() + w.size());
    DDC_ASSIGN_OR_RETURN(fit.laplacian, AssembleSymmetric(topology, fit.edge_weights));
    fit.max_unit_sum_error = E > 0 ? internal::MaxUnitSumError(topology, c, w) : 0.0;
    fit.residual = DdDataResidual(fit.laplacian, data);
    fit.relative_residual =
        prep.centered_norm2 > 0.0 ? std::sqrt(fit.residual / prep.centered_norm2) : 0.0;
    return fit;
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in the DD fit");
  }
}

Result<DdAsymmetricFit> FitAsymmetricDd(const MeshTopology& topology, const Eigen::MatrixXd& data,
                                        const DdFitOptions& options) {
  DDC_RETURN_IF_ERROR(ValidateInputs(topology, data, options));
  try {
    DdAsymmetricFit fit;
    const DataScale prep = ScaleOf(topology, data);
    fit.scale = prep.scale;
    const double inv_sqrt_scale = 1.0 / std::sqrt(prep.scale);
    std::vector<double> ref;
    if (options.lambda > 0.0) {
      DDC_ASSIGN_OR_RETURN(ref, ReferenceSlots(topology, options));
    }
    // Per-vertex ridges in normalized units (s_a / s = 1/2).
    const double rho = 0.5 * options.ridge;
    const double lambda = 0.5 * options.lambda;
    const auto& off = topology.ring_offsets();
    const auto& nbr = topology.ring_neighbors();
    fit.slot_weights.assign(nbr.size(), 0.0);
    Eigen::MatrixXd d, z, a;
    Eigen::VectorXd w0, y, b;
    for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
      const uint32_t deg = topology.degree(v);
      if (deg == 0) continue;
      if (deg == 1) {
        fit.slot_weights[off[v]] = 1.0;
        continue;
      }
      d.resize(data.cols(), deg);
      for (uint32_t k = 0; k < deg; ++k)
        d.col(k) = (data.row(nbr[off[v] + k]) - data.row(v)).transpose() * inv_sqrt_scale;
      // Orthonormal basis of the plane sum(w) = 0: the last deg - 1 columns of the
      // Householder Q of the all-ones vector.
      const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(deg, 1);
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(ones);
      const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(deg, deg);
      z = q.rightCols(deg - 1);
      w0 = Eigen::VectorXd::Constant(deg, 1.0 / deg);
      const Eigen::MatrixXd dz = d * z;
      a.noalias() = dz.transpose() * dz;
      a.diagonal().array() += rho + lambda;
      // Gradient of the objective at w0 projected into the plane (up to a factor 2).
      b = -(dz.transpose() * (d * w0));
      if (lambda > 0.0) {
        Eigen::VectorXd r(deg);
        for (uint32_t k = 0; k < deg; ++k) r[k] = ref[off[v] + k];
        b -= lambda * (z.transpose() * (w0 - r));
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
      const Eigen::VectorXd& lam = eig.eigenvalues();
      const double lam_max = lam.cwiseAbs().maxCoeff();
      const double cutoff = 1e-12 * lam_max;
      const Eigen::VectorXd proj = eig.eigenvectors().transpose() * b;
      Eigen::VectorXd coef = Eigen::VectorXd::Zero(deg - 1);
      bool deficient = false;
      for (uint32_t k = 0; k + 1 < deg; ++k) {
        if (lam[k] > cutoff && lam[k] > 0.0) {
          coef[k] = proj[k] / lam[k];
        } else {
          deficient = true;
        }
      }
      if (deficient) ++fit.rank_deficient_vertices;
      y = eig.eigenvectors() * coef;
      Eigen::VectorXd w = w0 + z * y;
      // Exact unit sum up to one rounding: spread the (tiny) defect evenly.
      w.array() += (1.0 - w.sum()) / deg;
      for (uint32_t k = 0; k < deg; ++k) fit.slot_weights[off[v] + k] = w[k];
    }
    for (double wv : fit.slot_weights) {
      if (!std::isfinite(wv)) return Status(StatusCode::kNumericalFailure, "non-finite DD weight");
    }
    DDC_ASSIGN_OR_RETURN(fit.laplacian, AssembleAsymmetric(topology, fit.slot_weights));
    fit.max_unit_sum_error = UnitSumErrorOfSlots(topology, fit.slot_weights);
    fit.residual = DdDataResidual(fit.laplacian, data);
    fit.relative_residual =
        prep.centered_norm2 > 0.0 ? std::sqrt(fit.residual / prep.centered_norm2) : 0.0;
    return fit;
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in the DD fit");
  }
}

}  // namespace ddc::laplacian
