// SPDX-License-Identifier: Apache-2.0
#include "laplacian/sparse_solver.h"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "base/status_macros.h"

#ifdef DDC_WITH_CHOLMOD
#include <suitesparse/cholmod.h>
#endif

namespace ddc::laplacian {
namespace {

// Compressed, and no entry above the diagonal (rows sorted within each column).
bool IsCompressedLowerTriangle(const Eigen::SparseMatrix<double>& m) {
  if (!m.isCompressed()) return false;
  for (Eigen::Index col = 0; col < m.outerSize(); ++col) {
    const int begin = m.outerIndexPtr()[col];
    if (begin < m.outerIndexPtr()[col + 1] && m.innerIndexPtr()[begin] < col) return false;
  }
  return true;
}

#ifdef DDC_WITH_CHOLMOD
// Matrices at least this large are ordered by METIS alone (see Factor).
constexpr Eigen::Index kMetisOnlyMinSize = 250000;
#endif

Status NotPositiveDefinite(const std::string& detail) {
  return Status(StatusCode::kNumericalFailure, "matrix is not positive definite: " + detail);
}

}  // namespace

bool CholmodAvailable() {
#ifdef DDC_WITH_CHOLMOD
  return true;
#else
  return false;
#endif
}

SolverBackend DefaultSolverBackend() {
  return CholmodAvailable() ? SolverBackend::kCholmod : SolverBackend::kEigenLdlt;
}

const char* SolverBackendName(SolverBackend backend) {
  switch (backend) {
    case SolverBackend::kDefault:
      return "default";
    case SolverBackend::kCholmod:
      return "cholmod";
    case SolverBackend::kEigenLdlt:
      return "eigen-ldlt";
  }
  return "unknown";
}

struct SparseSpdSolver::Impl {
  SolverBackend backend = SolverBackend::kEigenLdlt;
  int64_t n = 0;
  double rcond = 0.0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
#ifdef DDC_WITH_CHOLMOD
  // One cholmod_common per solver for the analysis and factorization: no state shared
  // between instances. Solves only read the factor and bring their own common (workspace),
  // so that concurrent solves on one factor run in parallel.
  cholmod_common common;
  bool common_started = false;
  cholmod_factor* factor = nullptr;

