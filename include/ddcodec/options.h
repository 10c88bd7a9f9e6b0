// SPDX-License-Identifier: Apache-2.0
// What the encoder can be asked to do, and what it reports back.
#ifndef DDCODEC_OPTIONS_H_
#define DDCODEC_OPTIONS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/export.h"
#include "ddcodec/laplacian_kind.h"
#include "ddcodec/order_mode.h"
#include "ddcodec/status.h"

namespace ddc {

inline constexpr uint32_t kAutoWeightBits = 8;
inline constexpr uint32_t kFallbackWeightBits = 12;

struct EncoderOptions {
  LaplacianKind laplacian = LaplacianKind::kDd;

  // Number r of principal trajectories. 0: the smallest r whose PCA alone reaches
  // `target_pca_kg` (KG error in percent, see ddcodec/metrics.h), capped by rank.
  uint32_t basis_size = 0;
  double target_pca_kg = 0.2;
  // Bits per basis value (orthonormal basis entries lie in [-1, 1]); 8..24.
  uint32_t basis_bits = 16;

  // δ quantization: one uniform step for all r coefficient columns. `delta_step` > 0 is
  // absolute, in input units; otherwise step = diagonal of the first frame's bounding box
  // (over the vertices that triangles reference: EncodeStats::reference_diagonal) times
  // 2^-delta_bits (so +1 bit halves the step). delta_bits in 1..30.
  double delta_step = 0.0;
  uint32_t delta_bits = 11;

  // Anchor vertices whose coefficients are sent directly: at least one per connected
  // component; 0 picks max(components, V / 50).
  uint32_t anchor_count = 0;

  // DD only: bits of fixed-point precision per weight (weight = integer / 2^weight_bits),
  // 4..20, or 0 for automatic: kAutoWeightBits, and kFallbackWeightBits when the stream made
  // with those does not decode (tiny or degenerate meshes, whose quantized operator can turn
  // singular; that encode is then repeated once). EncodeStats::weight_bits tells which.
  // Why 8 is the default: codec/README.md ("Parameters").
  uint32_t weight_bits = 0;
  // DD only: ridge of the weight fit, finite and >= 0, relative to the mean diagonal of the
  // fit's least-squares normal matrix. 0 is the thesis's unregularized DD; the encoder raises
  // the ridge when the data are rank deficient (EncodeStats::dd_ridge_used).
  double dd_ridge = 1e-4;

  // Average-frame kinds only: bits per coordinate of the transmitted average frame.
  uint32_t average_frame_bits = 14;

  // What of the input's order the decoded mesh keeps (ddcodec/order_mode.h): kVertices the
  // vertex numbering, with the faces in the connectivity coder's order and rotation; kAll the
  // face order too (the stream then carries the face permutation); kNone neither, and the
  // library does not expose the correspondence with the input.
  OrderMode keep_order = OrderMode::kVertices;

  // The input's MeshAttributes (ddcodec/mesh_attributes.h), when it has any: bits per texture
  // coordinate, 1..24, quantized over their bounding box (error at most half a step), or 0 to
  // keep the float32 values exactly; bits per colour channel, 1..16 (8 restores 8-bit colours
  // exactly). Polygons and face labels are always exact.
  uint32_t texcoord_bits = 12;
  uint32_t color_bits = 8;

  // Worker threads for encoding; 0 = hardware concurrency. The output bytes do not depend
  // on it.
  uint32_t threads = 0;
};

// Checks ranges of every field; kInvalidArgument naming the field otherwise.
DDC_EXPORT Status ValidateEncoderOptions(const EncoderOptions& options);

// The parts of a stream that EncodeStats accounts for, in the order they are listed.
enum class StreamSection : int {
  kConnectivity = 0,
  kMean = 1,
  kBasis = 2,
  kWeights = 3,       // DD kinds: the operator's weights
  kAverageFrame = 4,  // average-frame kinds: the temporal mean frame
  kAnchors = 5,
  kDeltas = 6,
  kMetadata = 7,
  kContainer = 8,   // framing and checksums
  kAttributes = 9,  // polygons, texture coordinates, colours and face labels
};

// "connectivity", "mean", "basis", "weights", "average_frame", "anchors", "deltas",
// "metadata", "container", "attributes"; "unknown" for any other value. Never null.
DDC_EXPORT const char* StreamSectionName(StreamSection section);

// Where the bytes of a stream went.
struct SectionSize {
  StreamSection id = StreamSection::kConnectivity;
  uint64_t bytes = 0;
  double bpfv = 0;  // bits per frame and vertex: 8 * bytes / (F * V)
};

struct StageTime {
  std::string name;  // "pca", "laplacian", "quantize", "entropy_coding", ...
  double seconds = 0;
};

struct EncodeStats {
  uint64_t total_bytes = 0;
  double total_bpfv = 0;
  std::vector<SectionSize> sections;
  std::vector<StageTime> timings;
  uint32_t basis_size = 0;    // r actually used
  uint32_t anchor_count = 0;  // anchors actually used
  uint32_t weight_bits = 0;   // DD kinds: weight bits actually used; 0 for the other kinds
  uint32_t num_components = 0;
  double delta_step = 0;  // step actually used, input units
  // The unit of relative steps: frame 0's bounding-box diagonal over the vertices some
  // triangle references; unreferenced_vertices were left out of it (but are coded).
  double reference_diagonal = 0;
  uint32_t unreferenced_vertices = 0;
  double pca_kg = 0;         // KG error (percent) of the PCA alone, before δ quantization
  double kg = 0;             // KG error (percent) of what the decoder reconstructs: the
                             // encoder decodes its own stream before returning it
  double dd_ridge_used = 0;  // DD: ridge actually applied (may exceed the request when the
                             // data are rank deficient)
  // Input polygons the stream cannot rebuild as polygons (one with a repeated corner, or
  // whose diagonal is also a side of other triangles): they decode as their triangles.
  uint32_t polygons_triangulated = 0;
};

}  // namespace ddc

#endif  // DDCODEC_OPTIONS_H_
