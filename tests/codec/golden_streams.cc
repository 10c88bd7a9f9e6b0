// SPDX-License-Identifier: Apache-2.0
#include "tests/codec/golden_streams.h"

#include "ddcodec/procedural.h"

namespace ddc::testing {
namespace {

AnimatedMesh Make(ProceduralKind kind, uint32_t frames, uint32_t resolution) {
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = resolution;
  options.seed = 3;
  return MakeProceduralAnimation(kind, options).value();
}

AnimatedMesh SmallTube() { return Make(ProceduralKind::kTube, 8, 6); }
AnimatedMesh SmallTwoComponent() { return Make(ProceduralKind::kTwoComponent, 6, 4); }

// Every option a golden stream depends on is spelled out, with the value it was generated
// with: a later change of a library default must not change what these streams are.
EncoderOptions With(LaplacianKind kind, OrderMode keep_order) {
  EncoderOptions o;
  o.laplacian = kind;
  o.basis_size = 6;
  o.basis_bits = 16;
  o.delta_bits = 10;
  o.anchor_count = 0;
  o.weight_bits = 10;
  o.dd_ridge = 1e-4;
  o.average_frame_bits = 14;
  o.keep_order = keep_order;
  o.threads = 1;
  return o;
}

EncoderOptions WithRidge(LaplacianKind kind, double ridge) {
  EncoderOptions o = With(kind, OrderMode::kAll);
  o.dd_ridge = ridge;
  return o;
}

}  // namespace

std::vector<GoldenStream> CodecGoldenStreams() {
  return {
      {"tube_dd", &SmallTube, With(LaplacianKind::kDd, OrderMode::kAll)},
      // The default order mode (format version 4 on): faces in the connectivity coder's order.
      {"tube_dd_vertex_order", &SmallTube, With(LaplacianKind::kDd, OrderMode::kVertices)},
      // The asymmetric fit needs a firmer ridge on a mesh this small (one anchor, r = 6).
      {"tube_dd_asym", &SmallTube, WithRidge(LaplacianKind::kDdAsymmetric, 1e-2)},
      {"tube_mv_average", &SmallTube, With(LaplacianKind::kMeanValueAverage, OrderMode::kAll)},
      {"two_component_tutte_reordered", &SmallTwoComponent,
       With(LaplacianKind::kTutte, OrderMode::kNone)},
  };
}

}  // namespace ddc::testing
