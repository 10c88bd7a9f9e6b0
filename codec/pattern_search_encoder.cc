// SPDX-License-Identifier: Apache-2.0
#include "codec/pattern_search_encoder.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "base/status_macros.h"

namespace ddc::codec {
namespace {

// One step from `from` along `move`; std::nullopt when the bounds leave the shape as it is.
std::optional<TrialShape> Step(const TrialShape& from, const PatternMove& move, int direction,
                               const PatternSearchOptions& options,
                               const PatternSearchCallbacks& callbacks) {
  TrialShape to = from;
  switch (move.axis) {
    case PatternAxis::kBasisSize: {
      const long max_r = options.max_basis_size;
      const double r =
          direction > 0 ? from.basis_size * move.factor : from.basis_size / move.factor;
      to.basis_size = static_cast<uint32_t>(std::clamp<long>(std::lround(r), 1, max_r));
      if (to.basis_size == from.basis_size) {
        to.basis_size =
            std::clamp<uint32_t>(from.basis_size + direction, 1, options.max_basis_size);
      }
      to.basis_bits = callbacks.rule_basis_bits(to);
      break;
    }
    case PatternAxis::kAnchors: {
      const long max_anchors = options.max_anchor_count;
      const double a =
          direction > 0 ? from.anchor_count * move.factor : from.anchor_count / move.factor;
      to.anchor_count = static_cast<uint32_t>(std::clamp<long>(std::lround(a), 1, max_anchors));
      to.basis_bits = callbacks.rule_basis_bits(to);
      break;
    }
    case PatternAxis::kBasisBits:
      to.basis_bits = static_cast<uint32_t>(std::clamp<int>(
          static_cast<int>(from.basis_bits) + direction, static_cast<int>(options.min_basis_bits),
          static_cast<int>(options.max_basis_bits)));
      break;
  }
  if (to == from) return std::nullopt;
  return to;
}

bool Searchable(const TrialShape& shape, PatternAxis axis) {
  switch (axis) {
    case PatternAxis::kBasisSize:
      return shape.basis_size > 0;
    case PatternAxis::kAnchors:
      return shape.anchor_count > 0;
    case PatternAxis::kBasisBits:
      return true;
  }
  return false;
}

}  // namespace

bool TrialShape::operator<(const TrialShape& o) const {
  return std::tie(basis_size, anchor_count, basis_bits) <
         std::tie(o.basis_size, o.anchor_count, o.basis_bits);
}

bool TrialShape::operator==(const TrialShape& o) const {
  return std::tie(basis_size, anchor_count, basis_bits) ==
         std::tie(o.basis_size, o.anchor_count, o.basis_bits);
}

Result<TrialShape> PatternSearch(const TrialShape& start, const PatternSearchOptions& options,
                                 const PatternSearchCallbacks& callbacks) {
  TrialShape best = start;
  for (int round = 0; round < options.rounds; ++round) {
    bool improved_round = false;
    for (const PatternMove& move : options.moves) {
      if (!Searchable(best, move.axis)) continue;
      for (const int direction : {+1, -1}) {
        bool improved_here = false;
        for (int step = 0; step < options.max_steps && callbacks.budget_left(); ++step) {
          const std::optional<TrialShape> next = Step(best, move, direction, options, callbacks);
          if (!next) break;
          DDC_ASSIGN_OR_RETURN(const std::optional<TrialShape> taken,
                               callbacks.try_shape(*next, move.axis, direction));
          if (!taken) break;
          best = *taken;
          improved_here = improved_round = true;
        }
        if (improved_here) break;  // the opposite direction is the worse side
      }
    }
    if (!improved_round) break;
  }
  return best;
}

}  // namespace ddc::codec
