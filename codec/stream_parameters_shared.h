// SPDX-License-Identifier: Apache-2.0
// The parameters chunk: what the decoder must know before it can read the other chunks.
#ifndef DDC_CODEC_STREAM_PARAMETERS_SHARED_H_
#define DDC_CODEC_STREAM_PARAMETERS_SHARED_H_

#include <array>
#include <cstdint>
#include <vector>

#include "bitstream/byte_io.h"
#include "ddcodec/options.h"
#include "ddcodec/status.h"

namespace ddc::codec {

// The container header's flags: bit 0 = vertex order kept, bit 1 = faces in the coder's order
// (only with bit 0: OrderMode::kVertices), bits 8..15 = LaplacianKind.
inline constexpr uint32_t kHeaderFlagVertexOrderKept = 1u << 0;
inline constexpr uint32_t kHeaderFlagCoderFaceOrder = 1u << 1;
inline constexpr int kHeaderLaplacianShift = 8;
inline constexpr uint32_t kHeaderKnownFlags =
    kHeaderFlagVertexOrderKept | kHeaderFlagCoderFaceOrder | (0xFFu << kHeaderLaplacianShift);

uint32_t HeaderFlags(LaplacianKind kind, OrderMode order);
// Errors: kCorruptData for bit 1 without bit 0.
Result<OrderMode> OrderModeFromHeaderFlags(uint32_t flags);
// Errors: kCorruptData for unknown flag bits or an unknown Laplacian kind.
Result<LaplacianKind> LaplacianKindFromHeaderFlags(uint32_t flags);

// The parameters chunk's fields (the Laplacian kind travels in the header flags).
struct StreamParameters {
  LaplacianKind laplacian = LaplacianKind::kDd;  // from the header
  uint8_t basis_bits = 16;                       // basis quantizer (pca/basis_shared.h), 8..24
  double mean_step = 0;                  // mean trajectory quantization step, input units, > 0
  std::array<int64_t, 3> mean_origin{};  // per-axis origin of the mean integers, in mean steps
                                         // (format version >= 3; 0 in version 2)
  uint8_t weight_bits = 0;               // DD kinds: 4..20; otherwise 0
  double delta_step = 0;                 // quantization step of δ and anchor coefficients, > 0
  double anchor_weight = 1.0;            // ω of the anchor rows in the normal equations, > 0
  uint32_t num_anchors = 0;              // 1..V
};

// Bounds of the f64 fields (docs/FORMAT.md, "Parameters chunk"), as powers of two. The steps
// keep every dequantized integer (|mean| < 2^28, |δ| and |anchor| < 2^30) a finite float32 and
// the arithmetic out of the subnormal range, where it is slow; ω keeps ω² and ω²·values far
// inside the double range (the reference encoder writes ω = 1). A finite but absurd value
// (a mean step of 1e35) would otherwise decode to infinite coordinates. (A version-3 mean
// origin, up to 2^52 steps, can still carry the mean past FLT_MAX: the decoder's check of
// the synthesized frames catches that.)
inline constexpr int kMinStepExponent = -126;        // 2^-126: the smallest normal float32
inline constexpr int kMaxMeanStepExponent = 99;      // 2^99 · 2^28 < FLT_MAX
inline constexpr int kMaxDeltaStepExponent = 97;     // 2^97 · 2^30 < FLT_MAX
inline constexpr int kMaxAnchorWeightExponent = 32;  // ω in [2^-32, 2^32]

// kCorruptData naming the field and its value when mean_step, delta_step or anchor_weight is
// outside its bounds (NaN and infinities included). The encoder runs it too, so that it never
// writes a stream its decoder refuses.
Status CheckParameterBounds(const StreamParameters& parameters);

// The chunk as the current format version (bitstream::kContainerFormatVersion) lays it out.
std::vector<uint8_t> SerializeStreamParameters(const StreamParameters& parameters);
// Errors: kCorruptData for out-of-range fields (CheckParameterBounds) or trailing bytes;
// kTruncated.
// num_vertices bounds num_anchors; format_version (>= 2) says whether the mean origin is
// present (version 3 on). Safe on untrusted input.
Result<StreamParameters> ParseStreamParameters(const uint8_t* data, size_t size, LaplacianKind kind,
                                               uint32_t num_vertices, uint16_t format_version);

bool KindSendsWeights(LaplacianKind kind);       // dd, dd-asym
bool KindSendsAverageFrame(LaplacianKind kind);  // mv-average, cotan-average

}  // namespace ddc::codec

#endif  // DDC_CODEC_STREAM_PARAMETERS_SHARED_H_