  ~Impl() {
    if (common_started) {
      if (factor != nullptr) cholmod_free_factor(&factor, &common);
      cholmod_finish(&common);
    }
  }
#endif
};

SparseSpdSolver::SparseSpdSolver(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SparseSpdSolver::SparseSpdSolver(SparseSpdSolver&&) noexcept = default;
SparseSpdSolver& SparseSpdSolver::operator=(SparseSpdSolver&&) noexcept = default;
SparseSpdSolver::~SparseSpdSolver() = default;

int64_t SparseSpdSolver::size() const { return impl_->n; }
SolverBackend SparseSpdSolver::backend() const { return impl_->backend; }
double SparseSpdSolver::ReciprocalConditionEstimate() const { return impl_->rcond; }

Result<SparseSpdSolver> SparseSpdSolver::Factor(const Eigen::SparseMatrix<double>& spd,
                                                SolverBackend backend, double min_rcond) {
  if (spd.rows() != spd.cols()) {
    return Status(StatusCode::kInvalidArgument, "matrix is " + std::to_string(spd.rows()) + "x" +
                                                    std::to_string(spd.cols()) + ", not square");
  }
  if (spd.rows() == 0) return Status(StatusCode::kInvalidArgument, "matrix is empty");
  if (backend == SolverBackend::kDefault) backend = DefaultSolverBackend();
  if (min_rcond < 0.0) {
    min_rcond = static_cast<double>(spd.rows()) * std::numeric_limits<double>::epsilon();
  }
  auto check_rcond = [min_rcond](double rcond) {
    if (rcond >= min_rcond) return OkStatus();
    return NotPositiveDefinite("numerically singular (pivot ratio " + std::to_string(rcond) +
                               " < " + std::to_string(min_rcond) + ")");
  };
  if (backend == SolverBackend::kCholmod && !CholmodAvailable()) {
    return Status(StatusCode::kInvalidArgument, "this build has no CHOLMOD backend");
  }
  try {
    // The lower triangle, compressed: what both backends read. A matrix that is that already
    // is read in place (no copy next to the factor).
    const bool in_place = IsCompressedLowerTriangle(spd);
    Eigen::SparseMatrix<double> lower_copy;
    if (!in_place) {
      lower_copy = spd.triangularView<Eigen::Lower>();
      lower_copy.makeCompressed();
    }
    const Eigen::SparseMatrix<double>& lower = in_place ? spd : lower_copy;
    for (Eigen::Index k = 0; k < lower.nonZeros(); ++k) {
      if (!std::isfinite(lower.valuePtr()[k])) {
        return Status(StatusCode::kInvalidArgument, "matrix has a non-finite entry");
      }
    }
    auto impl = std::make_unique<Impl>();
    impl->backend = backend;
    impl->n = spd.rows();

    if (backend == SolverBackend::kEigenLdlt) {
      impl->ldlt.compute(lower);
      if (impl->ldlt.info() != Eigen::Success) return NotPositiveDefinite("zero pivot (Eigen)");
      const Eigen::VectorXd d = impl->ldlt.vectorD();
      double dmin = d.size() ? d[0] : 0.0, dmax = dmin;
      for (Eigen::Index i = 0; i < d.size(); ++i) {
        if (!(d[i] > 0.0) || !std::isfinite(d[i])) {
          return NotPositiveDefinite("pivot " + std::to_string(i) + " is " + std::to_string(d[i]) +
                                     " (Eigen)");
        }
        dmin = std::min(dmin, d[i]);
        dmax = std::max(dmax, d[i]);
      }
      impl->rcond = dmin / dmax;
      DDC_RETURN_IF_ERROR(check_rcond(impl->rcond));
      return SparseSpdSolver(std::move(impl));
    }

#ifdef DDC_WITH_CHOLMOD
    cholmod_common& c = impl->common;
    cholmod_start(&c);
    impl->common_started = true;
    c.print = 0;  // errors come back as Status, never printed
    c.error_handler = nullptr;
    // CHOLMOD chooses: supernodal when the factorization's flops per factor entry reach
    // supernodal_switch, else simplicial. CHOLMOD's default switch (40) assumes an optimized
    // BLAS; Debian links the reference BLAS, whose supernodal kernels pay only for large,
    // dense-ish factors. Samba's N (flops/nnz(L) = 115) factors in ~0.10 s simplicial against
    // 0.15-0.24 s supernodal and solves 55 columns 2-3x faster, while the 100k-vertex torus
    // (ratio ~550) gains 2.4x from supernodal (bench/RESULTS.md, laplacian and codec).
    c.supernodal = CHOLMOD_AUTO;
    c.supernodal_switch = 300.0;
    c.final_ll = 1;
    // CHOLMOD's default ordering strategy runs AMD, and METIS too when AMD's factor has more
    // than 500 flops per entry. Mesh normal equations cross that near 250k vertices, and from
    // there METIS wins: on a 491k-vertex cloth CHOLMOD's default picks METIS after spending
    // 4 s of its 9.7 s analysis on AMD. Above the size, METIS alone gives the same ordering
    // (so the same factor) without the AMD pass (bench/RESULTS.md, "decoder speed").
    if (lower.rows() >= kMetisOnlyMinSize) {
      c.nmethods = 1;
      c.method[0].ordering = CHOLMOD_METIS;
    }

    cholmod_sparse a{};
    a.nrow = a.ncol = static_cast<size_t>(lower.rows());
    a.nzmax = static_cast<size_t>(lower.nonZeros());
    // CHOLMOD reads A and never writes it (cholmod_analyze, cholmod_factorize).
    a.p = const_cast<int*>(lower.outerIndexPtr());
    a.i = const_cast<int*>(lower.innerIndexPtr());
    a.nz = nullptr;
    a.x = const_cast<double*>(lower.valuePtr());
    a.z = nullptr;
    a.stype = -1;  // symmetric, lower triangle stored
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;

    impl->factor = cholmod_analyze(&a, &c);
    if (impl->factor == nullptr || c.status < CHOLMOD_OK) {
      if (c.status == CHOLMOD_OUT_OF_MEMORY) {
        return Status(StatusCode::kResourceExhausted, "CHOLMOD analysis ran out of memory");
      }
      return Status(StatusCode::kNumericalFailure,
                    "CHOLMOD analysis failed (status " + std::to_string(c.status) + ")");
    }
    const int ok = cholmod_factorize(&a, impl->factor, &c);
    if (c.status == CHOLMOD_OUT_OF_MEMORY) {
      return Status(StatusCode::kResourceExhausted, "CHOLMOD factorization ran out of memory");
    }
    if (!ok || c.status == CHOLMOD_NOT_POSDEF || impl->factor->minor < impl->factor->n) {
      return NotPositiveDefinite("column " + std::to_string(impl->factor->minor) + " of " +
                                 std::to_string(impl->factor->n) + " (CHOLMOD)");
    }
    if (c.status < CHOLMOD_OK) {
      return Status(StatusCode::kNumericalFailure,
                    "CHOLMOD factorization failed (status " + std::to_string(c.status) + ")");
    }
    impl->rcond = cholmod_rcond(impl->factor, &c);
    if (!(impl->rcond > 0.0)) return NotPositiveDefinite("zero or non-finite pivot (CHOLMOD)");
    DDC_RETURN_IF_ERROR(check_rcond(impl->rcond));
    return SparseSpdSolver(std::move(impl));
#else
    return Status(StatusCode::kInternal, "unreachable: CHOLMOD backend without CHOLMOD");
#endif
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory factoring a sparse matrix");
  }
}

Status SparseSpdSolver::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const {
  if (x == nullptr) return Status(StatusCode::kInvalidArgument, "null output");
  if (rhs.rows() != impl_->n) {
    return Status(StatusCode::kInvalidArgument, "right-hand side has " +
                                                    std::to_string(rhs.rows()) +
                                                    " rows, expected " + std::to_string(impl_->n));
  }
  if (rhs.cols() == 0) {
    x->resize(impl_->n, 0);
    return OkStatus();
  }
  try {
    if (impl_->backend == SolverBackend::kEigenLdlt) {
      *x = impl_->ldlt.solve(rhs);
      if (impl_->ldlt.info() != Eigen::Success) {
        return Status(StatusCode::kNumericalFailure, "Eigen LDLT solve failed");
      }
      return OkStatus();
    }
#ifdef DDC_WITH_CHOLMOD
    // A fresh common per call: cholmod_start allocates nothing, and the numbers a solve
    // computes do not depend on the common it ran in.
    struct SolveCommon {
      cholmod_common c;
      SolveCommon() {
        cholmod_start(&c);
        c.print = 0;
        c.error_handler = nullptr;
      }
      ~SolveCommon() { cholmod_finish(&c); }
    } common;
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(rhs.rows());
    b.ncol = static_cast<size_t>(rhs.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(rhs.data());  // read only by cholmod_solve
    b.z = nullptr;
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* sol = cholmod_solve(CHOLMOD_A, impl_->factor, &b, &common.c);
    if (sol == nullptr) {
      if (common.c.status == CHOLMOD_OUT_OF_MEMORY) {
        return Status(StatusCode::kResourceExhausted, "CHOLMOD solve ran out of memory");
      }
      return Status(StatusCode::kNumericalFailure, "CHOLMOD solve failed");
    }
    *x = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(
        static_cast<const double*>(sol->x), rhs.rows(), rhs.cols(),
        Eigen::OuterStride<>(static_cast<Eigen::Index>(sol->d)));
    cholmod_free_dense(&sol, &common.c);
    return OkStatus();
#else
    return Status(StatusCode::kInternal, "unreachable: CHOLMOD backend without CHOLMOD");
#endif
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in a sparse solve");
  }
}

}  // namespace ddc::laplacian
