// SPDX-License-Identifier: Apache-2.0
// Bits per vertex of the connectivity chunk on the frame-0 mesh of each shared sequence, by
// part, against Draco's own buffer for the same mesh and against 3 log2(V) bits per triangle;
// then encode/decode timings (Google Benchmark).
//
//   connectivity_bench [--data DIR] [--sizes-only] [benchmark flags]
// DIR holds the unpacked sequences (default $DDC_UNPACKED_DATASETS or /tmp/ddc-data).
#include <benchmark/benchmark.h>
#include <draco/compression/config/compression_shared.h>
#include <draco/compression/config/encoder_options.h>
#include <draco/compression/expert_encode.h>
#include <draco/core/encoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_encoder.h"

namespace {

struct Mesh {
  std::string name;
  uint32_t num_vertices = 0;
  std::vector<uint32_t> triangles;
};

// TEMPORARY until the mesh module's OBJ reader is merged: counts "v" lines, reads "f" lines
// (1-based, triangles; /vt/vn suffixes ignored).
std::optional<Mesh> ReadObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  Mesh m;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) {
      ++m.num_vertices;
    } else if (line.rfind("f ", 0) == 0) {
      std::istringstream fields(line.substr(2));
      std::string token;
      int corners = 0;
      while (fields >> token) {
        const long index = std::strtol(token.c_str(), nullptr, 10);
        if (index < 1 || index > static_cast<long>(m.num_vertices) || ++corners > 3) {
          return std::nullopt;
        }
        m.triangles.push_back(static_cast<uint32_t>(index - 1));
      }
      if (corners != 3) return std::nullopt;
    }
  }
  return m;
}

std::string FirstFrame(const std::string& dir) {
  std::string best;
  long best_number = -1;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t digit = name.find_first_of("0123456789");
    if (entry.path().extension() != ".obj" || digit == std::string::npos) continue;
    const long number = std::strtol(name.c_str() + digit, nullptr, 10);
    if (best_number < 0 || number < best_number) {
      best_number = number;
      best = entry.path().string();
    }
  }
  return best;
}

// Draco's buffer when it carries the input vertex index as a lossless int32 attribute: what
// Draco alone needs to give the vertex order back (not the face order or corner rotation).
size_t DracoWithIndexAttribute(const Mesh& m) {
  draco::Mesh mesh;
  mesh.set_num_points(m.num_vertices);
  mesh.SetNumFaces(m.triangles.size() / 3);
  for (size_t f = 0; f < m.triangles.size() / 3; ++f) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(m.triangles[3 * f + k]);
    mesh.SetFace(draco::FaceIndex(static_cast<uint32_t>(f)), face);
  }
  draco::GeometryAttribute geometry;
  geometry.Init(draco::GeometryAttribute::POSITION, nullptr, 1, draco::DT_INT32, false, 4, 0);
  const int id = mesh.AddAttribute(geometry, true, m.num_vertices);
  for (uint32_t v = 0; v < m.num_vertices; ++v) {
    const int32_t value = static_cast<int32_t>(v);
    mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v), &value);
  }
  draco::ExpertEncoder encoder(mesh);
  draco::EncoderOptions options = draco::EncoderOptions::CreateDefaultOptions();
  options.SetSpeed(0, 0);
  encoder.Reset(options);
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeToBuffer(&buffer).ok()) return 0;
  return buffer.size();
}

std::vector<Mesh> LoadMeshes(const std::string& data_dir) {
  std::vector<Mesh> meshes;
  for (const char* name : {"chickenCrossing", "pcow", "pdance", "samba", "horse-gallop"}) {
    const std::string file = FirstFrame(data_dir + "/" + name);
    std::optional<Mesh> m = file.empty() ? std::nullopt : ReadObj(file);
    if (!m) {
      std::fprintf(stderr, "skipping %s: no readable frame in %s/%s\n", name, data_dir.c_str(),
                   name);
      continue;
    }
    m->name = name;
    meshes.push_back(std::move(*m));
  }
  return meshes;
}

