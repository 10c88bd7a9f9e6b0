// SPDX-License-Identifier: Apache-2.0
// Timing of the laplacian module on samba (V = 9971, F = 175; PCA r = 55) and on a
// synthetic V = 100 000 torus: DD fits, operator construction, and CHOLMOD vs Eigen
// factor/solve of the decoder's normal matrix N = L~^T L~ (200 anchor rows, weight 1).
// Samba is read from $DDC_SEQUENCES/samba (default /tmp/ddc-data/samba); without it only
// the synthetic benchmarks run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "bench/laplacian/sequence.h"
#include "laplacian/dd_fit.h"
#include "laplacian/mesh_topology.h"
#include "laplacian/operators.h"
#include "laplacian/sparse_solver.h"

namespace ddc::laplacian::bench {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

struct Data {
  std::vector<uint32_t> triangles;
  uint32_t num_vertices = 0;
  std::unique_ptr<MeshTopology> topology;
  Eigen::MatrixXd coefficients;  // V x r
  Eigen::MatrixXd average;       // V x 3
  SpMat normal;                  // N for DD (ridge 1e-4) with 200 anchors
};

Data* samba = nullptr;
Data* torus = nullptr;

std::vector<uint32_t> Anchors(const MeshTopology& topo, uint32_t count) {
  std::vector<uint32_t> anchors = topo.component_representatives();
  for (uint32_t k = 0; anchors.size() < count; ++k) {
    anchors.push_back(static_cast<uint32_t>((uint64_t{k} * topo.num_vertices()) / count));
  }
  return anchors;
}

void Finish(Data* d) {
  d->topology =
      std::make_unique<MeshTopology>(MeshTopology::Build(d->num_vertices, d->triangles).value());
  DdFitOptions options;
  options.ridge = 1e-4;
  const DdFit fit = FitSymmetricDd(*d->topology, d->coefficients, options).value();
  d->normal = NormalMatrix(fit.laplacian, Anchors(*d->topology, 200), 1.0).value();
}

Data* LoadSamba() {
  const auto seq = ReadSequence(SequencesRoot() + "/samba", "samba");
  if (!seq) return nullptr;
  auto* d = new Data;
  d->num_vertices = seq->num_vertices;
  d->triangles = seq->triangles;
  d->coefficients = TrajectoryPca(*seq, 55).coefficients;
  d->average = Eigen::MatrixXd::Zero(seq->num_vertices, 3);
  for (const auto& f : seq->frames) d->average += f / static_cast<double>(seq->frames.size());
  Finish(d);
  return d;
}

// A 250 x 400 torus (V = 100 000), jittered; 10 frames of a smooth deformation plus noise,
// projected to r = 30 "coefficients" by a fixed random orthonormal map.
Data* MakeTorus() {
  auto* d = new Data;
  const int n = 250, m = 400;
  d->num_vertices = n * m;
  Eigen::MatrixXd x(n * m, 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double kPi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double a = 2 * kPi * (i + 0.3 * u(rng)) / n, b = 2 * kPi * (j + 0.3 * u(rng)) / m;
      x.row(i * m + j) << (2 + 0.7 * std::cos(b)) * std::cos(a),
          (2 + 0.7 * std::cos(b)) * std::sin(a), 0.7 * std::sin(b);
      const uint32_t p = i * m + j, q = ((i + 1) % n) * m + j, r = ((i + 1) % n) * m + (j + 1) % m,
                     s = i * m + (j + 1) % m;
      if ((i + j) % 3 == 0) {
        d->triangles.insert(d->triangles.end(), {p, q, s, q, r, s});
      } else {
        d->triangles.insert(d->triangles.end(), {p, q, r, p, r, s});
      }
    }
  }
  const int frames = 10;
  Eigen::MatrixXd traj(n * m, 3 * frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f / (frames - 1.0);
    for (int v = 0; v < n * m; ++v) {
      const double z = x(v, 2), twist = 0.6 * t * x(v, 0);
      traj(v, 3 * f) = x(v, 0);
      traj(v, 3 * f + 1) = std::cos(twist) * x(v, 1) - std::sin(twist) * z;
      traj(v, 3 * f + 2) =
          std::sin(twist) * x(v, 1) + std::cos(twist) * z + 0.2 * t * x(v, 0) * x(v, 0);
    }
  }
  Eigen::MatrixXd proj(3 * frames, 30);
  for (Eigen::Index k = 0; k < proj.size(); ++k) proj.data()[k] = u(rng);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(proj);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(3 * frames, 30);
  d->coefficients = traj * q;
  d->average = x;
  Finish(d);
  return d;
}

void BM_DdFitSymmetric(benchmark::State& state, Data** data, double ridge, SolverBackend backend,
                       DdKktMethod method) {
  Data* d = *data;
  DdFitOptions options;
  options.ridge = ridge;
  options.backend = backend;
  options.method = method;
  int iterations = 0;
  double ridge_used = 0.0;
  for (auto _ : state) {
    const DdFit fit = FitSymmetricDd(*d->topology, d->coefficients, options).value();
    iterations = fit.iterations;
    ridge_used = fit.ridge_used;
    benchmark::DoNotOptimize(fit.edge_weights.data());
  }
  state.counters["cg_iterations"] = iterations;
  state.counters["ridge_used"] = ridge_used;
  state.counters["E"] = d->topology->num_edges();
}

