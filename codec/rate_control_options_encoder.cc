// SPDX-License-Identifier: Apache-2.0
// The names of the rate-control measures and the one check of RateControlOptions, shared by
// EncodeToTarget and the front ends that build the options (ddenc).
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "ddcodec/rate_control.h"

namespace ddc {
namespace {

constexpr std::array<std::pair<RateMeasure, const char*>, 3> kMeasureNames = {{
    {RateMeasure::kBpfv, "bpfv"},
    {RateMeasure::kKg, "kg"},
    {RateMeasure::kSted, "sted"},
}};

bool IsMeasure(RateMeasure measure) {
  for (const auto& [m, name] : kMeasureNames) {
    if (m == measure) return true;
  }
  return false;
}

// EncodeToTarget's wording of each problem.
const char* ProblemMessage(RateControlProblem problem) {
  switch (problem) {
    case RateControlProblem::kNone:
      return "";
    case RateControlProblem::kUnknownTarget:
      return "rate control: unknown target measure";
    case RateControlProblem::kBadMinimize:
      return "rate control: minimize must be kg or sted";
    case RateControlProblem::kBadValue:
      return "rate control: the target value must be positive and finite";
    case RateControlProblem::kBadEffort:
      return "rate control: effort must be 0, 1 or 2";
    case RateControlProblem::kBadTolerance:
      return "rate control: tolerance must be in (0, 0.5]";
    case RateControlProblem::kTooFewTrials:
      return "rate control: max_trials must be at least 4";
    case RateControlProblem::kStedWithoutVertexOrder:
      return "rate control: STED needs the vertex order kept (a reordered stream cannot be "
             "compared with the input)";
  }
  return "rate control: invalid options";
}

}  // namespace

const char* RateMeasureName(RateMeasure measure) {
  for (const auto& [m, name] : kMeasureNames) {
    if (m == measure) return name;
  }
  return "unknown";
}

Result<RateMeasure> ParseRateMeasure(const std::string& name) {
  std::string valid;
  for (const auto& [m, n] : kMeasureNames) {
    if (name == n) return m;
    valid += valid.empty() ? n : std::string(", ") + n;
  }
  return InvalidArgument("unknown rate measure '" + name + "' (valid: " + valid + ")");
}

bool RateControlUsesSted(const RateControlOptions& rc) {
  return rc.target == RateMeasure::kSted ||
         (rc.target == RateMeasure::kBpfv && rc.minimize == RateMeasure::kSted);
}

RateControlProblem FindRateControlProblem(const RateControlOptions& rc,
                                          const EncoderOptions& base) {
  if (!IsMeasure(rc.target)) return RateControlProblem::kUnknownTarget;
  if (rc.minimize != RateMeasure::kKg && rc.minimize != RateMeasure::kSted) {
    return RateControlProblem::kBadMinimize;
  }
  if (!(rc.value > 0) || !std::isfinite(rc.value)) return RateControlProblem::kBadValue;
  if (rc.effort > 2) return RateControlProblem::kBadEffort;
  if (!(rc.tolerance > 0 && rc.tolerance <= 0.5)) return RateControlProblem::kBadTolerance;
  if (rc.max_trials < 4) return RateControlProblem::kTooFewTrials;
  if (RateControlUsesSted(rc) && !KeepsVertexOrder(base.keep_order)) {
    return RateControlProblem::kStedWithoutVertexOrder;
  }
  return RateControlProblem::kNone;
}

Status ValidateRateControlOptions(const RateControlOptions& rc, const EncoderOptions& base) {
  const RateControlProblem problem = FindRateControlProblem(rc, base);
  if (problem == RateControlProblem::kNone) return OkStatus();
  return InvalidArgument(ProblemMessage(problem));
}

}  // namespace ddc