// The payload with the given order mode.
ddc::Result<ddc::connectivity::ConnectivityEncoding> Encode(const Mesh& m,
                                                            ddc::connectivity::OrderMode mode) {
  ddc::connectivity::ConnectivityOptions opts;
  opts.keep_order = mode;
  return ddc::connectivity::EncodeConnectivity(m.num_vertices, m.triangles, opts);
}

void PrintSizes(const std::vector<Mesh>& meshes) {
  using ddc::connectivity::OrderMode;
  std::printf(
      "| sequence | V | F | total bpv | Draco bpv | vertex perm bpv | face perm bpv | side bpv | "
      "vertex order only bpv | unordered bpv | log2(V!)/V | log2(F!)/V | 3 log2(V) per tri, bpv "
      "| Draco + index attr bpv |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Mesh& m : meshes) {
    auto ordered = Encode(m, OrderMode::kAll);
    auto vertex_order = Encode(m, OrderMode::kVertices);
    auto unordered = Encode(m, OrderMode::kNone);
    if (!ordered.ok() || !vertex_order.ok() || !unordered.ok()) {
      std::fprintf(stderr, "%s: encoding failed\n", m.name.c_str());
      continue;
    }
    const double v = m.num_vertices;
    const double f = static_cast<double>(m.triangles.size() / 3);
    auto bpv = [v](size_t bytes) { return 8.0 * static_cast<double>(bytes) / v; };
    const auto& b = ordered.value().bytes;
    const double log2_v_fact = std::lgamma(v + 1) / std::log(2.0) / v;
    const double log2_f_fact = std::lgamma(f + 1) / std::log(2.0) / v;
    std::printf(
        "| %s | %u | %.0f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | "
        "%.2f |\n",
        m.name.c_str(), m.num_vertices, f, bpv(ordered.value().payload.size()), bpv(b.draco),
        bpv(b.vertex_permutation), bpv(b.face_permutation), bpv(b.side_info),
        bpv(vertex_order.value().payload.size()), bpv(unordered.value().payload.size()),
        log2_v_fact, log2_f_fact, 3.0 * std::log2(v) * f / v, bpv(DracoWithIndexAttribute(m)));
  }
  std::fflush(stdout);
}

std::vector<Mesh>& Meshes() {
  static std::vector<Mesh> meshes;
  return meshes;
}

void BM_Encode(benchmark::State& state) {
  const Mesh& m = Meshes()[state.range(0)];
  state.SetLabel(m.name);
  for (auto _ : state) {
    auto enc = ddc::connectivity::EncodeConnectivity(m.num_vertices, m.triangles, {});
    benchmark::DoNotOptimize(enc);
  }
  state.counters["faces/s"] = benchmark::Counter(static_cast<double>(m.triangles.size() / 3),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Decode(benchmark::State& state) {
  const Mesh& m = Meshes()[state.range(0)];
  state.SetLabel(m.name);
  const auto enc = ddc::connectivity::EncodeConnectivity(m.num_vertices, m.triangles, {});
  if (!enc.ok()) {
    state.SkipWithError("encoding failed");
    return;
  }
  const std::vector<uint8_t>& payload = enc.value().payload;
  for (auto _ : state) {
    auto dec = ddc::connectivity::DecodeConnectivity(payload.data(), payload.size());
    benchmark::DoNotOptimize(dec);
  }
  state.counters["faces/s"] = benchmark::Counter(static_cast<double>(m.triangles.size() / 3),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

int main(int argc, char** argv) {
  std::string data_dir;
  if (const char* env = std::getenv("DDC_UNPACKED_DATASETS")) data_dir = env;
  if (data_dir.empty()) data_dir = "/tmp/ddc-data";
  bool sizes_only = false;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--data") == 0 && i + 1 < argc) {
      data_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--sizes-only") == 0) {
      sizes_only = true;
    } else {
      rest.push_back(argv[i]);
    }
  }
  Meshes() = LoadMeshes(data_dir);
  PrintSizes(Meshes());
  if (sizes_only) return 0;
  for (size_t i = 0; i < Meshes().size(); ++i) {
    benchmark::RegisterBenchmark("Encode", BM_Encode)
        ->Arg(static_cast<int64_t>(i))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("Decode", BM_Decode)
        ->Arg(static_cast<int64_t>(i))
        ->Unit(benchmark::kMillisecond);
  }
  int bench_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&bench_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