void BM_DdFitAsymmetric(benchmark::State& state, Data** data) {
  Data* d = *data;
  DdFitOptions options;
  options.ridge = 1e-4;
  for (auto _ : state) {
    const DdAsymmetricFit fit = FitAsymmetricDd(*d->topology, d->coefficients, options).value();
    benchmark::DoNotOptimize(fit.slot_weights.data());
  }
}

void BM_Topology(benchmark::State& state, Data** data) {
  Data* d = *data;
  for (auto _ : state) {
    const MeshTopology topo = MeshTopology::Build(d->num_vertices, d->triangles).value();
    benchmark::DoNotOptimize(topo.num_edges());
  }
}

void BM_BuildOperator(benchmark::State& state, Data** data, LaplacianKind kind) {
  Data* d = *data;
  for (auto _ : state) {
    const SpMat L = BuildLaplacian(kind, *d->topology, d->average).value();
    benchmark::DoNotOptimize(L.nonZeros());
  }
}

void BM_NormalFactor(benchmark::State& state, Data** data, SolverBackend backend) {
  Data* d = *data;
  for (auto _ : state) {
    const SparseSpdSolver solver = SparseSpdSolver::Factor(d->normal, backend).value();
    benchmark::DoNotOptimize(solver.size());
  }
  state.counters["n"] = d->normal.rows();
  state.counters["nnz"] = d->normal.nonZeros();
}

void BM_NormalSolve(benchmark::State& state, Data** data, SolverBackend backend) {
  Data* d = *data;
  const SparseSpdSolver solver = SparseSpdSolver::Factor(d->normal, backend).value();
  const Eigen::MatrixXd rhs = d->normal * d->coefficients;
  Eigen::MatrixXd x;
  for (auto _ : state) {
    if (!solver.Solve(rhs, &x).ok()) state.SkipWithError("solve failed");
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["rhs"] = rhs.cols();
}

void Register(const char* prefix, Data** data, bool full) {
  auto name = [prefix](const char* what) { return std::string(what) + "/" + prefix; };
  const SolverBackend cholmod = SolverBackend::kCholmod, eigen = SolverBackend::kEigenLdlt;
  const SolverBackend backends[] = {cholmod, eigen};
  for (double ridge : {1e-4, 0.0}) {
    for (SolverBackend backend : backends) {
      if (backend == cholmod && !CholmodAvailable()) continue;
      if (!full && (backend == eigen || ridge == 0.0)) continue;
      const std::string label = name("DdFitSymmetric") + "/ridge:" + (ridge > 0 ? "1e-4" : "0") +
                                "/" + SolverBackendName(backend);
      benchmark::RegisterBenchmark(label.c_str(), BM_DdFitSymmetric, data, ridge, backend,
                                   DdKktMethod::kSchurCg)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(full ? 2.0 : 0.1);
    }
  }
  // The default method at the default ridge (kAuto resolves to it), beside the Schur rows.
  benchmark::RegisterBenchmark(name("DdFitSymmetric").append("/ridge:1e-4/projected-cg").c_str(),
                               BM_DdFitSymmetric, data, 1e-4, SolverBackend::kDefault,
                               DdKktMethod::kProjectedCg)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(full ? 2.0 : 0.1);
  if (full) {
    benchmark::RegisterBenchmark(name("DdFitSymmetric").append("/ridge:1e-4/sparse-lu").c_str(),
                                 BM_DdFitSymmetric, data, 1e-4, SolverBackend::kDefault,
                                 DdKktMethod::kSparseLu)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  benchmark::RegisterBenchmark(name("DdFitAsymmetric").c_str(), BM_DdFitAsymmetric, data)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(name("Topology").c_str(), BM_Topology, data)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(name("MeanValue").c_str(), BM_BuildOperator, data,
                               LaplacianKind::kMeanValue)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(name("CotanArea").c_str(), BM_BuildOperator, data,
                               LaplacianKind::kCotanArea)
      ->Unit(benchmark::kMillisecond);
  for (SolverBackend backend : backends) {
    if (backend == cholmod && !CholmodAvailable()) continue;
    benchmark::RegisterBenchmark((name("NormalFactor") + "/" + SolverBackendName(backend)).c_str(),
                                 BM_NormalFactor, data, backend)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((name("NormalSolve") + "/" + SolverBackendName(backend)).c_str(),
                                 BM_NormalSolve, data, backend)
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace ddc::laplacian::bench

int main(int argc, char** argv) {
  using namespace ddc::laplacian::bench;
  benchmark::Initialize(&argc, argv);
  samba = LoadSamba();
  if (samba != nullptr) {
    Register("samba", &samba, true);
  } else {
    std::fprintf(stderr, "samba not found under %s: synthetic benchmarks only\n",
                 SequencesRoot().c_str());
  }
  torus = MakeTorus();
  Register("torus100k", &torus, false);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
