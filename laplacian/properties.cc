// SPDX-License-Identifier: Apache-2.0
#include "laplacian/properties.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <random>
#include <stdexcept>
#include <string>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::laplacian {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Spectra shift-and-invert operator at shift 0 on top of a SparseSpdSolver factorization.
class InverseOp {
 public:
  using Scalar = double;
  explicit InverseOp(const SparseSpdSolver* solver) : solver_(solver) {}
  Eigen::Index rows() const { return solver_->size(); }
  Eigen::Index cols() const { return solver_->size(); }
  void set_shift(const Scalar&) {}  // the factorization is of N itself (shift 0)
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    const Eigen::MatrixXd in = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    Eigen::MatrixXd out;
    if (!solver_->Solve(in, &out).ok()) {
      throw std::runtime_error("sparse solve failed inside Lanczos");
    }
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = out.col(0);
  }

 private:
  const SparseSpdSolver* solver_;
};

}  // namespace

double SymmetryError(const SpMat& L) {
  const SpMat diff = L - SpMat(L.transpose());
  double worst = 0.0;
  for (Eigen::Index k = 0; k < diff.nonZeros(); ++k) {
    worst = std::max(worst, std::abs(diff.valuePtr()[k]));
  }
  return worst;
}

double UnitSumDeviation(const SpMat& L) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = L;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < rows.outerSize(); ++i) {
    double sum = 0.0;
    bool any = false;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it) {
      if (it.col() == i) continue;
      sum += it.value();
      any = true;
    }
    if (any) worst = std::max(worst, std::abs(sum - 1.0));
  }
  return worst;
}

double ConstantNullSpaceError(const SpMat& L) {
  const Eigen::VectorXd r = L * Eigen::VectorXd::Ones(L.cols());
  return r.size() ? r.lpNorm<Eigen::Infinity>() : 0.0;
}

double LinearPrecisionError(const SpMat& L, const MeshTopology& topology,
                            const Eigen::MatrixXd& positions) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = L;
  double worst = 0.0;
  for (uint32_t i = 0; i < topology.num_vertices(); ++i) {
    if (topology.is_boundary_vertex(i) || topology.is_isolated(i)) continue;
    Eigen::RowVector3d delta = Eigen::RowVector3d::Zero();
    double magnitude = 0.0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it) {
      if (it.col() == static_cast<Eigen::Index>(i)) continue;
      const Eigen::RowVector3d d = positions.row(it.col()) - positions.row(i);
      delta += it.value() * d;
      magnitude += std::abs(it.value()) * d.norm();
    }
    if (magnitude > 0.0) worst = std::max(worst, delta.norm() / magnitude);
  }
  return worst;
}

PlanarMesh MakeJitteredPlane(uint32_t nx, uint32_t ny, double jitter, uint32_t seed) {
  PlanarMesh mesh;
  nx = std::max(nx, 2u);
  ny = std::max(ny, 2u);
  mesh.num_vertices = nx * ny;
  mesh.positions.resize(mesh.num_vertices, 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::bernoulli_distribution flip(0.5);
  // A fixed rotation (axis (1, 2, 3), 0.7 rad) and shift: the plane is in general position.
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(0.3, -1.2, 2.5);
  for (uint32_t j = 0; j < ny; ++j) {
    for (uint32_t i = 0; i < nx; ++i) {
      Eigen::Vector3d p(i, j, 0.0);
      if (i > 0 && j > 0 && i + 1 < nx && j + 1 < ny) {
        p.x() += offset(rng);
        p.y() += offset(rng);
      }
      mesh.positions.row(j * nx + i) = (rotation * p + shift).transpose();
    }
  }
  for (uint32_t j = 0; j + 1 < ny; ++j) {
    for (uint32_t i = 0; i + 1 < nx; ++i) {
      const uint32_t a = j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;
      if (flip(rng)) {
        mesh.triangles.insert(mesh.triangles.end(), {a, b, c, a, c, d});
      } else {
        mesh.triangles.insert(mesh.triangles.end(), {a, b, d, b, c, d});
      }
    }
  }
  return mesh;
}

Result<bool> IsDefiniteModuloConstants(const SpMat& L, const MeshTopology& topology,
                                       SolverBackend backend) {
  const uint32_t V = topology.num_vertices();
  if (L.rows() != V || L.cols() != V) {
    return Status(StatusCode::kInvalidArgument, "operator is not V x V");
  }
  std::vector<int> keep(V, -1);
  int n = 0;
  std::vector<uint8_t> removed(V, 0);
  for (uint32_t r : topology.component_representatives()) removed[r] = 1;
  for (uint32_t v = 0; v < V; ++v) {
    if (!removed[v] && !topology.is_isolated(v)) keep[v] = n++;
  }
  if (n == 0) return true;
  const SpMat sym = -0.5 * (L + SpMat(L.transpose()));
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index col = 0; col < sym.outerSize(); ++col) {
    for (SpMat::InnerIterator it(sym, col); it; ++it) {
      if (keep[it.row()] >= 0 && keep[col] >= 0) {
        triplets.emplace_back(keep[it.row()], keep[col], it.value());
      }
    }
  }
  SpMat reduced(n, n);
  reduced.setFromTriplets(triplets.begin(), triplets.end());
  Result<SparseSpdSolver> solver = SparseSpdSolver::Factor(reduced, backend);
  if (solver.ok()) return true;
  if (solver.status().code() == StatusCode::kNumericalFailure) return false;
  return solver.status();
}

