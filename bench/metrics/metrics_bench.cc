// SPDX-License-Identifier: Apache-2.0
// Speed of CompareAnimations() on a synthetic samba-sized animation (V = 9971, F = 175), of
// its parts, and of the diameter (exact vs estimate). With DDC_BENCH_SEQUENCE_DIR set to an
// unpacked sequence folder (mesh_0000.obj ...), the same on that sequence, read by the
// minimal OBJ reader below (bench-only: "v x y z" and "f a b c" lines, 1-based indices).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "ddcodec/metrics.h"
#include "metrics/diameter.h"
#include "metrics/edge_graph.h"

namespace ddc {
namespace {

// A bending, twisting, breathing tube of 59 x 169 = 9971 vertices (samba's count) and
// 175 frames, about 1.7 units tall.
AnimatedMesh SyntheticSambaSized() {
  constexpr uint32_t kAround = 59, kRings = 169, kFrames = 175;
  AnimatedMesh a;
  a.num_vertices = kAround * kRings;
  a.num_frames = kFrames;
  for (uint32_t r = 0; r + 1 < kRings; ++r) {
    for (uint32_t i = 0; i < kAround; ++i) {
      const uint32_t v = r * kAround + i, w = r * kAround + (i + 1) % kAround;
      a.triangles.insert(a.triangles.end(), {v, w, v + kAround, w, w + kAround, v + kAround});
    }
  }
  a.positions.reserve(size_t{kFrames} * a.num_vertices * 3);
  for (uint32_t f = 0; f < kFrames; ++f) {
    const double t = 2 * M_PI * f / kFrames;
    for (uint32_t r = 0; r < kRings; ++r) {
      const double h = 1.7 * r / (kRings - 1);
      const double radius = 0.15 * (1 + 0.1 * std::sin(3 * t + 4 * h));
      const double bend = 0.3 * std::sin(t) * h * h;
      const double twist = 0.5 * std::sin(2 * t) * h;
      for (uint32_t i = 0; i < kAround; ++i) {
        const double angle = 2 * M_PI * i / kAround + twist;
        a.positions.push_back(static_cast<float>(radius * std::cos(angle) + bend));
        a.positions.push_back(static_cast<float>(h));
        a.positions.push_back(static_cast<float>(radius * std::sin(angle)));
      }
    }
  }
  return a;
}

AnimatedMesh WithNoise(AnimatedMesh a, float amplitude) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> noise(-amplitude, amplitude);
  for (float& p : a.positions) p += noise(rng);
  return a;
}

// Google Benchmark 1.7's DoNotOptimize(T&) ("+m,r") can hand back a garbled double on
// g++ 12; the const overload only reads the value.
void Keep(const double& value) { benchmark::DoNotOptimize(value); }

bool ReadObj(const std::string& path, AnimatedMesh* a, bool with_faces) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      float x, y, z;
      s >> x >> y >> z;
      a->positions.insert(a->positions.end(), {x, y, z});
    } else if (tag == "f" && with_faces) {
      for (int k = 0; k < 3; ++k) {
        std::string token;
        s >> token;
        a->triangles.push_back(static_cast<uint32_t>(std::stoul(token) - 1));
      }
    }
  }
  return true;
}

// The sequence in DDC_BENCH_SEQUENCE_DIR, or an empty animation.
const AnimatedMesh& Sequence() {
  static const AnimatedMesh sequence = [] {
    AnimatedMesh a;
    const char* dir = std::getenv("DDC_BENCH_SEQUENCE_DIR");
    if (dir == nullptr) return a;
    for (uint32_t f = 0;; ++f) {
      char name[32];
      std::snprintf(name, sizeof(name), "/mesh_%04u.obj", f);
      const size_t before = a.positions.size();
      if (!ReadObj(dir + std::string(name), &a, f == 0)) break;
      if (f == 0) a.num_vertices = static_cast<uint32_t>(a.positions.size() / 3);
      if (a.positions.size() - before != size_t{a.num_vertices} * 3) return AnimatedMesh{};
      a.num_frames = f + 1;
    }
    return a;
  }();
  return sequence;
}

const AnimatedMesh& Synthetic() {
  static const AnimatedMesh a = SyntheticSambaSized();
  return a;
}

void RunCompare(benchmark::State& state, const AnimatedMesh& original) {
  if (original.num_frames == 0) {
    state.SkipWithError("set DDC_BENCH_SEQUENCE_DIR to an unpacked sequence");
    return;
  }
  const AnimatedMesh distorted = WithNoise(original, 1e-3f);
  MetricOptions options;
  options.threads = static_cast<uint32_t>(state.range(0));
  QualityReport report;
  for (auto _ : state) {
    Result<QualityReport> r = CompareAnimations(original, distorted, options);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    report = std::move(r).value();
    Keep(report.sted);
  }
  state.counters["V"] = original.num_vertices;
  state.counters["F"] = original.num_frames;
  state.counters["KG"] = report.kg;
  state.counters["STED"] = report.sted;
  state.counters["D_exact"] = report.diameter_exact;
}

void BM_CompareSynthetic(benchmark::State& state) { RunCompare(state, Synthetic()); }
BENCHMARK(BM_CompareSynthetic)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CompareSequence(benchmark::State& state) { RunCompare(state, Sequence()); }
BENCHMARK(BM_CompareSequence)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildEdgeGraph(benchmark::State& state) {
  const AnimatedMesh& a = Synthetic();
  for (auto _ : state) {
    benchmark::DoNotOptimize(metrics::BuildEdgeGraph(a.num_vertices, a.triangles, 1));
  }
}
BENCHMARK(BM_BuildEdgeGraph)->Unit(benchmark::kMillisecond);

void RunDiameter(benchmark::State& state, const AnimatedMesh& a) {
  if (a.num_frames == 0) {
    state.SkipWithError("set DDC_BENCH_SEQUENCE_DIR to an unpacked sequence");
    return;
  }
  const double exact = metrics::ExactDiameter(a.frame(0), a.num_vertices).lower;
  metrics::DiameterBounds d;
  for (auto _ : state) {
    d = state.range(0) ? metrics::ExactDiameter(a.frame(0), a.num_vertices)
                       : metrics::EstimateDiameter(a.frame(0), a.num_vertices, 1e-3);
    Keep(d.lower);
  }
  state.counters["directions"] = d.directions_evaluated;
  state.counters["rel_err"] = (exact - d.lower) / exact;
  state.counters["rel_bound"] = d.upper / d.lower - 1;
}

void BM_DiameterSynthetic(benchmark::State& state) { RunDiameter(state, Synthetic()); }
BENCHMARK(BM_DiameterSynthetic)->ArgName("exact")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
void BM_DiameterSequence(benchmark::State& state) { RunDiameter(state, Sequence()); }
BENCHMARK(BM_DiameterSequence)->ArgName("exact")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ddc

BENCHMARK_MAIN();
