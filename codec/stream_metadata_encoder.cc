// SPDX-License-Identifier: Apache-2.0
#include "codec/stream_metadata_encoder.h"

#include <charconv>
#include <cmath>
#include <cstdint>

#include "base/frame_times.h"
#include "bitstream/byte_io.h"
#include "codec/integer_math_shared.h"
#include "ddcodec/version.h"

namespace ddc::codec {
namespace {

std::string Number(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

void AppendFloat64(std::string* out, double value) {
  uint8_t bytes[8];
  bitstream::StoreLe64(DoubleToBits(value), bytes);
  out->append(reinterpret_cast<const char*>(bytes), sizeof bytes);
}

// start + f * step as every decoder computes it, when that reproduces every time to a
// millionth of a step plus float32 rounding (times read from float32 files, such as MDD's,
// are uniform only to that): 17 bytes instead of 8 per frame.
bool UniformTimes(const std::vector<double>& times, double* start, double* step) {
  const size_t F = times.size();
  if (F < 2) return false;
  *start = times.front();
  *step = (times.back() - times.front()) / static_cast<double>(F - 1);
  if (!std::isfinite(*step) || !(*step > 0)) return false;
  std::vector<double> uniform(F);
  for (size_t f = 0; f < F; ++f) {
    uniform[f] = *start + static_cast<double>(f) * *step;
    const double tolerance = 1e-6 * *step + 0x1p-24 * std::abs(times[f]);
    if (!(std::abs(uniform[f] - times[f]) <= tolerance)) return false;
  }
  return base::CheckFrameTimes(uniform, static_cast<uint32_t>(F)).ok();
}

}  // namespace

std::string FrameTimesValue(const std::vector<double>& times) {
  std::string value;
  double start = 0, step = 0;
  if (UniformTimes(times, &start, &step)) {
    value.push_back(static_cast<char>(kFrameTimesUniform));
    AppendFloat64(&value, start);
    AppendFloat64(&value, step);
  } else {
    value.push_back(static_cast<char>(kFrameTimesList));
    for (const double t : times) AppendFloat64(&value, t);
  }
  return value;
}

bitstream::Metadata StreamMetadata(const std::vector<std::string>& frame_names,
                                   const std::vector<double>& frame_times,
                                   const EncoderOptions& options, const EncodeStats& stats) {
  bitstream::Metadata m;
  m.emplace_back(kEncoderVersionKey, std::string("ddcodec ") + kVersionString);
  m.emplace_back("option.laplacian", LaplacianKindName(options.laplacian));
  m.emplace_back("option.basis_size", std::to_string(stats.basis_size));
  m.emplace_back("option.basis_bits", std::to_string(options.basis_bits));
  m.emplace_back("option.delta_step", Number(stats.delta_step));
  m.emplace_back("option.delta_bits", std::to_string(options.delta_bits));
  m.emplace_back("option.anchor_count", std::to_string(stats.anchor_count));
  m.emplace_back("option.weight_bits", std::to_string(options.weight_bits));
  m.emplace_back("option.dd_ridge", Number(options.dd_ridge));
  m.emplace_back("option.average_frame_bits", std::to_string(options.average_frame_bits));
  m.emplace_back("option.keep_order", OrderModeName(options.keep_order));
  if (!frame_names.empty()) {
    std::string joined;
    for (size_t f = 0; f < frame_names.size(); ++f) {
      if (f > 0) joined += '\n';
      joined += frame_names[f];
    }
    m.emplace_back(kFrameNamesKey, std::move(joined));
  }
  if (!frame_times.empty()) m.emplace_back(kFrameTimesKey, FrameTimesValue(frame_times));
  return m;
}

}  // namespace ddc::codec
