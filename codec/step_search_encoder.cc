// SPDX-License-Identifier: Apache-2.0
#include "codec/step_search_encoder.h"

#include <algorithm>
#include <cmath>

#include "base/status_macros.h"

namespace ddc::codec {
namespace {

// Each regula falsi point stays this share of the bracket away from its ends, so that a
// strongly curved g cannot pin the next x to one end.
constexpr double kBracketMargin = 0.05;
// A bracket narrower than this straddles a jump of g (e.g. the rate moving by a whole byte):
// no x inside does better.
constexpr double kMinBracketWidth = 0.002;
// Two samples closer than this in x tell nothing about the slope.
constexpr double kMinSampleDistance = 1e-9;
// The next x equal to this one within this: the search cannot move (held at a bound).
constexpr double kMinMove = 1e-6;

struct Point {
  double x, g;
};

}  // namespace

Result<StepSearchResult> SearchStep(const StepSearchOptions& options,
                                    const StepEvaluator& evaluate) {
  StepSearchResult result;
  result.slope = options.slope;
  std::optional<Point> lo, hi, last;
  int lo_repeats = 0, hi_repeats = 0;
  double x = std::clamp(options.start, options.min_x, options.max_x);
  result.end = StepSearchEnd::kMaxEvaluations;
  for (uint32_t i = 0; i < options.max_evaluations; ++i) {
    DDC_ASSIGN_OR_RETURN(const std::optional<StepSample> sample, evaluate(x));
    if (!sample) {
      result.end = StepSearchEnd::kNoEvaluation;
      break;
    }
    ++result.evaluations;
    const double g = sample->g;
    if (last && std::abs(x - last->x) > kMinSampleDistance) {
      const double s = (g - last->g) / (x - last->x);
      if (s > kStepSearchMinSlope) result.slope = s;
    }
    if (sample->accepted) {
      result.end = StepSearchEnd::kAccepted;
      break;
    }
    const Point p{x, g};
    if (g < 0) {
      lo = p;
      ++lo_repeats;
      hi_repeats = 0;
    } else {
      hi = p;
      ++hi_repeats;
      lo_repeats = 0;
    }
    double next;
    if (lo && hi) {
      const double w = hi->x - lo->x;
      if (w < kMinBracketWidth) {
        result.end = StepSearchEnd::kBracketCollapsed;
        break;
      }
      // Illinois: halve the g of the end that stayed put twice, so the bracket shrinks from
      // both sides.
      double glo = lo->g, ghi = hi->g;
      if (lo_repeats >= 2) ghi /= 2;
      if (hi_repeats >= 2) glo /= 2;
      next = lo->x - glo * (hi->x - lo->x) / (ghi - glo);
      next = std::clamp(next, lo->x + kBracketMargin * w, hi->x - kBracketMargin * w);
    } else {
      if (options.stop_at_floor && last && g < 0 && last->g < 0 && x > last->x &&
          (g - last->g) / (x - last->x) < kStepSearchMinSlope) {
        result.end = StepSearchEnd::kFloor;
        break;
      }
      next = x - g / std::max(result.slope, kStepSearchMinSlope);
      next = std::clamp(next, x - options.max_move, x + options.max_move);
    }
    next = std::clamp(next, options.min_x, options.max_x);
    if (std::abs(next - x) < kMinMove) {
      result.end = StepSearchEnd::kPinned;
      break;
    }
    last = p;
    x = next;
  }
  return result;
}

}  // namespace ddc::codec
