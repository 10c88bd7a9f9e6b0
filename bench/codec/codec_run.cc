// SPDX-License-Identifier: Apache-2.0
// One encode -> decode -> compare run of ddcodec on an animation folder, printing bytes and
// bpfv per section, timings per stage, KG and STED. The codec's benchmark driver (issue 7);
// rate-distortion sweeps call it once per point.
//   codec_run DIR [--laplacian dd] [--basis-size 55] [--basis-bits 18] [--delta-bits 11]
//             [--delta-step S] [--anchors N] [--weight-bits 10] [--ridge 1e-4] [--threads N]
//             [--json]
// --json prints the line bench/rd_sweep parses (fields: bench/baselines/bench_common.h; the
// bpfv of every section and the parameters actually used are in "extra").
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>

#include "bench/baselines/bench_common.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"

namespace {

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"encode, decode and compare one animation folder with ddcodec"};
  std::string dir;
  std::string kind_name = "dd";
  ddc::EncoderOptions options;
  bool json = false;
  app.add_option("dir", dir, "animation folder")->required();
  app.add_option("--laplacian", kind_name,
                 "dd, dd-asym, mv-average, cotan-average, tutte, kirchhoff");
  app.add_option("--basis-size", options.basis_size, "r (0: from --target-pca-kg)");
  app.add_option("--target-pca-kg", options.target_pca_kg, "KG of the PCA alone when r = 0");
  app.add_option("--basis-bits", options.basis_bits);
  app.add_option("--delta-bits", options.delta_bits, "step = bbox diagonal * 2^-bits");
  app.add_option("--delta-step", options.delta_step, "absolute step (overrides --delta-bits)");
  app.add_option("--anchors", options.anchor_count, "0: V/50");
  app.add_option("--weight-bits", options.weight_bits);
  app.add_option("--ridge", options.dd_ridge);
  app.add_option("--average-frame-bits", options.average_frame_bits);
  app.add_option("--threads", options.threads, "encoder threads (0: all cores)");
  app.add_flag("--json", json, "one JSON object instead of text");
  CLI11_PARSE(app, argc, argv);
  const auto kind = ddc::ParseLaplacianKind(kind_name, ddc::IsStreamLaplacian);
  if (!kind.ok()) {
    std::fprintf(stderr, "%s\n", kind.status().ToString().c_str());
    return 2;
  }
  options.laplacian = kind.value();

  const auto read = ddc::ReadAnimationFolder(dir);
  if (!read.ok()) {
    std::fprintf(stderr, "%s\n", read.status().ToString().c_str());
    return 1;
  }
  const ddc::AnimatedMesh& original = read.value().animation;
  const long rss_input_kb = ddc::bench::PeakRssKb();
  auto start = std::chrono::steady_clock::now();
  const auto stream = ddc::Encode(original, options);
  const double encode_s = Seconds(start);
  const long rss_encode_kb = ddc::bench::PeakRssKb();
  if (!stream.ok()) {
    std::fprintf(stderr, "encode: %s\n", stream.status().ToString().c_str());
    return 1;
  }
  start = std::chrono::steady_clock::now();
  const auto decoded = ddc::Decode(stream.value().bytes.data(), stream.value().bytes.size());
  const double decode_s = Seconds(start);
  const long rss_peak_kb = ddc::bench::PeakRssKb();
  if (!decoded.ok()) {
    std::fprintf(stderr, "decode: %s\n", decoded.status().ToString().c_str());
    return 1;
  }
  const ddc::EncodeStats& s = stream.value().stats;
  if (json) {
    ddc::bench::RunReport report;
    report.method = kind_name;
    report.params = "r=" + std::to_string(options.basis_size) +
                    " basis_bits=" + std::to_string(options.basis_bits) +
                    " delta_bits=" + std::to_string(options.delta_bits) +
                    " anchors=" + std::to_string(options.anchor_count);
    if (options.delta_step > 0)
      report.params += " delta_step=" + std::to_string(options.delta_step);
    report.bytes = s.total_bytes;
    report.encode_s = encode_s;
    report.decode_s = decode_s;
    report.rss_input_kb = rss_input_kb;
    report.rss_encode_kb = rss_encode_kb;
    report.rss_peak_kb = rss_peak_kb;
    report.extra = {{"basis_size", s.basis_size},
                    {"anchor_count", s.anchor_count},
                    {"delta_step", s.delta_step},
                    {"pca_kg", s.pca_kg},
                    {"dd_ridge_used", s.dd_ridge_used}};
    for (const auto& section : s.sections) {
      const std::string name = ddc::StreamSectionName(section.id);
      report.extra.push_back({name + "_bpfv", section.bpfv});
    }
    for (const auto& t : s.timings) report.extra.push_back({"time_" + t.name + "_s", t.seconds});
    return ddc::bench::CompareAndPrint(original, decoded.value(), report);
  }
  const auto quality = ddc::CompareAnimations(original, decoded.value());
  if (!quality.ok()) {
    std::fprintf(stderr, "compare: %s\n", quality.status().ToString().c_str());
    return 1;
  }
  const ddc::QualityReport& q = quality.value();
  std::printf(
      "%s: V=%u F=%u r=%u anchors=%u components=%u step=%.6g pca_kg=%.4f encoder_kg=%.4f "
      "ridge=%.3g\n",
      kind_name.c_str(), original.num_vertices, original.num_frames, s.basis_size, s.anchor_count,
      s.num_components, s.delta_step, s.pca_kg, s.kg, s.dd_ridge_used);
  for (const auto& section : s.sections) {
    std::printf("  %-14s %10llu B %8.4f bpfv\n", ddc::StreamSectionName(section.id),
                static_cast<unsigned long long>(section.bytes), section.bpfv);
  }
  std::printf("  %-14s %10llu B %8.4f bpfv\n", "total",
              static_cast<unsigned long long>(s.total_bytes), s.total_bpfv);
  for (const auto& t : s.timings) std::printf("  time %-14s %.3f s\n", t.name.c_str(), t.seconds);
  std::printf("  encode %.3f s, decode %.3f s\n", encode_s, decode_s);
  std::printf("  KG %.4f %%  STED %.5f (s %.5f, t %.3f)  RMSE %.3g diag\n", q.kg, q.sted,
              q.sted_spatial, q.sted_temporal, q.rmse);
  return 0;
}
