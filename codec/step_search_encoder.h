// SPDX-License-Identifier: Apache-2.0
// The 1-D root finder of rate control: finds x where an increasing function g crosses 0, one
// (costly) evaluation at a time. Rate control runs it over the δ bits of one shape.
#ifndef DDC_CODEC_STEP_SEARCH_ENCODER_H_
#define DDC_CODEC_STEP_SEARCH_ENCODER_H_

#include <cstdint>
#include <functional>
#include <optional>

#include "ddcodec/status.h"

namespace ddc::codec {

// One evaluation of the searched function.
struct StepSample {
  double g = 0;           // expected to increase with x; 0 at the goal
  bool accepted = false;  // close enough to the goal: the search ends here
};

struct StepSearchOptions {
  double start = 0;  // the first x, clamped into [min_x, max_x]
  double min_x = 0;
  double max_x = 1;
  double slope = 1;     // dg/dx until two samples tell it
  double max_move = 4;  // the longest move before the goal is bracketed
  uint32_t max_evaluations = 8;
  // End when g stays below 0 and rises by less than kStepSearchMinSlope per unit of x from
  // one sample to the next: the goal is beyond what the function reaches (a distortion
  // floor). Off: such a function is followed up to max_x.
  bool stop_at_floor = false;
};

// Slopes at or below this are not learned; secant moves use at least it.
inline constexpr double kStepSearchMinSlope = 0.02;

enum class StepSearchEnd {
  kAccepted,          // the last sample was accepted
  kNoEvaluation,      // the evaluator declined (its budget is spent)
  kMaxEvaluations,    // max_evaluations samples, none accepted
  kBracketCollapsed,  // a bracket narrower than 0.002: g jumps across 0 there
  kFloor,             // stop_at_floor, and g stopped rising below 0
  kPinned,            // the next x is the last one, held at min_x or max_x
};

struct StepSearchResult {
  StepSearchEnd end = StepSearchEnd::kNoEvaluation;
  uint32_t evaluations = 0;
  double slope = 0;  // the last slope learned (else options.slope): where the next search starts
};

// Returns the sample at x, std::nullopt to end the search without it, or an error that the
// search returns as is.
using StepEvaluator = std::function<Result<std::optional<StepSample>>(double x)>;

// Secant steps (at most max_move, slope learned from the last two samples) until samples on
// both sides of 0 bracket the goal, then regula falsi with the Illinois modification (the g of
// an end that stays put twice is halved), each new x at least 5 % of the bracket inside it.
// Calls `evaluate` at most max_evaluations times, x always in [min_x, max_x]. Deterministic:
// the x sequence depends only on the options and the samples.
Result<StepSearchResult> SearchStep(const StepSearchOptions& options,
                                    const StepEvaluator& evaluate);

}  // namespace ddc::codec

#endif  // DDC_CODEC_STEP_SEARCH_ENCODER_H_