Result<PerturbationResult> NormalMatrixPerturbation(const SpMat& N, double relative_perturbation,
                                                    uint32_t seed, int columns,
                                                    SolverBackend backend) {
  if (N.rows() != N.cols()) return Status(StatusCode::kInvalidArgument, "matrix is not square");
  if (!(relative_perturbation > 0.0) || columns < 1) {
    return Status(StatusCode::kInvalidArgument, "perturbation and columns must be positive");
  }
  DDC_ASSIGN_OR_RETURN(const SparseSpdSolver solver, SparseSpdSolver::Factor(N, backend));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd x(N.rows(), columns), e(N.rows(), columns);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = uniform(rng);
  for (Eigen::Index k = 0; k < e.size(); ++k) e.data()[k] = uniform(rng);
  const Eigen::MatrixXd b = N * x;
  e *= relative_perturbation * b.norm() / e.norm();
  Eigen::MatrixXd x_perturbed;
  DDC_RETURN_IF_ERROR(solver.Solve(b + e, &x_perturbed));
  PerturbationResult out;
  out.delta = (x - x_perturbed).norm() / x.norm();
  out.amplification = out.delta / relative_perturbation;
  return out;
}

Result<ConditionEstimate> EstimateCondition(const SpMat& spd, SolverBackend backend) {
  if (spd.rows() != spd.cols()) return Status(StatusCode::kInvalidArgument, "matrix is not square");
  const Eigen::Index n = spd.rows();
  if (n < 3) return Status(StatusCode::kInvalidArgument, "matrix too small for Lanczos (n < 3)");
  DDC_ASSIGN_OR_RETURN(const SparseSpdSolver solver, SparseSpdSolver::Factor(spd, backend));
  ConditionEstimate out;
  try {
    bool have_max = false, have_min = false;
    for (Eigen::Index ncv = std::min<Eigen::Index>(n, 20); !(have_max && have_min);
         ncv = std::min<Eigen::Index>(n, 4 * ncv)) {
      if (!have_max) {
        Spectra::SparseSymMatProd<double> op(spd);
        Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> eigs(op, 1, ncv);
        eigs.init();
        eigs.compute(Spectra::SortRule::LargestAlge, 2000, 1e-10);
        if (eigs.info() == Spectra::CompInfo::Successful) {
          out.lambda_max = eigs.eigenvalues()[0];
          have_max = true;
        }
      }
      if (!have_min) {
        InverseOp op(&solver);
        Spectra::SymEigsShiftSolver<InverseOp> eigs(op, 1, ncv, 0.0);
        eigs.init();
        eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-10);
        if (eigs.info() == Spectra::CompInfo::Successful) {
          out.lambda_min = eigs.eigenvalues()[0];
          have_min = true;
        }
      }
      if (ncv == n) break;
    }
    if (!have_max || !have_min) {
      return Status(StatusCode::kNumericalFailure, "Lanczos did not converge");
    }
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in Lanczos");
  } catch (const std::exception& e) {
    return Status(StatusCode::kNumericalFailure, std::string("Lanczos failed: ") + e.what());
  }
  if (!(out.lambda_min > 0.0)) {
    return Status(StatusCode::kNumericalFailure, "smallest eigenvalue is not positive");
  }
  out.condition = out.lambda_max / out.lambda_min;
  return out;
}

}  // namespace ddc::laplacian
