// SPDX-License-Identifier: Apache-2.0
#include "codec/stream_parameters_shared.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "base/status_macros.h"
#include "codec/integer_math_shared.h"
#include "pca/basis_shared.h"

namespace ddc::codec {
namespace {

// Version 3 added the mean origin (pca/basis_shared.h) after the mean step.
constexpr uint16_t kFirstVersionWithMeanOrigin = 3;

}  // namespace

bool KindSendsWeights(LaplacianKind kind) {
  return kind == LaplacianKind::kDd || kind == LaplacianKind::kDdAsymmetric;
}

bool KindSendsAverageFrame(LaplacianKind kind) {
  return kind == LaplacianKind::kMeanValueAverage || kind == LaplacianKind::kCotanAverage;
}

uint32_t HeaderFlags(LaplacianKind kind, OrderMode order) {
  return (KeepsVertexOrder(order) ? kHeaderFlagVertexOrderKept : 0u) |
         (order == OrderMode::kVertices ? kHeaderFlagCoderFaceOrder : 0u) |
         (static_cast<uint32_t>(kind) << kHeaderLaplacianShift);
}

Result<OrderMode> OrderModeFromHeaderFlags(uint32_t flags) {
  const bool vertices = (flags & kHeaderFlagVertexOrderKept) != 0;
  const bool coder_faces = (flags & kHeaderFlagCoderFaceOrder) != 0;
  DDC_FAIL_IF(coder_faces && !vertices, kCorruptData,
              "header: faces in the coder's order flagged without the vertex order");
  return !vertices ? OrderMode::kNone : coder_faces ? OrderMode::kVertices : OrderMode::kAll;
}

Result<LaplacianKind> LaplacianKindFromHeaderFlags(uint32_t flags) {
  DDC_FAIL_IF((flags & ~kHeaderKnownFlags) != 0, kCorruptData, "header: unknown flag bits");
  const uint32_t kind = (flags >> kHeaderLaplacianShift) & 0xFFu;
  DDC_FAIL_IF(!IsStreamLaplacian(static_cast<LaplacianKind>(kind)), kCorruptData,
              "header: unknown Laplacian kind " + std::to_string(kind));
  return static_cast<LaplacianKind>(kind);
}

namespace {

// "parameters: NAME VALUE outside [2^LO, 2^HI]" unless value is in that range.
Status CheckInPowersOfTwo(const char* name, double value, int lo, int hi) {
  if (value >= std::ldexp(1.0, lo) && value <= std::ldexp(1.0, hi)) return OkStatus();
  char text[160];
  std::snprintf(text, sizeof text, "parameters: %s %.9g outside [2^%d, 2^%d]", name, value, lo, hi);
  return Status(StatusCode::kCorruptData, text);
}

}  // namespace

Status CheckParameterBounds(const StreamParameters& p) {
  DDC_RETURN_IF_ERROR(
      CheckInPowersOfTwo("mean step", p.mean_step, kMinStepExponent, kMaxMeanStepExponent));
  DDC_RETURN_IF_ERROR(
      CheckInPowersOfTwo("delta step", p.delta_step, kMinStepExponent, kMaxDeltaStepExponent));
  return CheckInPowersOfTwo("anchor weight", p.anchor_weight, -kMaxAnchorWeightExponent,
                            kMaxAnchorWeightExponent);
}

std::vector<uint8_t> SerializeStreamParameters(const StreamParameters& parameters) {
  bitstream::ByteWriter out;
  out.WriteU8(parameters.basis_bits);
  out.WriteU64(DoubleToBits(parameters.mean_step));
  for (const int64_t origin : parameters.mean_origin) out.WriteU64(static_cast<uint64_t>(origin));
  out.WriteU8(parameters.weight_bits);
  out.WriteU64(DoubleToBits(parameters.delta_step));
  out.WriteU64(DoubleToBits(parameters.anchor_weight));
  out.WriteVarint(parameters.num_anchors);
  return out.Take();
}

Result<StreamParameters> ParseStreamParameters(const uint8_t* data, size_t size, LaplacianKind kind,
                                               uint32_t num_vertices, uint16_t format_version) {
  bitstream::ByteReader in(data, size);
  StreamParameters p;
  p.laplacian = kind;
  DDC_ASSIGN_OR_RETURN(p.basis_bits, in.ReadU8());
  DDC_FAIL_IF(p.basis_bits < 8 || p.basis_bits > 24, kCorruptData,
              "parameters: basis bits out of range");
  DDC_ASSIGN_OR_RETURN(const uint64_t mean_step_bits, in.ReadU64());
  p.mean_step = BitsToDouble(mean_step_bits);
  DDC_FAIL_IF(!std::isfinite(p.mean_step) || !(p.mean_step > 0), kCorruptData,
              "parameters: mean step not positive");
  if (format_version >= kFirstVersionWithMeanOrigin) {
    for (int64_t& origin : p.mean_origin) {
      DDC_ASSIGN_OR_RETURN(const uint64_t bits, in.ReadU64());
      origin = static_cast<int64_t>(bits);
      DDC_FAIL_IF(origin < -pca::kMaxMeanOrigin || origin > pca::kMaxMeanOrigin, kCorruptData,
                  "parameters: mean origin " + std::to_string(origin) + " beyond 2^52 steps");
    }
  }
  DDC_ASSIGN_OR_RETURN(p.weight_bits, in.ReadU8());
  if (KindSendsWeights(p.laplacian)) {
    DDC_FAIL_IF(p.weight_bits < 4 || p.weight_bits > 20, kCorruptData,
                "parameters: weight bits out of range");
  } else {
    DDC_FAIL_IF(p.weight_bits != 0, kCorruptData,
                "parameters: weight bits for a kind without weights");
  }
  DDC_ASSIGN_OR_RETURN(const uint64_t step_bits, in.ReadU64());
  p.delta_step = BitsToDouble(step_bits);
  DDC_FAIL_IF(!std::isfinite(p.delta_step) || !(p.delta_step > 0), kCorruptData,
              "parameters: delta step not positive");
  DDC_ASSIGN_OR_RETURN(const uint64_t weight_bits, in.ReadU64());
  p.anchor_weight = BitsToDouble(weight_bits);
  DDC_FAIL_IF(!std::isfinite(p.anchor_weight) || !(p.anchor_weight > 0), kCorruptData,
              "parameters: anchor weight not positive");
  DDC_ASSIGN_OR_RETURN(const uint64_t anchors, in.ReadVarint());
  DDC_FAIL_IF(anchors == 0 || anchors > num_vertices, kCorruptData,
              "parameters: anchor count out of range");
  p.num_anchors = static_cast<uint32_t>(anchors);
  DDC_FAIL_IF(!in.AtEnd(), kCorruptData, "parameters: trailing bytes");
  DDC_RETURN_IF_ERROR(CheckParameterBounds(p));
  return p;
}

}  // namespace ddc::codec
