// SPDX-License-Identifier: Apache-2.0
// Read throughput of animation folders (bench/RESULTS.md, "## mesh").
//   mesh_read_bench [--dir=FOLDER] [Google Benchmark flags]
// FOLDER defaults to $DDC_BENCH_MESH_DIR, else a generated sphere sequence (OBJ) in /tmp.
// Benchmarks:
//   ReadFolder/threads:N  ReadAnimationFolder end to end (page-cache reads + parse + checks):
//                         bytes_per_second over wall time, and MB/s/core = bytes per second of
//                         CPU time summed over all threads of the process (robust to other
//                         load on the machine).
//   ParseObjFromMemory    the OBJ parser alone on frames already in memory, one core (rates
//                         over CPU time).
#include <benchmark/benchmark.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "mesh/file_buffer.h"
#include "mesh/mesh_parsers.h"

namespace {

namespace fs = std::filesystem;

std::string g_dir;

double ProcessCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<std::string> FrameFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".obj") files.push_back(entry.path().string());
  }
  return files;
}

void BM_ReadFolder(benchmark::State& state) {
  ddc::ReadOptions options;
  options.threads = static_cast<unsigned>(state.range(0));
  uint64_t bytes = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    const auto read = ddc::ReadAnimationFolder(g_dir, options);
    if (!read.ok()) {
      state.SkipWithError(read.status().ToString().c_str());
      return;
    }
    bytes += read.value().report.bytes_read;
    benchmark::DoNotOptimize(read.value().animation.positions.data());
  }
  const double cpu_seconds = ProcessCpuSeconds() - cpu_start;
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
  state.counters["MB/s/core"] = static_cast<double>(bytes) / 1e6 / cpu_seconds;
}
BENCHMARK(BM_ReadFolder)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_ParseObjFromMemory(benchmark::State& state) {
  const std::vector<std::string> files = FrameFiles(g_dir);
  if (files.empty()) {
    state.SkipWithError("no .obj files");
    return;
  }
  std::vector<ddc::mesh::FileBuffer> buffers(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    if (!buffers[i].Read(files[i]).ok()) {
      state.SkipWithError("cannot read a frame");
      return;
    }
  }
  ddc::mesh::FaceList reference;
  {
    ddc::mesh::FaceSink sink = ddc::mesh::FaceSink::Storing(&reference);
    std::vector<float> positions;
    ddc::mesh::ParsedFileInfo info;
    if (!ddc::mesh::ParseObj(buffers[0].data(), buffers[0].size(), files[0], &positions, &sink,
                             &info)
             .ok()) {
      state.SkipWithError("frame 0 does not parse");
      return;
    }
  }
  std::vector<float> positions;
  uint64_t bytes = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < files.size(); ++i) {
      ddc::mesh::FaceSink sink = ddc::mesh::FaceSink::Comparing(&reference);
      ddc::mesh::ParsedFileInfo info;
      const ddc::Status status = ddc::mesh::ParseObj(buffers[i].data(), buffers[i].size(), files[i],
                                                     &positions, &sink, &info);
      if (!status.ok()) {
        state.SkipWithError(status.ToString().c_str());
        return;
      }
      bytes += buffers[i].size();
      benchmark::DoNotOptimize(positions.data());
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
}
BENCHMARK(BM_ParseObjFromMemory)->Unit(benchmark::kMillisecond);

// A stand-in when no folder is given: 150 frames of a 9002-vertex sphere, as OBJ.
std::string MakeDefaultFolder() {
  const std::string dir = (fs::temp_directory_path() / "ddc-mesh-bench-sphere").string();
  if (fs::exists(dir)) return dir;
  ddc::ProceduralOptions options;
  options.frames = 150;
  options.resolution = 30;
  const auto made = ddc::MakeProceduralAnimation(ddc::ProceduralKind::kSphere, options);
  if (!made.ok() || !ddc::WriteAnimationFolder(made.value(), dir, ddc::MeshFormat::kObj).ok()) {
    std::fprintf(stderr, "mesh_read_bench: cannot generate %s\n", dir.c_str());
    std::exit(1);
  }
  return dir;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--dir=", 6) == 0) {
      g_dir = argv[i] + 6;
    } else {
      args.push_back(argv[i]);
    }
  }
  if (g_dir.empty() && std::getenv("DDC_BENCH_MESH_DIR") != nullptr)
    g_dir = std::getenv("DDC_BENCH_MESH_DIR");
  if (g_dir.empty()) g_dir = MakeDefaultFolder();
  std::fprintf(stderr, "mesh_read_bench: reading %s\n", g_dir.c_str());
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
