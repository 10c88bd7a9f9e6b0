// SPDX-License-Identifier: Apache-2.0
// Timings of the trajectory PCA. Run: build/bench/pca/pca_bench (DDC_DATA_DIR: unpacked sequences,
// default /tmp/ddc-data). Wall-clock time (UseRealTime) because the products run on two threads;
// the CPU column is the whole process's CPU time (all threads).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "bench/pca/bench_data.h"
#include "bitstream/byte_io.h"
#include "pca/basis_encoder.h"
#include "pca/streaming_pca.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"

namespace ddc::pca {
namespace {

struct Sequence {
  AnimatedMesh animation;
  Eigen::MatrixXd trajectories;
};

// Read once per process; nullptr when the sequence is absent.
const Sequence* LoadSequence(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Sequence>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  std::unique_ptr<Sequence> s;
  Result<AnimatedMesh> a = bench::ReadSequence(name);
  if (a.ok()) {
    s = std::make_unique<Sequence>();
    s->animation = std::move(a).value();
    s->trajectories = BuildTrajectoryMatrix(s->animation).value();
  }
  return (cache[name] = std::move(s)).get();
}

void BM_ExactPcaSamba(benchmark::State& state) {
  const Sequence* s = LoadSequence("samba");
  if (s == nullptr) return state.SkipWithError("samba not found under DDC_DATA_DIR");
  PcaOptions options;
  options.rank = RankChoice::Explicit(55);
  options.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    Result<PcaResult> pca = ComputePca(s->trajectories, options);
    benchmark::DoNotOptimize(pca);
  }
  state.SetLabel("V=9971 F=175 r=55, threads=" + std::to_string(state.range(0)));
}
BENCHMARK(BM_ExactPcaSamba)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ExactPcaSambaThinSvd(benchmark::State& state) {
  const Sequence* s = LoadSequence("samba");
  if (s == nullptr) return state.SkipWithError("samba not found under DDC_DATA_DIR");
  PcaOptions options;
  options.rank = RankChoice::Explicit(55);
  options.route = PcaRoute::kThinSvd;
  for (auto _ : state) benchmark::DoNotOptimize(ComputePca(s->trajectories, options));
}
BENCHMARK(BM_ExactPcaSambaThinSvd)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(2);

void BM_ExactPcaJumpSized(benchmark::State& state) {
  static const Eigen::MatrixXd t = bench::SyntheticTrajectories(15830, 222, 7);
  PcaOptions options;
  options.rank = RankChoice::Explicit(55);
  options.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ComputePca(t, options));
  state.SetLabel("synthetic V=15830 F=222 r=55, threads=" + std::to_string(state.range(0)));
}
BENCHMARK(BM_ExactPcaJumpSized)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_BuildTrajectoryMatrixSamba(benchmark::State& state) {
  const Sequence* s = LoadSequence("samba");
  if (s == nullptr) return state.SkipWithError("samba not found under DDC_DATA_DIR");
  for (auto _ : state) benchmark::DoNotOptimize(BuildTrajectoryMatrix(s->animation));
}
BENCHMARK(BM_BuildTrajectoryMatrixSamba)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Streaming from memory: the algorithm's own cost (passes counted in the label).
void BM_StreamingPcaSamba(benchmark::State& state) {
  const Sequence* s = LoadSequence("samba");
  if (s == nullptr) return state.SkipWithError("samba not found under DDC_DATA_DIR");
  StreamingPcaOptions options;
  options.rank = RankChoice::Explicit(55);
  options.power_iterations = static_cast<int>(state.range(0));
  StreamingPcaStats stats;
  for (auto _ : state) {
    AnimatedMeshFrameSource source(s->animation);
    benchmark::DoNotOptimize(ComputeStreamingPca(source, options, &stats));
  }
  state.SetLabel("r=55 p=10 q=" + std::to_string(state.range(0)) + ", " +
                 std::to_string(stats.passes) + " passes");
}
BENCHMARK(BM_StreamingPcaSamba)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_EncodeBasisSamba(benchmark::State& state) {
  const Sequence* s = LoadSequence("samba");
  if (s == nullptr) return state.SkipWithError("samba not found under DDC_DATA_DIR");
  PcaOptions options;
  options.rank = RankChoice::Explicit(55);
  const PcaResult pca = ComputePca(s->trajectories, options).value();
  const QuantizedBasis q =
      QuantizeBasis(pca.mean, pca.basis, 16, DefaultMeanStep(s->trajectories, 175)).value();
  for (auto _ : state) {
    bitstream::ByteWriter out;
    benchmark::DoNotOptimize(EncodeBasis(q, {}, &out));
  }
}
BENCHMARK(BM_EncodeBasisSamba)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace ddc::pca

BENCHMARK_MAIN();
