// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: Encode -> Decode on small animations and options derived from the input.
//
// Input layout (missing bytes read as 0):
//   [0]     procedural kind (% 4) and Laplacian kind ((byte >> 2) % 6)
//   [1]     frames 2 + (% 7), resolution 3 + ((byte >> 4) % 3)
//   [2]     basis size: 0 = automatic (target_pca_kg), 255 = full (3F), else 1 + byte % 3F
//   [3..6]  basis_bits 8 + (% 17), delta_bits 1 + (% 30), weight_bits 4 + (% 17),
//           average_frame_bits 4 + (% 21)
//   [7]     bit 0: keep_order = none, else bit 7: all, else vertices; bits 1..3: anchor_count
//           (0 = automatic); bits 4..5: dd_ridge in {1e-4, 0, 1e-6, 1e-2}; bit 6: second
//           encode with 2 threads
//   [8..9]  procedural seed
//   [10..]  edits, 4 bytes each (at most 64): op % 4, vertex, frame (255 = every frame), arg:
//           0 moves one coordinate by (int8)arg / 32, 1 scales the frame about the origin by
//           arg / 64, 2 puts the vertex on vertex arg (coincident vertices, degenerate
//           triangles), 3 sets one coordinate to (int8)arg / 8.
//
// Invariants (std::abort otherwise):
//   - Encode fails only with kInvalidArgument (the animation or options are outside the
//     documented ranges, no motion, a first frame without extent) or kNumericalFailure, and
//     encoding twice (the second time with other thread counts) gives the same status and
//     identical bytes;
//   - the stream decodes with default limits to the input's shape (V, F, triangle count; the
//     same frame names and the same triangles, as a set when only the vertex order is kept,
//     when the vertex order is kept), with finite positions;
//   - with the vertex order kept, the decoded KG error equals the encoder's stats.kg (the
//     encoder measures its own decode) to within 1e-3 relative + 1e-3 absolute (float32
//     rounding of the output);
//   - the bound the options imply: with full rank (r = 3F <= V), basis_bits >= 20 and an
//     automatic δ step with delta_bits >= 20, PCA is exact up to basis quantization
//     (entries within 2^-20 of an orthonormal basis: PCA KG <= 0.01 %) and δ quantization
//     contributes an error of order step x ||L~^+|| (step = 2^-20 bounding-box diagonal).
//     ||L~^+|| is bounded by the mesh alone for the connectivity Laplacians (Tutte,
//     Kirchhoff: at most a few hundred for these <= 100-vertex meshes), and for every kind
//     on the unedited procedural geometry; the decoded KG must then stay below 0.1 %
//     (codec_roundtrip_test asserts 0.01 % on unedited meshes with 24-bit settings). With
//     edits, the geometric and data-dependent operators (dd, dd-asym, mv-average,
//     cotan-average) have no such bound: coincident vertices make ||L~^+|| arbitrarily large
//     (the fuzzer found cotan-average at KG 0.19 % with 24-bit steps;
//     crashes/roundtrip/cotan_degenerate_amplifies_delta_error), so only the consistency check
//     above applies to them.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/options.h"
#include "ddcodec/procedural.h"

