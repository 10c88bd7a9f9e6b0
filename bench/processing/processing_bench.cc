// SPDX-License-Identifier: Apache-2.0
// Timings of the processing tasks (ddcodec/processing.h) through the public API, on samba's
// first frame (V = 9971) when the unpacked sequence is found ($DDC_SEQUENCES or
// /tmp/ddc-data), else on a procedural geodesic sphere of similar size (V = 10242).
// Each benchmark includes building the operator (and fitting DD) from the mesh.
//   processing_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "ddcodec/animation_io.h"
#include "ddcodec/processing.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace {

using ddc::LaplacianKind;

const ddc::TriangleMesh& Mesh() {
  static const ddc::TriangleMesh mesh = [] {
    const char* env = std::getenv("DDC_SEQUENCES");
    const std::string root = env != nullptr ? env : "/tmp/ddc-data";
    auto read = ddc::ReadMeshFile(root + "/samba/mesh_0000.obj");
    if (read.ok()) return ddc::MeshFromFrame(read.value().animation, 0);
    return ddc::testing::GeodesicSphere(32, 1.0);
  }();
  return mesh;
}

// A disk for the parameterization: the grid 100 x 100 with bumps (V = 10201).
const ddc::TriangleMesh& Disk() {
  static const ddc::TriangleMesh disk = [] {
    ddc::TriangleMesh d =
        ddc::testing::Grid(100, 100, ddc::testing::GridDiagonal::kAlternating, 2.0, 2.0);
    ddc::processing::testing::AddBumps(&d, 0.3);
    return d;
  }();
  return disk;
}

constexpr LaplacianKind kKinds[] = {LaplacianKind::kTutte, LaplacianKind::kCotan,
                                    LaplacianKind::kMeanValue, LaplacianKind::kDd,
                                    LaplacianKind::kDdAsymmetric};

void Args(benchmark::internal::Benchmark* b) {
  for (LaplacianKind kind : kKinds) b->Arg(static_cast<int>(kind));
  b->Unit(benchmark::kMillisecond);
}

ddc::LaplacianOptions Kind(const benchmark::State& state) {
  ddc::LaplacianOptions o;
  o.kind = static_cast<LaplacianKind>(state.range(0));
  return o;
}

template <typename F>
void Run(benchmark::State& state, F&& body) {
  state.SetLabel(ddc::LaplacianKindName(static_cast<LaplacianKind>(state.range(0))));
  for (auto _ : state) {
    auto result = body();
    if (!result.ok()) {
      state.SkipWithError(result.status().ToString().c_str());
      break;
    }
    benchmark::DoNotOptimize(result);
  }
}

void BM_Curvature(benchmark::State& state) {
  Run(state, [&] { return ddc::EstimateMeanCurvature(Mesh(), Kind(state)); });
}
BENCHMARK(BM_Curvature)->Apply(Args);

void BM_ImplicitSmoothing(benchmark::State& state) {
  ddc::SmoothingOptions o;
  o.method = ddc::SmoothingMethod::kImplicit;
  o.iterations = 1;
  o.laplacian = Kind(state);
  Run(state, [&] { return ddc::SmoothMesh(Mesh(), o); });
}
BENCHMARK(BM_ImplicitSmoothing)->Apply(Args);

void BM_TaubinSmoothing10(benchmark::State& state) {
  ddc::SmoothingOptions o;
  o.laplacian = Kind(state);
  Run(state, [&] { return ddc::SmoothMesh(Mesh(), o); });
}
BENCHMARK(BM_TaubinSmoothing10)->Apply(Args);

void BM_ParameterizeDisk(benchmark::State& state) {
  Run(state, [&] { return ddc::ParameterizeDisk(Disk(), Kind(state)); });
}
BENCHMARK(BM_ParameterizeDisk)->Apply(Args);

void BM_LeastSquaresMesh(benchmark::State& state) {
  ddc::LsMeshOptions o;
  o.laplacian = Kind(state);
  o.controls = ddc::FarthestPointSamples(Mesh(), Mesh().num_vertices / 20).value();
  Run(state, [&] { return ddc::LeastSquaresMesh(Mesh(), o); });
}
BENCHMARK(BM_LeastSquaresMesh)->Apply(Args);

void BM_Morph(benchmark::State& state) {
  ddc::TriangleMesh target = Mesh();
  for (uint32_t v = 0; v < target.num_vertices; ++v) target.positions[3 * v + 1] *= 1.2;
  ddc::MorphOptions o;
  o.laplacian = Kind(state);
  Run(state, [&] { return ddc::Morph(Mesh(), target, 0.5, o); });
}
BENCHMARK(BM_Morph)->Apply(Args);

}  // namespace

BENCHMARK_MAIN();
