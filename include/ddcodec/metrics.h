// SPDX-License-Identifier: Apache-2.0
// Distortion metrics between two animations of one connectivity: the KG error (Karni &
// Gotsman 2004), STED (Váša & Skala 2011), and RMSE / maximum vertex error relative to the
// original's size. Definitions, references and the reading of ambiguous points:
// metrics/README.md.
#ifndef DDCODEC_METRICS_H_
#define DDCODEC_METRICS_H_

#include <cstdint>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

// Parameters of STED. Defaults are those of the authors' reference tool as given in the
// project's issue 8.
struct StedOptions {
  // Spatial neighbourhood of vertex v: every edge incident to a vertex within topological
  // distance spatial_width of v (1 = edges incident to v or to its 1-ring neighbours;
  // 0 = edges incident to v only). At most kMaxSpatialWidth.
  uint32_t spatial_width = 1;
  static constexpr uint32_t kMaxSpatialWidth = 8;
  // Temporal window half-width h: the window of frame f is [max(0, f-h), min(F, f+h)).
  // At least 1.
  uint32_t temporal_window = 5;
  // Length of the temporal edge's time component, in units of the diameter D. > 0.
  double dt = 0.0003;
  // Weight of the temporal part: STED = sqrt(STED_s^2 + c^2 STED_t^2). >= 0.
  double c = 9.144e-5;
  // D, the diameter of the original's first frame, in input units. 0 = compute it: exactly
  // (O(V^2)) when V <= exact_diameter_max_vertices, otherwise a certified estimate d with
  // d <= D <= d * (1 + diameter_tolerance). > 0 = use this value as D.
  double diameter = 0.0;
  uint32_t exact_diameter_max_vertices = 4096;
  double diameter_tolerance = 1e-3;  // in (0, 0.1]; 1e-3 = within 0.1 %
};

struct MetricOptions {
  StedOptions sted;
  // Worker threads (the caller's included): 0 = std::thread::hardware_concurrency(); at
  // most 256 and at most num_frames are used. Results do not depend on it (partial sums are
  // combined in a fixed order).
  uint32_t threads = 0;
};

// All errors of `distorted` against `original`. Relative measures use the ORIGINAL's size.
struct QualityReport {
  // KG = 100 * ||A - A'||_F / ||A - E(A)||_F, in percent; E(A) replaces every frame's
  // positions by that frame's centroid (per coordinate).
  double kg = 0.0;
  // STED = sqrt(sted_spatial^2 + c^2 * sted_temporal^2), dimensionless.
  double sted = 0.0;
  double sted_spatial = 0.0;
  double sted_temporal = 0.0;  // 0 when there is one frame only
  // Root mean square and maximum of the per-vertex Euclidean error |p - p'| over all
  // vertices and frames, divided by bbox_diagonal.
  double rmse = 0.0;
  double max_error = 0.0;

  // The reference sizes used, in input units.
  double bbox_diagonal = 0.0;         // axis-aligned bounding box diagonal of original frame 0
  double diameter = 0.0;              // D used by STED
  double diameter_upper_bound = 0.0;  // certified D_true <= this (== diameter when exact)
  bool diameter_exact = false;        // true when computed exactly or given in StedOptions

  // Per-frame series, num_frames entries each, frame f's value at [f]:
  //   frame_kg[f] = 100 ||A_f - A'_f||_F / ||A_f - E(A_f)||_F (0 if both are 0, +inf if
  //     only the denominator is 0); frame_rmse / frame_max_error as above within frame f;
  //   frame_sted_spatial[f] = mean of dev_v over v in frame f;
  //   frame_sted_temporal[f] = mean over v of the temporal term at f ([0] = 0).
  std::vector<double> frame_kg;
  std::vector<double> frame_rmse;
  std::vector<double> frame_max_error;
  std::vector<double> frame_sted_spatial;
  std::vector<double> frame_sted_temporal;
};

// A triangle of one list that the other does not hold, the lists taken as multisets of
// oriented triangles: (a, b, c), (b, c, a) and (c, a, b) are one triangle, (a, c, b) another.
// found = false when the lists hold the same triangles (in any order, each with any of its
// three rotations): what a stream coded with OrderMode::kVertices gives back.
struct TriangleMismatch {
  bool found = false;
  bool in_first = false;  // the triangle is first's (missing from second), else second's
  size_t index = 0;       // its index in its list
  uint32_t corners[3] = {0, 0, 0};
};

// first and second hold 3 indices per triangle. When a triangle occurs more often in one list,
// one of its extra copies is reported. O(n log n); allocates 32 bytes per triangle unless the
// lists are identical.
DDC_EXPORT TriangleMismatch FindUnmatchedTriangle(const uint32_t* first, size_t num_first,
                                                  const uint32_t* second, size_t num_second);

// Compares two animations vertex by vertex and frame by frame.
//   original, distorted: as documented in ddcodec/animation.h; both must pass
//     ValidateAnimation(), have the same num_vertices, num_frames and the same triangles
//     (FindUnmatchedTriangle finds none: the list order and each triangle's first corner
//     may differ, its orientation may not). frame_names are ignored.
// Errors (all kInvalidArgument): an animation fails ValidateAnimation() (message prefixed
//   "original: " or "distorted: "); vertex, frame or triangle counts differ (the message
//   names the quantity and both values), or a triangle of one is not in the other (the
//   message names it); the original's first frame
//   has all vertices at one point (no size to relate errors to); options out of range.
//   kResourceExhausted if memory runs out (besides the inputs it needs, per vertex, about
//   4 bytes per neighbourhood edge: 9 w^2 + 15 w + 6 at spatial_width w (30 at w = 1)
//   on a regular mesh; and 16 bytes per edge per thread).
// Safe on untrusted animations (validated first). Thread-safe: no global state; spawns up
// to options.threads short-lived threads. Views (ddcodec/animation.h) give the same report as
// AnimatedMeshes holding the same arrays; their positions are read in place.
DDC_EXPORT Result<QualityReport> CompareAnimations(const AnimationView& original,
                                                   const AnimationView& distorted,
                                                   const MetricOptions& options = {});
DDC_EXPORT Result<QualityReport> CompareAnimations(const AnimatedMesh& original,
                                                   const AnimatedMesh& distorted,
                                                   const MetricOptions& options = {});

}  // namespace ddc

#endif  // DDCODEC_METRICS_H_