namespace {

struct Bytes {
  const uint8_t* data;
  size_t size;
  uint8_t operator[](size_t i) const { return i < size ? data[i] : 0; }
};

// KG in percent: 100 ||A - A'||_F / ||A - E(A)||_F, E(A) = per-frame, per-coordinate centroid.
double Kg(const ddc::AnimatedMesh& a, const ddc::AnimatedMesh& b) {
  double num = 0, den = 0;
  const uint32_t V = a.num_vertices;
  for (uint32_t f = 0; f < a.num_frames; ++f) {
    for (int k = 0; k < 3; ++k) {
      double mean = 0;
      for (uint32_t v = 0; v < V; ++v) mean += a.frame(f)[3 * v + k];
      mean /= V;
      for (uint32_t v = 0; v < V; ++v) {
        const double d = double{a.frame(f)[3 * v + k]} - b.frame(f)[3 * v + k];
        const double c = a.frame(f)[3 * v + k] - mean;
        num += d * d;
        den += c * c;
      }
    }
  }
  return den > 0 ? 100.0 * std::sqrt(num / den) : (num > 0 ? INFINITY : 0.0);
}

void ApplyEdits(Bytes in, ddc::AnimatedMesh* m) {
  const uint32_t V = m->num_vertices;
  const uint32_t F = m->num_frames;
  for (size_t i = 10, n = 0; i + 4 <= in.size && n < 64; i += 4, ++n) {
    const int op = in[i] % 4;
    const uint32_t v = in[i + 1] % V;
    const uint32_t f_begin = in[i + 2] == 255 ? 0 : in[i + 2] % F;
    const uint32_t f_end = in[i + 2] == 255 ? F : f_begin + 1;
    const uint8_t arg = in[i + 3];
    for (uint32_t f = f_begin; f < f_end; ++f) {
      float* p = m->frame(f);
      switch (op) {
        case 0:
          p[3 * v + arg % 3] += static_cast<float>(static_cast<int8_t>(arg)) / 32.0f;
          break;
        case 1:
          for (size_t j = 0; j < size_t{V} * 3; ++j) p[j] *= static_cast<float>(arg) / 64.0f;
          break;
        case 2:
          for (int k = 0; k < 3; ++k) p[3 * v + k] = p[3 * (arg % V) + k];
          break;
        default:
          p[3 * v + arg % 3] = static_cast<float>(static_cast<int8_t>(arg)) / 8.0f;
          break;
      }
    }
  }
}

bool AllowedEncodeError(ddc::StatusCode code) {
  return code == ddc::StatusCode::kInvalidArgument || code == ddc::StatusCode::kNumericalFailure;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Bytes in{data, size};
  ddc::ProceduralOptions procedural;
  procedural.frames = 2 + in[1] % 7;
  procedural.resolution = 3 + (in[1] >> 4) % 3;
  procedural.seed = in[8] | uint64_t{in[9]} << 8;
  ddc::Result<ddc::AnimatedMesh> made =
      ddc::MakeProceduralAnimation(static_cast<ddc::ProceduralKind>(in[0] % 4), procedural);
  if (!made.ok()) std::abort();
  ddc::AnimatedMesh animation = std::move(made).value();
  ApplyEdits(in, &animation);
  const uint32_t F = animation.num_frames;
  const uint32_t V = animation.num_vertices;

  ddc::EncoderOptions options;
  options.laplacian = static_cast<ddc::LaplacianKind>((in[0] >> 2) % 6);
  options.basis_size = in[2] == 0 ? 0 : in[2] == 255 ? 3 * F : 1 + in[2] % (3 * F);
  options.basis_bits = 8 + in[3] % 17;
  options.delta_bits = 1 + in[4] % 30;
  options.weight_bits = 4 + in[5] % 17;
  options.average_frame_bits = 4 + in[6] % 21;
  options.keep_order = (in[7] & 1) != 0     ? ddc::OrderMode::kNone
                       : (in[7] & 128) != 0 ? ddc::OrderMode::kAll
                                            : ddc::OrderMode::kVertices;
  options.anchor_count = (in[7] >> 1) & 7;
  constexpr double kRidges[4] = {1e-4, 0.0, 1e-6, 1e-2};
  options.dd_ridge = kRidges[(in[7] >> 4) & 3];
  options.threads = 1;

  const ddc::Result<ddc::EncodedStream> first = ddc::Encode(animation, options);
  ddc::EncoderOptions again_options = options;
  again_options.threads = (in[7] & 0x40) ? 2 : 1;
  const ddc::Result<ddc::EncodedStream> second = ddc::Encode(animation, again_options);
  if (first.ok() != second.ok()) std::abort();
  if (!first.ok()) {
    if (!AllowedEncodeError(first.status().code()) ||
        second.status().code() != first.status().code()) {
      std::abort();
    }
    return 0;
  }
  const std::vector<uint8_t>& bytes = first.value().bytes;
  if (bytes != second.value().bytes) std::abort();

  const ddc::Result<ddc::AnimatedMesh> decoded = ddc::Decode(bytes.data(), bytes.size());
  if (!decoded.ok()) std::abort();
  const ddc::AnimatedMesh& out = decoded.value();
  if (out.num_vertices != V || out.num_frames != F ||
      out.triangles.size() != animation.triangles.size() ||
      out.positions.size() != animation.positions.size()) {
    std::abort();
  }
  for (float x : out.positions) {
    if (!std::isfinite(x)) std::abort();
  }
  if (!ddc::KeepsVertexOrder(options.keep_order)) return 0;
  if (out.frame_names != animation.frame_names) std::abort();
  if (options.keep_order == ddc::OrderMode::kAll && out.triangles != animation.triangles) {
    std::abort();
  }
  if (ddc::FindUnmatchedTriangle(out.triangles.data(), out.num_triangles(),
                                 animation.triangles.data(), animation.num_triangles())
          .found) {
    std::abort();
  }

  const ddc::EncodeStats& stats = first.value().stats;
  const double kg = Kg(animation, out);
  if (!(std::fabs(kg - stats.kg) <= 1e-3 * stats.kg + 1e-3)) std::abort();
  const bool edited = size >= 14;  // at least one edit
  const bool connectivity_operator = options.laplacian == ddc::LaplacianKind::kTutte ||
                                     options.laplacian == ddc::LaplacianKind::kKirchhoff;
  const bool fine = options.basis_size == 3 * F && 3 * F <= V && options.basis_bits >= 20 &&
                    options.delta_bits >= 20 && (!edited || connectivity_operator);
  if (fine && !(stats.pca_kg <= 0.01 && kg <= 0.1)) {
    std::fprintf(
        stderr, "bound: V %u F %u r %u laplacian %d basis_bits %u delta_bits %u: pca_kg %g kg %g\n",
        V, F, options.basis_size, static_cast<int>(options.laplacian), options.basis_bits,
        options.delta_bits, stats.pca_kg, kg);
    std::abort();
  }
  return 0;
}
