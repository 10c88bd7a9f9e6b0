// SPDX-License-Identifier: Apache-2.0
// PatternSearch, rate control's coordinate search over (basis size, anchors, basis bits), on
// synthetic scores: it walks to the minimum of a convex score, goes down an axis only when
// going up did not pay, takes no tie, stops on a plateau or at a local minimum, respects the
// bounds and the evaluation budget, and returns the caller's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <vector>

#include "codec/pattern_search_encoder.h"

namespace ddc::codec {
namespace {

TrialShape Shape(uint32_t r, uint32_t anchors, uint32_t bits) {
  TrialShape s;
  s.basis_size = r;
  s.anchor_count = anchors;
  s.basis_bits = bits;
  return s;
}

// The moves of rate control at effort 2 (codec/rate_control_encoder.cc).
PatternSearchOptions Effort2Options() {
  PatternSearchOptions o;
  o.moves = {{PatternAxis::kBasisSize, 1.25},
             {PatternAxis::kAnchors, 2.0},
             {PatternAxis::kBasisBits, 1.0},
             {PatternAxis::kBasisSize, 1.1}};
  o.rounds = 2;
  o.max_steps = 3;
  o.max_basis_size = 200;
  o.max_anchor_count = 5000;
  return o;
}

// Unlimited budget, and r or anchor steps keep the bits of the shape they left; try_shape is
// the test's.
PatternSearchCallbacks OpenCallbacks() {
  PatternSearchCallbacks c;
  c.budget_left = [] { return true; };
  c.rule_basis_bits = [](const TrialShape& s) { return s.basis_bits; };
  return c;
}

// A score to minimize; a tried shape is taken when it beats the best by `gain`. Records the
// shapes tried, in order; declines after `budget` tries.
struct Landscape {
  std::function<double(const TrialShape&)> score;
  double gain = 0;
  size_t budget = 1000;
  std::vector<TrialShape> tried;
  double best_score = 0;

