// SPDX-License-Identifier: Apache-2.0
#include "ddcodec/options.h"

#include <cmath>
#include <string>

namespace ddc {
namespace {

Status OutOfRange(const std::string& field, const std::string& range) {
  return Status(StatusCode::kInvalidArgument, "option " + field + " must be " + range);
}

}  // namespace

const char* StreamSectionName(StreamSection section) {
  switch (section) {
    case StreamSection::kConnectivity:
      return "connectivity";
    case StreamSection::kMean:
      return "mean";
    case StreamSection::kBasis:
      return "basis";
    case StreamSection::kWeights:
      return "weights";
    case StreamSection::kAverageFrame:
      return "average_frame";
    case StreamSection::kAnchors:
      return "anchors";
    case StreamSection::kDeltas:
      return "deltas";
    case StreamSection::kMetadata:
      return "metadata";
    case StreamSection::kContainer:
      return "container";
    case StreamSection::kAttributes:
      return "attributes";
  }
  return "unknown";
}

Status ValidateEncoderOptions(const EncoderOptions& o) {
  if (!IsStreamLaplacian(o.laplacian)) {
    return OutOfRange("laplacian", "a stream kind (" + LaplacianKindNames(IsStreamLaplacian) +
                                       "), got " + LaplacianKindName(o.laplacian));
  }
  if (o.basis_size == 0 && !(o.target_pca_kg > 0 && std::isfinite(o.target_pca_kg))) {
    return OutOfRange("target_pca_kg", "positive and finite when basis_size is 0");
  }
  if (o.basis_bits < 8 || o.basis_bits > 24) return OutOfRange("basis_bits", "in 8..24");
  if (!(o.delta_step >= 0) || !std::isfinite(o.delta_step)) {
    return OutOfRange("delta_step", "finite and >= 0");
  }
  if (o.delta_step == 0 && (o.delta_bits < 1 || o.delta_bits > 30)) {
    return OutOfRange("delta_bits", "in 1..30");
  }
  if (o.weight_bits != 0 && (o.weight_bits < 4 || o.weight_bits > 20)) {
    return OutOfRange("weight_bits", "0 (automatic) or in 4..20");
  }
  if (!(o.dd_ridge >= 0) || !std::isfinite(o.dd_ridge)) {
    return OutOfRange("dd_ridge", "finite and >= 0");
  }
  if (o.average_frame_bits < 4 || o.average_frame_bits > 24) {
    return OutOfRange("average_frame_bits", "in 4..24");
  }
  if (o.texcoord_bits > 24) return OutOfRange("texcoord_bits", "0 (exact) or in 1..24");
  if (o.color_bits < 1 || o.color_bits > 16) return OutOfRange("color_bits", "in 1..16");
  if (o.keep_order != OrderMode::kAll && o.keep_order != OrderMode::kVertices &&
      o.keep_order != OrderMode::kNone) {
    return OutOfRange("keep_order", "all, vertices or none");
  }
  return OkStatus();
}

}  // namespace ddc
