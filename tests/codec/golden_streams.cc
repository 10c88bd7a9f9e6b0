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

// Attributes (format version 6 on): the tube's grid cells as quads where two consecutive
// triangles form a fan, cylindrical texture coordinates with a seam (the last column's corners
// use u = 1, not 0), colours, groups by triangle parity of the polygon index, two materials.
AnimatedMesh SmallTubeWithAttributes() {
  AnimatedMesh tube = SmallTube();
  MeshAttributes& a = tube.attributes;
  const size_t T = tube.num_triangles();
  const uint32_t V = tube.num_vertices;
  for (size_t t = 0; t < T;) {
    const uint32_t* p = &tube.triangles[3 * t];
    const bool quad = t + 1 < T && p[3] == p[0] && p[4] == p[2];
    a.polygon_sizes.push_back(quad ? 4 : 3);
    const auto polygon = static_cast<uint32_t>(a.polygon_sizes.size() - 1);
    for (size_t k = 0; k < (quad ? 2u : 1u); ++k) {
      a.face_groups.push_back(polygon % 2);
      a.face_materials.push_back(t < T / 2 ? 0 : 1);
    }
    t += quad ? 2 : 1;
  }
  // Coordinate v: u from the vertex's index, copy V + v with u + 1 where a triangle wraps.
  for (uint32_t copy = 0; copy < 2; ++copy) {
    for (uint32_t v = 0; v < V; ++v) {
      a.texcoords.push_back(static_cast<float>(v % 6) / 6.0f + static_cast<float>(copy));
      a.texcoords.push_back(static_cast<float>(v) / static_cast<float>(V));
    }
  }
  for (size_t t = 0; t < T; ++t) {
    const uint32_t* p = &tube.triangles[3 * t];
    const bool wraps = (p[0] % 6 == 0 || p[1] % 6 == 0 || p[2] % 6 == 0) &&
                       (p[0] % 6 == 5 || p[1] % 6 == 5 || p[2] % 6 == 5);
    for (int c = 0; c < 3; ++c)
      a.texcoord_indices.push_back(wraps && p[c] % 6 == 0 ? V + p[c] : p[c]);
  }
  a.color_channels = 4;
  for (uint32_t v = 0; v < V; ++v) {
    for (uint32_t k = 0; k < 4; ++k)
      a.colors.push_back(static_cast<float>((v * 29 + k * 67) % 256) / 255.0f);
  }
  a.group_names = {"even", "odd"};
  a.material_names = {"skin", ""};
  a.material_library = "tube.mtl";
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
  o.texcoord_bits = 12;
  o.color_bits = 8;
  o.threads = 1;
  return o;
}

EncoderOptions WithExactTexcoords(LaplacianKind kind, OrderMode keep_order) {
  EncoderOptions o = With(kind, keep_order);
  o.texcoord_bits = 0;
  o.color_bits = 12;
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
      // Version 6 on: the attributes chunk, under the default order mode and under kAll.
      {"tube_dd_attributes", &SmallTubeWithAttributes,
       With(LaplacianKind::kDd, OrderMode::kVertices)},
      {"tube_tutte_exact_attributes", &SmallTubeWithAttributes,
       WithExactTexcoords(LaplacianKind::kTutte, OrderMode::kAll)},
  };
}

}  // namespace ddc::testing