  PatternSearchCallbacks Callbacks(const TrialShape& start) {
    best_score = score(start);
    PatternSearchCallbacks c;
    c.budget_left = [this] { return tried.size() < budget; };
    c.rule_basis_bits = [](const TrialShape& s) { return s.basis_bits; };
    c.try_shape = [this](const TrialShape& s, PatternAxis,
                         int) -> Result<std::optional<TrialShape>> {
      tried.push_back(s);
      const double v = score(s);
      if (!(v < best_score * (1 - gain))) return std::optional<TrialShape>();
      best_score = v;
      return std::optional<TrialShape>(s);
    };
    return c;
  }
};

TrialShape SearchFrom(const TrialShape& start, const PatternSearchOptions& options,
                      Landscape* land) {
  const Result<TrialShape> r = PatternSearch(start, options, land->Callbacks(start));
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  for (const TrialShape& s : land->tried) {
    // 0 (the encoder's rule) stays 0; anything else stays in bounds.
    EXPECT_GE(s.basis_size, start.basis_size == 0 ? 0u : 1u);
    EXPECT_LE(s.basis_size, options.max_basis_size);
    EXPECT_GE(s.anchor_count, start.anchor_count == 0 ? 0u : 1u);
    EXPECT_LE(s.anchor_count, options.max_anchor_count);
    EXPECT_GE(s.basis_bits, options.min_basis_bits);
    EXPECT_LE(s.basis_bits, options.max_basis_bits);
  }
  return r.value();
}

// Convex in log r, log anchors and the bits, least at (40, 100, 12).
double Bowl(const TrialShape& s) {
  return 1 + std::abs(std::log(s.basis_size / 40.0)) + std::abs(std::log(s.anchor_count / 100.0)) +
         0.1 * std::abs(static_cast<double>(s.basis_bits) - 12);
}

TEST(RateControlPatternSearchTest, WalksToTheMinimumOfAConvexScore) {
  Landscape land;
  land.score = Bowl;
  PatternSearchOptions o = Effort2Options();
  o.rounds = 10;
  const TrialShape best = SearchFrom(Shape(10, 25, 16), o, &land);
  EXPECT_EQ(best.anchor_count, 100u);
  EXPECT_EQ(best.basis_bits, 12u);
  EXPECT_NEAR(best.basis_size, 40.0, 40 * 0.05);
}

TEST(RateControlPatternSearchTest, GoesDownOnlyWhenTheFirstStepUpIsNotTaken) {
  PatternSearchOptions o;
  o.moves = {{PatternAxis::kAnchors, 2.0}};
  o.max_anchor_count = 5000;
  o.max_basis_size = 100;

  Landscape up;  // better with more anchors: 50, 100, 200 (max_steps), never 12
  up.score = [](const TrialShape& s) { return 1000.0 / s.anchor_count; };
  EXPECT_EQ(SearchFrom(Shape(10, 25, 16), o, &up).anchor_count, 200u);
  EXPECT_EQ(up.tried,
            (std::vector<TrialShape>{Shape(10, 50, 16), Shape(10, 100, 16), Shape(10, 200, 16)}));

  Landscape down;  // better with fewer: 50 refused, then 13, 7, 4 (halves rounded up)
  down.score = [](const TrialShape& s) { return static_cast<double>(s.anchor_count); };
  EXPECT_EQ(SearchFrom(Shape(10, 25, 16), o, &down).anchor_count, 4u);
  EXPECT_EQ(down.tried, (std::vector<TrialShape>{Shape(10, 50, 16), Shape(10, 13, 16),
                                                 Shape(10, 7, 16), Shape(10, 4, 16)}));
}

TEST(RateControlPatternSearchTest, TiesAreNotTaken) {
  const TrialShape start = Shape(10, 25, 16);
  Landscape equal;  // every neighbour scores as the start
  equal.score = [](const TrialShape&) { return 1.0; };
  EXPECT_EQ(SearchFrom(start, Effort2Options(), &equal), start);
  EXPECT_EQ(equal.tried.size(), 8u);  // one step each way on each of the 4 moves, one round

  Landscape near;  // every neighbour better, by less than the gain asked for
  near.gain = 0.005;
  near.score = [start](const TrialShape& s) { return s == start ? 1.0 : 1.0 - 0.0025; };
  EXPECT_EQ(SearchFrom(start, Effort2Options(), &near), start);
}

TEST(RateControlPatternSearchTest, APlateauStopsTheSearchAfterOneRound) {
  // Flat around the start, better far away: each move tries one step each way, once.
  Landscape land;
  land.score = [](const TrialShape& s) { return s.anchor_count > 1000 ? 0.5 : 1.0; };
  const TrialShape start = Shape(10, 25, 16);
  EXPECT_EQ(SearchFrom(start, Effort2Options(), &land), start);
  EXPECT_EQ(land.tried,
            (std::vector<TrialShape>{Shape(13, 25, 16), Shape(8, 25, 16), Shape(10, 50, 16),
                                     Shape(10, 13, 16), Shape(10, 25, 17), Shape(10, 25, 15),
                                     Shape(11, 25, 16), Shape(9, 25, 16)}));
}

TEST(RateControlPatternSearchTest, ALocalMinimumHoldsTheSearch) {
  // Anchors: a dip at 25, the global minimum at 800.
  Landscape land;
  land.score = [](const TrialShape& s) {
    return s.anchor_count >= 800 ? 0.1 : 1 + std::abs(std::log(s.anchor_count / 25.0));
  };
  PatternSearchOptions o = Effort2Options();
  o.rounds = 5;
  EXPECT_EQ(SearchFrom(Shape(10, 25, 16), o, &land).anchor_count, 25u);
}

TEST(RateControlPatternSearchTest, TheBudgetEndsTheSearch) {
  for (size_t budget : {0u, 1u, 2u, 5u}) {
    Landscape land;
    land.score = Bowl;
    land.budget = budget;
    SearchFrom(Shape(10, 25, 16), Effort2Options(), &land);
    EXPECT_EQ(land.tried.size(), budget);
  }
}

TEST(RateControlPatternSearchTest, AxesAtZeroAreLeftToTheEncoder) {
  Landscape land;
  land.score = [](const TrialShape& s) { return 30.0 - s.basis_bits; };  // more bits pay
  const TrialShape best = SearchFrom(Shape(0, 0, 16), Effort2Options(), &land);
  EXPECT_EQ(best, Shape(0, 0, 22));  // 17, 18, 19 in round 1, up to 22 in round 2
  for (const TrialShape& s : land.tried) {
    EXPECT_EQ(s.basis_size, 0u);
    EXPECT_EQ(s.anchor_count, 0u);
  }
}

TEST(RateControlPatternSearchTest, StepsRoundAndStopAtTheBounds) {
  PatternSearchOptions o;
  o.moves = {{PatternAxis::kBasisSize, 1.1}};
  o.max_basis_size = 4;
  o.max_anchor_count = 10;
  Landscape land;
  land.score = [](const TrialShape&) { return 1.0; };
  // r = 3: 3.3 rounds back to 3, so the step is +1; down 2.7 rounds to 3, so -1.
  SearchFrom(Shape(3, 5, 16), o, &land);
  EXPECT_EQ(land.tried, (std::vector<TrialShape>{Shape(4, 5, 16), Shape(2, 5, 16)}));

  // At the top of every axis only the step down is tried.
  o.moves = {{PatternAxis::kBasisSize, 1.25},
             {PatternAxis::kAnchors, 2.0},
             {PatternAxis::kBasisBits, 1.0}};
  Landscape top;
  top.score = land.score;
  SearchFrom(Shape(4, 10, 24), o, &top);
  EXPECT_EQ(top.tried,
            (std::vector<TrialShape>{Shape(3, 10, 24), Shape(4, 5, 24), Shape(4, 10, 23)}));
}

TEST(RateControlPatternSearchTest, RAndAnchorStepsTakeTheRulesBasisBits) {
  PatternSearchOptions o = Effort2Options();
  std::vector<TrialShape> asked;
  PatternSearchCallbacks c = OpenCallbacks();
  c.rule_basis_bits = [&](const TrialShape& s) {
    asked.push_back(s);
    return 10 + s.basis_size % 3;
  };
  std::vector<TrialShape> tried;
  c.try_shape = [&](const TrialShape& s, PatternAxis, int) -> Result<std::optional<TrialShape>> {
    tried.push_back(s);
    return std::optional<TrialShape>();
  };
  ASSERT_TRUE(PatternSearch(Shape(10, 25, 16), o, c).ok());
  // r and anchor steps ask the rule (with the bits of the shape they left); bits steps do not.
  ASSERT_EQ(asked.size(), 6u);
  EXPECT_EQ(asked[0], Shape(13, 25, 16));
  ASSERT_EQ(tried.size(), 8u);
  EXPECT_EQ(tried[0], Shape(13, 25, 11));
  EXPECT_EQ(tried[2], Shape(10, 50, 11));
  EXPECT_EQ(tried[4], Shape(10, 25, 17));
  EXPECT_EQ(tried[5], Shape(10, 25, 15));
}

TEST(RateControlPatternSearchTest, TheSearchGoesOnFromTheShapeTheCallerReturns) {
  // The caller may take a variant of the tried shape (rate control re-runs a shape with the
  // rule's basis bits): the next step starts from that variant.
  PatternSearchOptions o;
  o.moves = {{PatternAxis::kAnchors, 2.0}};
  o.max_anchor_count = 1000;
  o.max_basis_size = 100;
  PatternSearchCallbacks c = OpenCallbacks();
  std::vector<TrialShape> tried;
  c.try_shape = [&](const TrialShape& s, PatternAxis, int) -> Result<std::optional<TrialShape>> {
    tried.push_back(s);
    if (tried.size() > 1) return std::optional<TrialShape>();
    TrialShape variant = s;
    variant.basis_bits = 12;
    return std::optional<TrialShape>(variant);
  };
  const Result<TrialShape> r = PatternSearch(Shape(10, 25, 16), o, c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value(), Shape(10, 50, 12));
  EXPECT_EQ(tried, (std::vector<TrialShape>{Shape(10, 50, 16), Shape(10, 100, 12)}));
}

TEST(RateControlPatternSearchTest, ARoundFollowsOnlyARoundThatMoved) {
  // Better with more anchors up to 400: round 1 takes 50, 100, 200; round 2 takes 400 and
  // refuses 800; round 3 refuses 800 and 200, moves nothing, and round 4 never starts.
  PatternSearchOptions o;
  o.moves = {{PatternAxis::kAnchors, 2.0}};
  o.max_anchor_count = 5000;
  o.max_basis_size = 100;
  o.rounds = 5;
  Landscape land;
  land.score = [](const TrialShape& s) { return std::abs(std::log(s.anchor_count / 400.0)) + 1; };
  EXPECT_EQ(SearchFrom(Shape(10, 25, 16), o, &land).anchor_count, 400u);
  EXPECT_EQ(land.tried,
            (std::vector<TrialShape>{Shape(10, 50, 16), Shape(10, 100, 16), Shape(10, 200, 16),
                                     Shape(10, 400, 16), Shape(10, 800, 16), Shape(10, 800, 16),
                                     Shape(10, 200, 16)}));
}

TEST(RateControlPatternSearchTest, ACallerErrorIsReturned) {
  PatternSearchCallbacks c = OpenCallbacks();
  c.try_shape = [](const TrialShape&, PatternAxis, int) -> Result<std::optional<TrialShape>> {
    return Status(StatusCode::kInternal, "trial failed");
  };
  const Result<TrialShape> r = PatternSearch(Shape(10, 25, 16), Effort2Options(), c);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInternal);
}

}  // namespace
}  // namespace ddc::codec
