// SPDX-License-Identifier: Apache-2.0
// Procedural animated meshes, generated in code: deterministic, seeded, small by default.
// For tests, demos and fuzz seeds; they need no data files.
#ifndef DDCODEC_PROCEDURAL_H_
#define DDCODEC_PROCEDURAL_H_

#include <cstdint>
#include <string>

#include "ddcodec/animation.h"
#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

// Names (ProceduralKindName): "tube", "cloth", "two-component", "sphere". Append only.
enum class ProceduralKind : int {
  // Closed tube (capped cylinder) with seeded bumps on its surface, bending along an arc of
  // changing curvature and twisting about its axis. resolution = segments around (default 24);
  // rings along the axis = 2 x resolution. V = resolution x (2 res + 1) + 2.
  kTube = 0,
  // Square cloth (open grid: one boundary loop) pinned along one edge, waving like a flag with
  // seeded travelling waves. resolution = cells per side (default 32); V = (res + 1)^2.
  kCloth = 1,
  // Two separate bodies (two connected components): a torus that spins and orbits, and a
  // sphere that bounces and squashes. resolution = torus segments around its big circle
  // (default 24; the small circle gets res / 2, the sphere frequency res / 3).
  kTwoComponent = 2,
  // Geodesic sphere (icosahedron, each edge split into resolution segments: V = 10 res^2 + 2;
  // default 8, 642 vertices) breathing: radius pulsing in time, with seeded low-order lobes.
  kSphere = 3,
};

// "tube", "cloth", "two-component", "sphere". Never null.
DDC_EXPORT const char* ProceduralKindName(ProceduralKind kind);
// Inverse of ProceduralKindName. kInvalidArgument for any other name.
DDC_EXPORT Result<ProceduralKind> ParseProceduralKind(const std::string& name);

struct ProceduralOptions {
  uint32_t frames = 60;     // >= 1
  uint32_t resolution = 0;  // 0 = the kind's default (see ProceduralKind); else >= 3
  uint64_t seed = 1;        // picks the surface detail, wave phases, lobes
};

// Builds the animation: positions in a unit-ish box (|coordinate| < 4), triangles oriented
// outward (cloth: +z at rest), frame_names empty. Deterministic: the same kind, options and
// platform give bit-identical output (std::sin/cos results may differ across C libraries).
// Errors: kInvalidArgument for frames == 0, frames > 100000, resolution in 1..2 or above the
// kind's limit (tube/cloth/two-component 2048, sphere 512), or more than 2^28 positions in
// total. Thread-safe.
DDC_EXPORT Result<AnimatedMesh> MakeProceduralAnimation(ProceduralKind kind,
                                                        const ProceduralOptions& options = {});

}  // namespace ddc

#endif  // DDCODEC_PROCEDURAL_H_
