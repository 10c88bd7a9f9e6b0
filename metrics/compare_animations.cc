// SPDX-License-Identifier: Apache-2.0
// ddc::CompareAnimations(): validation, then one parallel pass over frames (KG, RMSE, max
// error, STED spatial) and one over vertex chunks (STED temporal). Partial sums are stored per
// frame / per chunk and combined in index order, so results do not depend on thread count.
#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "base/animation_storage.h"
#include "base/bounding_box.h"
#include "base/parallel.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "ddcodec/metrics.h"
#include "metrics/diameter.h"
#include "metrics/edge_graph.h"
#include "metrics/sted.h"

namespace ddc {
namespace {

constexpr unsigned kMaxThreads = 256;
constexpr char kOutOfMemory[] = "out of memory while comparing animations";

std::string Triple(const uint32_t* triangles, size_t t) {
  return "(" + std::to_string(triangles[3 * t]) + ", " + std::to_string(triangles[3 * t + 1]) +
         ", " + std::to_string(triangles[3 * t + 2]) + ")";
}

Status CheckOptions(const MetricOptions& options) {
  const StedOptions& sted = options.sted;
  if (sted.spatial_width > StedOptions::kMaxSpatialWidth) {
    return InvalidArgument("STED spatial width " + std::to_string(sted.spatial_width) +
                           " exceeds the maximum " + std::to_string(StedOptions::kMaxSpatialWidth));
  }
  if (sted.temporal_window < 1) return InvalidArgument("STED temporal window must be at least 1");
  if (!(std::isfinite(sted.dt) && sted.dt > 0.0)) {
    return InvalidArgument("STED dt must be finite and > 0, got " + std::to_string(sted.dt));
  }
  if (!(std::isfinite(sted.c) && sted.c >= 0.0)) {
    return InvalidArgument("STED c must be finite and >= 0, got " + std::to_string(sted.c));
  }
  if (!(std::isfinite(sted.diameter) && sted.diameter >= 0.0)) {
    return InvalidArgument("STED diameter must be finite and >= 0 (0 = compute), got " +
                           std::to_string(sted.diameter));
  }
  if (!(sted.diameter_tolerance > 0.0 && sted.diameter_tolerance <= 0.1)) {
    return InvalidArgument("STED diameter tolerance must be in (0, 0.1], got " +
                           std::to_string(sted.diameter_tolerance));
  }
  return OkStatus();
}

Status CheckPair(const AnimationView& original, const AnimationView& distorted) {
  if (Status s = ValidateAnimation(original); !s.ok())
    return InvalidArgument("original: " + s.message());
  if (Status s = ValidateAnimation(distorted); !s.ok()) {
    return InvalidArgument("distorted: " + s.message());
  }
  if (original.num_vertices != distorted.num_vertices) {
    return InvalidArgument("vertex counts differ: original " +
                           std::to_string(original.num_vertices) + ", distorted " +
                           std::to_string(distorted.num_vertices));
  }
  if (original.num_frames != distorted.num_frames) {
    return InvalidArgument("frame counts differ: original " + std::to_string(original.num_frames) +
                           ", distorted " + std::to_string(distorted.num_frames));
  }
  if (original.num_triangles != distorted.num_triangles) {
    return InvalidArgument("triangle counts differ: original " +
                           std::to_string(original.num_triangles) + ", distorted " +
                           std::to_string(distorted.num_triangles));
  }
  const TriangleMismatch mismatch = FindUnmatchedTriangle(
      original.triangles, original.num_triangles, distorted.triangles, distorted.num_triangles);
  if (mismatch.found) {
    return InvalidArgument(std::string(mismatch.in_first ? "original" : "distorted") +
                           " triangle " + std::to_string(mismatch.index) + " " +
                           Triple(mismatch.corners, 0) + " is not among the " +
                           (mismatch.in_first ? "distorted" : "original") + " triangles");
  }
  return OkStatus();
}

struct FrameStats {
  double squared_error = 0.0;      // sum_v |p - p'|^2
  double max_squared_error = 0.0;  // max_v |p - p'|^2
  double spread = 0.0;             // sum_v |p - centroid|^2 (original)
  double dev_sum = 0.0;            // STED spatial: sum_v dev_v
};

FrameStats ComputeFrameStats(const metrics::EdgeGraph& graph, const float* original,
                             const float* distorted, uint32_t num_vertices,
                             std::vector<double>* scratch) {
  FrameStats stats;
  double centroid[3] = {0.0, 0.0, 0.0};
  for (size_t v = 0; v < num_vertices; ++v) {
    double e = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double p = original[3 * v + k];
      const double d = p - distorted[3 * v + k];
      e += d * d;
      centroid[k] += p;
    }
    stats.squared_error += e;
    stats.max_squared_error = std::max(stats.max_squared_error, e);
  }
  for (double& c : centroid) c /= num_vertices;
  for (size_t v = 0; v < num_vertices; ++v) {
    for (int k = 0; k < 3; ++k) {
      const double d = original[3 * v + k] - centroid[k];
      stats.spread += d * d;
    }
  }
  stats.dev_sum = metrics::SpatialDeviationSum(graph, original, distorted, scratch);
  return stats;
}

// 100 * sqrt(numerator / denominator) with 0/0 = 0 and x/0 = +inf.
double KgFromSums(double squared_error, double spread) {
  if (spread > 0.0) return 100.0 * std::sqrt(squared_error / spread);
  return squared_error > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

Result<QualityReport> Compare(const AnimationView& original, const AnimationView& distorted,
                              const MetricOptions& options) {
  DDC_RETURN_IF_ERROR(CheckOptions(options));
  DDC_RETURN_IF_ERROR(CheckPair(original, distorted));
  const uint32_t num_vertices = original.num_vertices;
  const uint32_t num_frames = original.num_frames;
  const StedOptions& sted = options.sted;

  QualityReport report;
  report.bbox_diagonal = BoundingBoxDiagonal(original.frame(0), num_vertices);
  if (!(report.bbox_diagonal > 0.0)) {
    return InvalidArgument(
        "original: all vertices of the first frame are at one point, so errors "
        "relative to its size are undefined");
  }
  if (sted.diameter > 0.0) {
    report.diameter = report.diameter_upper_bound = sted.diameter;
    report.diameter_exact = true;
  } else {
    const metrics::DiameterBounds bounds =
        num_vertices <= sted.exact_diameter_max_vertices
            ? metrics::ExactDiameter(original.frame(0), num_vertices)
            : metrics::EstimateDiameter(original.frame(0), num_vertices, sted.diameter_tolerance);
    report.diameter = bounds.lower;
    report.diameter_upper_bound = bounds.upper;
    report.diameter_exact = bounds.exact;
  }

  const unsigned num_workers =
      std::min({ResolveThreadCount(options.threads), kMaxThreads, std::max(1u, num_frames)});

  // A copy of the triangles only (the graph built from them is several times larger).
  const metrics::EdgeGraph graph = metrics::BuildEdgeGraph(
      num_vertices,
      std::vector<uint32_t>(original.triangles, original.triangles + 3 * original.num_triangles),
      sted.spatial_width);

  // Pass 1, per frame.
  std::vector<FrameStats> frames(num_frames);
  std::vector<std::vector<double>> scratch(num_workers);
  // The passes' bodies cannot fail: a pass fails only when a worker ran out of memory.
  const Status frame_pass = ParallelFor(num_frames, num_workers, [&](size_t f, unsigned worker) {
    const uint32_t frame = static_cast<uint32_t>(f);
    frames[f] = ComputeFrameStats(graph, original.frame(frame), distorted.frame(frame),
                                  num_vertices, &scratch[worker]);
    return OkStatus();
  });
  if (!frame_pass.ok()) return OutOfMemory(kOutOfMemory);

  // Pass 2, per chunk of vertices: the chunk size depends on V only (determinism), and
  // at most kMaxChunks chunks bound the per-chunk sums to kMaxChunks x F doubles.
  constexpr uint32_t kMinChunk = 512, kMaxChunks = 256;
  const uint64_t chunk =
      std::max<uint64_t>(kMinChunk, (uint64_t{num_vertices} + kMaxChunks - 1) / kMaxChunks);
  const uint64_t num_chunks = (uint64_t{num_vertices} + chunk - 1) / chunk;
  std::vector<double> chunk_sums(num_chunks * num_frames, 0.0);
  metrics::TemporalParams temporal;
  temporal.num_vertices = num_vertices;
  temporal.num_frames = num_frames;
  temporal.diameter = report.diameter;
  temporal.dt = sted.dt;
  temporal.window = sted.temporal_window;
  const Status chunk_pass = ParallelFor(num_chunks, num_workers, [&](size_t i, unsigned worker) {
    const uint64_t begin = i * chunk;
    const uint64_t end = std::min<uint64_t>(num_vertices, begin + chunk);
    metrics::AddTemporalTerms(temporal, original.positions, distorted.positions,
                              static_cast<uint32_t>(begin), static_cast<uint32_t>(end),
                              chunk_sums.data() + i * num_frames, &scratch[worker]);
    return OkStatus();
  });
  if (!chunk_pass.ok()) return OutOfMemory(kOutOfMemory);

  // Combine in index order.
  const double diag = report.bbox_diagonal;
  const double spatial_count = graph.num_vertices_with_edges;
  double squared_error = 0.0, max_squared_error = 0.0, spread = 0.0, dev_sum = 0.0;
  report.frame_kg.resize(num_frames);
  report.frame_rmse.resize(num_frames);
  report.frame_max_error.resize(num_frames);
  report.frame_sted_spatial.resize(num_frames);
  report.frame_sted_temporal.assign(num_frames, 0.0);
  for (uint32_t f = 0; f < num_frames; ++f) {
    const FrameStats& s = frames[f];
    squared_error += s.squared_error;
    max_squared_error = std::max(max_squared_error, s.max_squared_error);
    spread += s.spread;
    dev_sum += s.dev_sum;
    report.frame_kg[f] = KgFromSums(s.squared_error, s.spread);
    report.frame_rmse[f] = std::sqrt(s.squared_error / num_vertices) / diag;
    report.frame_max_error[f] = std::sqrt(s.max_squared_error) / diag;
    report.frame_sted_spatial[f] = spatial_count > 0 ? s.dev_sum / spatial_count : 0.0;
  }
  double temporal_sum = 0.0;
  for (uint32_t f = 1; f < num_frames; ++f) {
    double frame_sum = 0.0;
    for (uint64_t i = 0; i < num_chunks; ++i) frame_sum += chunk_sums[i * num_frames + f];
    report.frame_sted_temporal[f] = frame_sum / num_vertices;
    temporal_sum += frame_sum;
  }

  report.kg = KgFromSums(squared_error, spread);
  report.rmse = std::sqrt(squared_error / (static_cast<double>(num_vertices) * num_frames)) / diag;
  report.max_error = std::sqrt(max_squared_error) / diag;
  report.sted_spatial = spatial_count > 0 ? dev_sum / (spatial_count * num_frames) : 0.0;
  report.sted_temporal =
      num_frames > 1 ? temporal_sum / (static_cast<double>(num_vertices) * (num_frames - 1)) : 0.0;
  report.sted = std::sqrt(report.sted_spatial * report.sted_spatial +
                          sted.c * sted.c * report.sted_temporal * report.sted_temporal);
  return report;
}

}  // namespace

Result<QualityReport> CompareAnimations(const AnimationView& original,
                                        const AnimationView& distorted,
                                        const MetricOptions& options) {
  try {
    return Compare(original, distorted, options);
  } catch (const std::bad_alloc&) {
    return OutOfMemory(kOutOfMemory);
  }
}

Result<QualityReport> CompareAnimations(const AnimatedMesh& original, const AnimatedMesh& distorted,
                                        const MetricOptions& options) {
  // Options first, as the view overload checks them before the animations.
  DDC_RETURN_IF_ERROR(CheckOptions(options));
  if (Status s = base::CheckAnimationStorage(original); !s.ok())
    return InvalidArgument("original: " + s.message());
  if (Status s = base::CheckAnimationStorage(distorted); !s.ok())
    return InvalidArgument("distorted: " + s.message());
  return CompareAnimations(ViewOf(original), ViewOf(distorted), options);
}

}  // namespace ddc
