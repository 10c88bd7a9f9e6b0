// SPDX-License-Identifier: Apache-2.0
// Rate control: encoding to a target rate (bits per frame and vertex) with the least
// distortion, or to a target distortion (KG or STED) with the least rate, by searching the
// encoder's parameters with trial encodes. The search is described in codec/README.md
// ("Rate control").
#ifndef DDCODEC_RATE_CONTROL_H_
#define DDCODEC_RATE_CONTROL_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/encoder.h"
#include "ddcodec/export.h"
#include "ddcodec/metrics.h"
#include "ddcodec/options.h"
#include "ddcodec/status.h"

namespace ddc {

// What a target (or a minimized distortion) measures.
enum class RateMeasure : int {
  kBpfv = 0,  // bits per frame and vertex of the whole stream: 8 * bytes / (F * V)
  kKg = 1,    // KG error in percent (ddcodec/metrics.h)
  kSted = 2,  // STED (ddcodec/metrics.h)
};

// "bpfv", "kg", "sted". Never null.
DDC_EXPORT const char* RateMeasureName(RateMeasure measure);
// Inverse of RateMeasureName; kInvalidArgument listing the valid names otherwise.
DDC_EXPORT Result<RateMeasure> ParseRateMeasure(const std::string& name);

// One trial encode of the search.
struct RateControlTrial {
  uint32_t index = 0;       // 0, 1, ... in the order run
  uint32_t basis_size = 0;  // r used
  uint32_t basis_bits = 0;
  uint32_t anchor_count = 0;  // anchors used
  double delta_step = 0;      // absolute step, input units
  double delta_bits = 0;      // log2(first-frame bbox diagonal / delta_step), continuous
  double bpfv = 0;
  double kg = 0;          // KG (percent) the decoder reaches (EncodeStats::kg)
  bool measured = false;  // decoded and compared with CompareAnimations: sted valid
  double sted = 0;
  double seconds = 0;  // encode (+ decode and compare when measured)
};

struct RateControlOptions {
  // The target: bpfv (a rate target) or kg / sted (a distortion target).
  RateMeasure target = RateMeasure::kBpfv;
  double value = 1.0;
  // A rate target is met when |bpfv / value - 1| <= tolerance. A distortion target is met
  // when the reached distortion d <= value; the search aims at value * (1 - tolerance) <= d
  // so as not to spend more rate than needed. In (0, 0.5].
  double tolerance = 0.03;
  // Rate targets only: the distortion to minimize at that rate (kKg or kSted).
  RateMeasure minimize = RateMeasure::kKg;
  // 0: r, anchors and basis bits from rules, only the δ step searched (fewest trials);
  // 1: also a fixed-point step on r and a search over the anchor count; 2: also neighbours
  // of r and the basis bits. Trial counts measured: codec/README.md ("Rate control").
  uint32_t effort = 1;
  // Which parameters the search may choose; the others are taken from the base options as
  // given (0 there keeps the encoder's own rule). The δ step is always searched.
  bool search_basis_size = true;
  bool search_basis_bits = true;
  bool search_anchors = true;
  // Hard cap on trial encodes, >= 4. The best result found so far is returned when reached.
  uint32_t max_trials = 40;
  // Options of the KG / STED measurements (threads, STED parameters).
  MetricOptions metrics;
  // Called after every trial encode, and again (same index) when a trial is later decoded
  // and measured; on the calling thread (progress reports). May be empty.
  std::function<void(const RateControlTrial&)> on_trial;
};

struct RateControlResult {
  EncodedStream stream;  // the chosen encoding
  // Options that reproduce `stream` exactly with Encode() (delta_step absolute, basis_size,
  // basis_bits and anchor_count explicit).
  EncoderOptions options;
  bool target_met = false;
  // KG, STED, RMSE, ... of `stream` against the input (CompareAnimations). Measured unless
  // the base options drop the vertex order (keep_order = OrderMode::kNone: the decoded mesh is
  // in another order than the input, and the library does not expose the correspondence);
  // the KG is then still known from stream.stats.kg.
  bool quality_measured = false;
  QualityReport quality;
  std::vector<RateControlTrial> trials;
  double seconds = 0;  // whole search
};

// True when `rc` needs STED measured: a STED target, or a rate target that minimizes STED.
// STED compares the decoded mesh with the input vertex by vertex, so it needs the vertex order
// (EncoderOptions::keep_order kAll or kVertices).
DDC_EXPORT bool RateControlUsesSted(const RateControlOptions& rc);

// Why RateControlOptions cannot run on given encoder options, so that a front end can name
// the option concerned in its own terms. Listed in the order checked: the first one found is
// reported.
enum class RateControlProblem : int {
  kNone = 0,
  kUnknownTarget,           // target is not a RateMeasure
  kBadMinimize,             // minimize is not kKg or kSted
  kBadValue,                // value <= 0 or not finite
  kBadEffort,               // effort > 2
  kBadTolerance,            // tolerance outside (0, 0.5]
  kTooFewTrials,            // max_trials < 4
  kStedWithoutVertexOrder,  // RateControlUsesSted with base.keep_order = OrderMode::kNone
};

// The first problem of `rc` with `base` (kNone when EncodeToTarget accepts them). Checks `rc`
// only: `base` itself is ValidateEncoderOptions' to check.
DDC_EXPORT RateControlProblem FindRateControlProblem(const RateControlOptions& rc,
                                                     const EncoderOptions& base);
// OK when FindRateControlProblem finds none, else kInvalidArgument describing it: the check
// EncodeToTarget makes.
DDC_EXPORT Status ValidateRateControlOptions(const RateControlOptions& rc,
                                             const EncoderOptions& base);

// Encodes `animation` to the target in `rc`, starting from `base` (its laplacian, weight
// bits, ridge, average-frame bits, vertex order and threads are kept; basis size, basis bits,
// anchor count and δ step are searched as `rc` allows).
// Returns the encoding closest to the target when none meets it (target_met = false); a
// distortion target that no trial reaches (e.g. below the PCA floor at the largest basis)
// returns the least-distorted trial.
// KG comes with every trial (the encoder measures what its decoder reconstructs); STED needs a
// decode and a comparison, done for STED targets and --minimize sted only, and once for the
// chosen stream.
// Errors: kInvalidArgument: the animation fails ValidateAnimation, `base` fails
//   ValidateEncoderOptions, or `rc` fails ValidateRateControlOptions; any error of Encode,
//   Decode or CompareAnimations.
// Deterministic: the same inputs give the same trials and bytes, whatever the thread counts,
// and for an AnimatedMesh or a view of the same arrays (whose positions are read in place by
// every trial, never copied). Thread-safe: calls share no state.
DDC_EXPORT Result<RateControlResult> EncodeToTarget(const AnimationView& animation,
                                                    const EncoderOptions& base,
                                                    const RateControlOptions& rc);
DDC_EXPORT Result<RateControlResult> EncodeToTarget(const AnimatedMesh& animation,
                                                    const EncoderOptions& base,
                                                    const RateControlOptions& rc);

}  // namespace ddc

#endif  // DDCODEC_RATE_CONTROL_H_
