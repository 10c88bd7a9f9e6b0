// SPDX-License-Identifier: Apache-2.0
#include "tests/codec/golden_streams.h"

#include <cstdint>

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

// Frame times (format version 5 on): 24 fps from 0.5 s, stored as start and step; and
// irregular times, stored as a list.
AnimatedMesh SmallTubeAt24Fps() {
  AnimatedMesh tube = SmallTube();
  for (uint32_t f = 0; f < tube.num_frames; ++f) tube.frame_times.push_back(0.5 + f / 24.0);
  return tube;
}
AnimatedMesh SmallTubeAtListedTimes() {
  AnimatedMesh tube = SmallTube();
  for (uint32_t f = 0; f < tube.num_frames; ++f) tube.frame_times.push_back(0.1 * f * f - 1.0);
  return tube;
}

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
      {"tube_dd_uniform_times", &SmallTubeAt24Fps, With(LaplacianKind::kDd, OrderMode::kVertices)},
      {"tube_dd_listed_times", &SmallTubeAtListedTimes,
       With(LaplacianKind::kDd, OrderMode::kVertices)},
  };
}

}  // namespace ddc::testing
