// SPDX-License-Identifier: Apache-2.0
// Where a decode's time goes: the decoder's stages timed separately on one .ddm stream,
// median of --repeat runs (the stream is read once; no file writing).
//   decode_stages anim.ddm [--repeat 7] [--threads 0]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "codec/stream_decoder.h"
#include "ddcodec/decoder.h"

namespace {

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"time the decoder's stages on one .ddm stream"};
  std::string path;
  unsigned repeat = 7;
  unsigned threads = 0;
  app.add_option("stream", path, ".ddm file")->required();
  app.add_option("--repeat", repeat, "runs; the median is printed")->capture_default_str();
  app.add_option("--threads", threads, "decoder threads; 0 = all cores")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 2;
  }
  std::vector<double> symbols_s, operator_s, factor_s, solve_s, basis_s, synthesize_s, total_s;
  for (unsigned i = 0; i < std::max(1u, repeat); ++i) {
    auto start = std::chrono::steady_clock::now();
    const auto symbols =
        ddc::codec::DecodeSymbols(bytes.data(), bytes.size(), ddc::DecoderLimits());
    if (!symbols.ok()) {
      std::fprintf(stderr, "%s\n", symbols.status().ToString().c_str());
      return 3;
    }
    symbols_s.push_back(Seconds(start));
    ddc::codec::ReconstructTimings t;
    const auto model = ddc::codec::Reconstruct(symbols.value(), &t, threads);
    if (!model.ok()) {
      std::fprintf(stderr, "%s\n", model.status().ToString().c_str());
      return 3;
    }
    operator_s.push_back(t.operator_s);
    factor_s.push_back(t.factor_s);
    solve_s.push_back(t.solve_s);
    basis_s.push_back(t.basis_s);
    // The public path end to end, and its frame synthesis alone.
    start = std::chrono::steady_clock::now();
    const auto decoder = ddc::FrameDecoder::Open(bytes.data(), bytes.size(), ddc::DecoderLimits(),
                                                 ddc::DecoderOptions{threads});
    const double open_s = Seconds(start);
    if (!decoder.ok()) return 3;
    start = std::chrono::steady_clock::now();
    const auto frames = decoder.value().Frames(0, decoder.value().num_frames());
    synthesize_s.push_back(Seconds(start));
    if (!frames.ok()) return 3;
    total_s.push_back(open_s + synthesize_s.back());
  }
  std::printf("stage            median s\n");
  std::printf(
      "symbols          %.4f   (container, connectivity, basis, weights, anchors, deltas)\n",
      Median(symbols_s));
  std::printf("operator         %.4f\n", Median(operator_s));
  std::printf("factor           %.4f   (N = L~^T L~, CHOLMOD)\n", Median(factor_s));
  std::printf("solve            %.4f\n", Median(solve_s));
  std::printf("basis            %.4f\n", Median(basis_s));
  std::printf("synthesize       %.4f   (all frames, mean + C B^T)\n", Median(synthesize_s));
  std::printf("Decode total     %.4f   (FrameDecoder::Open + Frames, i.e. ddc::Decode)\n",
              Median(total_s));
  return 0;
}
