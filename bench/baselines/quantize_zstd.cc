// SPDX-License-Identifier: Apache-2.0
// Baselines without any geometric modelling, what a glTF user ships:
//   --bits N (1..16): positions quantized to N bits per coordinate in the bounding box of the
//     whole animation (per axis, as KHR_mesh_quantization with a node scale), stored as
//     interleaved little-endian uint16 x, y, z per vertex, and every frame compressed by zstd
//     on its own (level --level); the index buffer (uint32) once, with zstd; plus a 32-byte
//     header (box, counts).
//   --bits 0: the lossless reference: the raw float32 positions of all frames (frame-major)
//     and the uint32 index buffer, one zstd stream (zstd -19 on the raw data).
//   quantize_zstd DIR --bits 12 [--level 19]
#include <zstd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench/baselines/bench_common.h"

namespace {

constexpr uint64_t kHeaderBytes = 32;  // 6 floats of box + V, F

// Compresses `size` bytes with zstd at `level`; returns false on error.
bool Compress(ZSTD_CCtx* ctx, const void* data, size_t size, int level, std::vector<uint8_t>* out) {
  out->resize(ZSTD_compressBound(size));
  const size_t n = ZSTD_compressCCtx(ctx, out->data(), out->size(), data, size, level);
  if (ZSTD_isError(n)) {
    std::fprintf(stderr, "zstd: %s\n", ZSTD_getErrorName(n));
    return false;
  }
  out->resize(n);
  return true;
}

bool Decompress(ZSTD_DCtx* ctx, const std::vector<uint8_t>& in, void* out, size_t size) {
  const size_t n = ZSTD_decompressDCtx(ctx, out, size, in.data(), in.size());
  if (ZSTD_isError(n) || n != size) {
    std::fprintf(stderr, "zstd decompress: %s\n", ZSTD_isError(n) ? ZSTD_getErrorName(n) : "size");
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quantized positions + zstd per frame (or lossless float32 + zstd)"};
  std::string dir;
  int bits = 12;
  int level = 19;
  app.add_option("dir", dir, "animation folder")->required();
  app.add_option("--bits", bits, "bits per coordinate; 0 = raw float32 (lossless)")
      ->check(CLI::Range(0, 16));
  app.add_option("--level", level, "zstd level")->check(CLI::Range(1, 22));
  CLI11_PARSE(app, argc, argv);

  ddc::AnimatedMesh original;
  if (!ddc::bench::ReadInput(dir, &original)) return 1;
  ddc::bench::RunReport report;
  report.method = bits == 0 ? "zstd-float" : "quant-zstd";
  report.params = "bits=" + std::to_string(bits) + " level=" + std::to_string(level);
  report.rss_input_kb = ddc::bench::PeakRssKb();
  const uint32_t V = original.num_vertices;
  const uint32_t F = original.num_frames;
  const size_t frame_values = size_t{V} * 3;
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_DCtx* dctx = ZSTD_createDCtx();
  ddc::AnimatedMesh decoded = original;
  std::fill(decoded.positions.begin(), decoded.positions.end(), 0.0f);
  int rc = 0;

  if (bits == 0) {
    std::vector<uint8_t> raw(original.positions.size() * 4 + original.triangles.size() * 4);
    std::memcpy(raw.data(), original.positions.data(), original.positions.size() * 4);
    std::memcpy(raw.data() + original.positions.size() * 4, original.triangles.data(),
                original.triangles.size() * 4);
    std::vector<uint8_t> packed;
    auto start = ddc::bench::Clock::now();
    if (!Compress(cctx, raw.data(), raw.size(), level, &packed)) return 1;
    report.encode_s = ddc::bench::SecondsSince(start);
    report.rss_encode_kb = ddc::bench::PeakRssKb();
    report.bytes = packed.size() + 8;  // + V, F
    std::vector<uint8_t> unpacked(raw.size());
    start = ddc::bench::Clock::now();
    if (!Decompress(dctx, packed, unpacked.data(), unpacked.size())) return 1;
    std::memcpy(decoded.positions.data(), unpacked.data(), decoded.positions.size() * 4);
    report.decode_s = ddc::bench::SecondsSince(start);
    report.extra = {{"raw_bytes", static_cast<double>(raw.size())}};
  } else {
    // Box of all frames, per axis.
    float lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = original.positions[k];
    for (size_t i = 0; i < original.positions.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], original.positions[i]);
      hi[i % 3] = std::max(hi[i % 3], original.positions[i]);
    }
    const double levels = std::ldexp(1.0, bits) - 1.0;
    double scale[3];
    for (int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? (double{hi[k]} - lo[k]) / levels : 1.0;

    std::vector<std::vector<uint8_t>> packed(F);
    std::vector<uint8_t> index_packed;
    std::vector<uint16_t> q(frame_values);
    auto start = ddc::bench::Clock::now();
    if (!Compress(cctx, original.triangles.data(), original.triangles.size() * 4, level,
                  &index_packed))
      return 1;
    for (uint32_t f = 0; f < F; ++f) {
      const float* p = original.frame(f);
      for (size_t i = 0; i < frame_values; ++i) {
        const double t = std::round((double{p[i]} - lo[i % 3]) / scale[i % 3]);
        q[i] = static_cast<uint16_t>(std::clamp(t, 0.0, levels));
      }
      // Host order is little endian on every machine we run (x86-64, arm64).
      if (!Compress(cctx, q.data(), q.size() * 2, level, &packed[f])) return 1;
    }
    report.encode_s = ddc::bench::SecondsSince(start);
    report.rss_encode_kb = ddc::bench::PeakRssKb();
    uint64_t position_bytes = 0;
    for (const auto& frame : packed) position_bytes += frame.size();
    report.bytes = kHeaderBytes + index_packed.size() + position_bytes;

    start = ddc::bench::Clock::now();
    std::vector<uint32_t> triangles(original.triangles.size());
    if (!Decompress(dctx, index_packed, triangles.data(), triangles.size() * 4)) return 1;
    for (uint32_t f = 0; f < F; ++f) {
      if (!Decompress(dctx, packed[f], q.data(), q.size() * 2)) return 1;
      float* out = decoded.frame(f);
      for (size_t i = 0; i < frame_values; ++i) {
        out[i] = static_cast<float>(lo[i % 3] + q[i] * scale[i % 3]);
      }
    }
    report.decode_s = ddc::bench::SecondsSince(start);
    if (triangles != original.triangles) {
      std::fprintf(stderr, "index buffer did not round-trip\n");
      rc = 1;
    }
    report.extra = {{"index_bytes", static_cast<double>(index_packed.size())},
                    {"position_bytes", static_cast<double>(position_bytes)}};
  }
  report.rss_peak_kb = ddc::bench::PeakRssKb();
  ZSTD_freeCCtx(cctx);
  ZSTD_freeDCtx(dctx);
  if (rc != 0) return rc;
  if (bits == 0 && decoded.positions != original.positions) {
    std::fprintf(stderr, "lossless round trip differs\n");
    return 1;
  }
  return ddc::bench::CompareAndPrint(original, decoded, report);
}
