// SPDX-License-Identifier: Apache-2.0
// The pattern search of rate control: a coordinate search over the discrete encoder parameters
// (basis size, anchor count, basis bits) of a candidate encoding, one axis at a time, each
// move kept only when the caller says the moved candidate is better.
#ifndef DDC_CODEC_PATTERN_SEARCH_ENCODER_H_
#define DDC_CODEC_PATTERN_SEARCH_ENCODER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::codec {

// The parameters a candidate of rate control fixes (its δ step is searched for each).
struct TrialShape {
  uint32_t basis_size = 0;    // 0: the encoder's rule; the pattern search leaves it
  uint32_t anchor_count = 0;  // 0: the encoder's default; the pattern search leaves it
  uint32_t basis_bits = 16;

  // Lexicographic on (basis_size, anchor_count, basis_bits): a key for ordered containers.
  bool operator<(const TrialShape& o) const;
  bool operator==(const TrialShape& o) const;
};

enum class PatternAxis { kBasisSize, kAnchors, kBasisBits };

struct PatternMove {
  PatternAxis axis = PatternAxis::kAnchors;
  // kBasisSize, kAnchors: one step multiplies or divides by it (rounded; a step that rounds
  // back to the same r moves r by 1). kBasisBits: one step is +-1 bit, the factor unused.
  double factor = 2;
};

struct PatternSearchOptions {
  std::vector<PatternMove> moves;  // in the order searched; an axis may come more than once
  int rounds = 1;     // passes over `moves`; a pass that improves nothing ends the search
  int max_steps = 3;  // moves in a row along one axis and direction
  // Bounds of the steps: r in [1, max_basis_size], anchors in [1, max_anchor_count], basis
  // bits in [min_basis_bits, max_basis_bits]. A step that a bound stops is not tried.
  uint32_t max_basis_size = 1;
  uint32_t max_anchor_count = 1;
  uint32_t min_basis_bits = 8;
  uint32_t max_basis_bits = 24;
};

struct PatternSearchCallbacks {
  // False: no evaluation is left; the search ends.
  std::function<bool()> budget_left;
  // The basis bits of a shape whose r or anchor count a step changed (they follow those);
  // `shape`'s own basis bits are those of the shape it left.
  std::function<uint32_t(const TrialShape& shape)> rule_basis_bits;
  // Evaluates `shape`, one step from the best along `axis` in `direction` (+1 or -1). Returns
  // the new best shape when the evaluation beats the best (`shape` itself, or a variant the
  // caller evaluated with it), std::nullopt otherwise, or an error that the search returns.
  std::function<Result<std::optional<TrialShape>>(const TrialShape& shape, PatternAxis axis,
                                                  int direction)>
      try_shape;
};

// From `start`, for each move in turn: steps up while try_shape takes the step (at most
// max_steps times), and only if the first step up was not taken, steps down the same way. Axes
// whose coordinate is 0 in the current best are skipped. Returns the best shape reached.
Result<TrialShape> PatternSearch(const TrialShape& start, const PatternSearchOptions& options,
                                 const PatternSearchCallbacks& callbacks);

}  // namespace ddc::codec

#endif  // DDC_CODEC_PATTERN_SEARCH_ENCODER_H_
