// SPDX-License-Identifier: Apache-2.0
// One-off generator of tests/golden/v<N>/ codec streams: writes <name>.ddm, <name>.ref.f32
// (the decoded positions, float32 little-endian, frame-major) and expected_codec.json.
// Golden files are never edited once committed: a format change adds a new directory.
//   make_codec_golden OUT_DIR
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/stream_decoder.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "tests/codec/golden_streams.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_codec_golden OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  nlohmann::json expected = nlohmann::json::object();
  for (const auto& golden : ddc::testing::CodecGoldenStreams()) {
    const ddc::AnimatedMesh animation = golden.animation();
    const auto stream = ddc::Encode(animation, golden.options);
    if (!stream.ok()) {
      std::fprintf(stderr, "%s: %s\n", golden.name.c_str(), stream.status().ToString().c_str());
      return 1;
    }
    const auto& bytes = stream.value().bytes;
    const auto symbols = ddc::codec::DecodeSymbols(bytes.data(), bytes.size(), {});
    const auto decoded = ddc::Decode(bytes.data(), bytes.size());
    if (!symbols.ok() || !decoded.ok()) return 1;
    std::ofstream(dir + "/" + golden.name + ".ddm", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    std::ofstream(dir + "/" + golden.name + ".ref.f32", std::ios::binary)
        .write(reinterpret_cast<const char*>(decoded.value().positions.data()),
               static_cast<std::streamsize>(decoded.value().positions.size() * sizeof(float)));
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(ddc::codec::SymbolLayerHash(symbols.value())));
    expected[golden.name] = {{"size", bytes.size()},
                             {"symbol_hash", hash},
                             {"encoder_kg", stream.value().stats.kg},
                             // Decoders agree within floating-point tolerance, not bit for bit.
                             {"max_abs_error", 1e-4},
                             {"rmse", 1e-5}};
    // Version 5 on: the times Decode must return (the test compares them exactly).
    if (!decoded.value().frame_times.empty()) {
      expected[golden.name]["frame_times"] = decoded.value().frame_times;
    }
    // Version 6 on: what the attributes chunk holds (the symbol hash covers the values).
    const ddc::MeshAttributes& a = decoded.value().attributes;
    if (!a.empty()) {
      expected[golden.name]["attributes"] = {{"polygons", a.polygon_sizes.size()},
                                             {"texcoords", a.texcoords.size() / 2},
                                             {"color_channels", a.color_channels},
                                             {"groups", a.group_names.size()},
                                             {"materials", a.material_names.size()}};
    }
    std::printf("%s: %zu bytes, KG %.4f %%\n", golden.name.c_str(), bytes.size(),
                stream.value().stats.kg);
  }
  std::ofstream(dir + "/expected_codec.json") << expected.dump(2) << "\n";
  return 0;
}
