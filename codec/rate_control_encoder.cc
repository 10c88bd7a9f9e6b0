// SPDX-License-Identifier: Apache-2.0
// EncodeToTarget: trial encodes searching the basis size r, anchor count, basis bits and the
// δ step for a rate or distortion target. Design and measurements: codec/README.md,
// "Rate control".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <new>
#include <optional>
#include <utility>

#include "base/animation_storage.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "codec/pattern_search_encoder.h"
#include "codec/reference_extent_encoder.h"
#include "codec/step_search_encoder.h"
#include "ddcodec/decoder.h"
#include "ddcodec/rate_control.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"
#include "pca/trajectory_rows.h"

namespace ddc {
namespace codec {
namespace {

using Clock = std::chrono::steady_clock;

// Tuning constants, measured on samba (codec/README.md, "Rate control").
// At the best r for a rate, the PCA floor (KG of the PCA alone) is about this share of the
// total KG.
constexpr double kFloorShare = 0.55;
// Basis bits b = x + offset, with x the δ bits (step = diagonal 2^-x): the b of least KG
// (resp. STED) at a fixed rate on samba, r and anchors fixed, b swept (codec/README.md).
constexpr double kKgBasisBitsOffset = 4.5;
constexpr double kStedBasisBitsOffset = 1.0;
// Anchors at the start: V / divisor (at least one per component). More anchors lower the KG
// (a low-frequency error) at a coarser step, which STED (local shape) dislikes.
constexpr double kKgAnchorDivisor = 12.0;
constexpr double kStedAnchorDivisor = 25.0;
// Rate targets: the first r is kBasisVectorsPerBpfv * sqrt(B) per 10^4 vertices, with B the
// bpfv left after the parts that do not grow with r, measured by a probe encode at
// r = kProbeBasisSize. (samba: best r 53, 111, 160 at 0.5, 1, 2 bpfv.)
constexpr double kBasisVectorsPerBpfv = 125.0;
constexpr uint32_t kProbeBasisSize = 16;
// Initial slopes of the 1-D step search: d ln(bpfv)/dx and -d ln(D)/dx per δ bit.
constexpr double kDefaultRateSlope = 0.22;
constexpr double kDefaultDistortionSlope = 0.30;
constexpr double kStartDeltaBits = 10.0;
constexpr double kMinDeltaBits = 0.0;
constexpr double kMaxDeltaBits = 26.0;
constexpr double kMaxStepMove = 4.0;     // bits per secant move before a bracket exists
constexpr uint32_t kMaxInnerTrials = 8;  // per step search
constexpr double kMoveGain = 0.005;      // a shape must be 0.5 % better to be taken

struct Evaluated {
  TrialShape shape;  // the shape the trial encoded
  RateControlTrial trial;
  EncodedStream stream;
  EncoderOptions options;
  QualityReport quality;  // valid when trial.measured (trial.kg is the encoder's own, always)
};

struct Candidate {
  bool valid = false;  // false: the trial budget ran out before any trial of the shape
  TrialShape shape;
  Evaluated best;
  bool met = false;  // within the target's tolerance
  double score = 0;  // lower is better, comparable among candidates with equal `met`
};

class Searcher {
 public:
  Searcher(const AnimationView& animation, const EncoderOptions& base, const RateControlOptions& rc)
      : animation_(animation), base_(base), rc_(rc) {}

  Status Run();
  RateControlResult TakeResult();

 private:
  bool RateTarget() const { return rc_.target == RateMeasure::kBpfv; }
  bool Measurable() const { return KeepsVertexOrder(base_.keep_order); }
  bool BudgetLeft() const { return trials_.size() < rc_.max_trials; }
  double Distortion(const Evaluated& e, RateMeasure m) const {
    return m == RateMeasure::kSted ? e.trial.sted : e.trial.kg;
  }
  uint32_t MaxRank() const { return static_cast<uint32_t>(pca_kg_.size() - 1); }
  uint32_t RankForPcaKg(double kg) const;
  uint32_t EffectiveRank(uint32_t basis_size) const {
    return basis_size > 0 ? basis_size : RankForPcaKg(base_.target_pca_kg);
  }
  // The basis-bits rule at δ bits x.
  uint32_t BasisBits(double delta_bits) const;
  // A shape with the given r and anchors and the basis bits of the rule at the step it is
  // predicted to need (from `reference`, a trial of another shape, when given).
  TrialShape RuleShape(uint32_t basis_size, uint32_t anchor_count,
                       const Evaluated* reference) const;
  // Where the step search of `shape` should start: the δ bits of `reference` (a trial of
  // another shape), moved by the rate the change of shape is predicted to add (rate targets).
  double StartBits(const TrialShape& shape, const Evaluated& reference) const;

  Result<Evaluated> Trial(const TrialShape& shape, double delta_bits, bool measure);
  Status Measure(Evaluated* e);
  Status Finish();
  // The step search of one shape, from start_bits; `seed`, a trial of the same shape made
  // earlier (the probe), is its first point instead of a new trial.
  Result<Candidate> Evaluate(const TrialShape& shape, double start_bits, const Evaluated* seed);
  void Score(Candidate* c) const;
  static bool Better(const Candidate& a, const Candidate& b, double gain);
  // Evaluates a shape whose step search has not run (it starts from `reference`'s step, or
  // kStartDeltaBits; a reference of the same shape is the search's first point); with
  // follow_rule, a shape whose step ends far from the one its basis bits were chosen for is
  // evaluated again with the rule's bits. True if it became the best.
  Result<bool> TryShape(const TrialShape& shape, const Evaluated* reference, bool follow_rule);
  // The pattern search from the best shape (pattern_search_encoder.h), over the axes that
  // effort and the search_* options allow.
  Status RunPatternSearch();

  // The caller's arrays, read by every trial in place: the search never copies the input.
  const AnimationView animation_;
  const EncoderOptions base_;
  const RateControlOptions rc_;
  double diagonal_ = 0;
  std::vector<double> pca_kg_;             // KG of the PCA alone at r = 0 .. rank
  double rate_slope_ = kDefaultRateSlope;  // g-units (ln) per δ bit
  double distortion_slope_ = kDefaultDistortionSlope;
  std::vector<RateControlTrial> trials_;
  std::map<TrialShape, bool>
      tried_;            // shapes whose step search ran (a lone probe trial is not one)
  int bits_offset_ = 0;  // learned correction of the basis-bits rule (effort 2)
  std::optional<Candidate> best_;
  Clock::time_point start_ = Clock::now();
};

uint32_t Searcher::RankForPcaKg(double kg) const {
  for (uint32_t r = 1; r < pca_kg_.size(); ++r) {
    if (pca_kg_[r] <= kg) return r;
  }
  return MaxRank();
}

uint32_t Searcher::BasisBits(double delta_bits) const {
  if (!rc_.search_basis_bits) return base_.basis_bits;
  // Basis quantization errors are smooth and global (they raise KG, hardly STED); δ errors
  // are local. The best b at a given rate tracks x with an offset that depends on the measure.
  const bool kg_like =
      RateTarget() ? rc_.minimize == RateMeasure::kKg : rc_.target == RateMeasure::kKg;
  const double bits =
      delta_bits + (kg_like ? kKgBasisBitsOffset : kStedBasisBitsOffset) + bits_offset_;
  return static_cast<uint32_t>(std::clamp(std::lround(bits), 8L, 24L));
}

TrialShape Searcher::RuleShape(uint32_t basis_size, uint32_t anchor_count,
                               const Evaluated* reference) const {
  TrialShape s;
  s.basis_size = basis_size;
  s.anchor_count = anchor_count;
  s.basis_bits = BasisBits(reference ? reference->trial.delta_bits : kStartDeltaBits);
  if (reference != nullptr && RateTarget()) {
    for (int i = 0; i < 2; ++i) s.basis_bits = BasisBits(StartBits(s, *reference));
  }
  return s;
}

double Searcher::StartBits(const TrialShape& shape, const Evaluated& b) const {
  const double x = b.trial.delta_bits;
  if (!RateTarget()) return x;
  double basis = 0, anchors = 0, deltas = 0;
  for (const SectionSize& s : b.stream.stats.sections) {
    if (s.id == StreamSection::kBasis) basis = s.bpfv;
    if (s.id == StreamSection::kAnchors) anchors = s.bpfv;
    if (s.id == StreamSection::kDeltas) deltas = s.bpfv;
  }
  // Basis and anchor values grow with r, anchors with their count; the δ of the extra,
  // weaker columns cost little at the same step; one basis bit costs ~3r/V bpfv.
  const double r0 = std::max<uint32_t>(1, b.trial.basis_size);
  const double r1 = std::max<uint32_t>(1, EffectiveRank(shape.basis_size));
  const double a0 = std::max<uint32_t>(1, b.trial.anchor_count);
  const double a1 = shape.anchor_count > 0 ? shape.anchor_count : a0;
  const double predicted =
      b.trial.bpfv + basis * (r1 / r0 - 1) +
      3.0 * r1 / animation_.num_vertices * (double(shape.basis_bits) - b.trial.basis_bits) +
      anchors * (r1 * a1 / (r0 * a0) - 1) + deltas * (std::pow(r1 / r0, 0.3) - 1);
  const double moved = x - std::log(std::max(predicted, 1e-6) / rc_.value) / rate_slope_;
  return std::clamp(moved, x - kMaxStepMove, x + kMaxStepMove);
}

Status Searcher::Measure(Evaluated* e) {
  if (e->trial.measured || !Measurable()) return OkStatus();
  const auto t0 = Clock::now();
  DDC_ASSIGN_OR_RETURN(const AnimatedMesh decoded,
                       Decode(e->stream.bytes.data(), e->stream.bytes.size()));
  DDC_ASSIGN_OR_RETURN(e->quality, CompareAnimations(animation_, ViewOf(decoded), rc_.metrics));
  e->trial.measured = true;
  e->trial.sted = e->quality.sted;
  e->trial.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  // Keep the record of this trial in step, and report it again now that it is measured.
  trials_[e->trial.index] = e->trial;
  if (rc_.on_trial) rc_.on_trial(e->trial);
  return OkStatus();
}

Result<Evaluated> Searcher::Trial(const TrialShape& shape, double delta_bits, bool measure) {
  const auto t0 = Clock::now();
  Evaluated e;
  e.shape = shape;
  e.options = base_;
  e.options.basis_size = shape.basis_size;
  e.options.anchor_count = shape.anchor_count;
  e.options.basis_bits = shape.basis_bits;
  e.options.delta_step = diagonal_ * std::exp2(-delta_bits);
  DDC_ASSIGN_OR_RETURN(e.stream, Encode(animation_, e.options));
  const EncodeStats& stats = e.stream.stats;
  e.options.basis_size = stats.basis_size;  // explicit: Encode(options) reproduces the bytes
  e.options.anchor_count = stats.anchor_count;
  e.options.delta_step = stats.delta_step;
  if (stats.weight_bits != 0) e.options.weight_bits = stats.weight_bits;
  e.trial.index = static_cast<uint32_t>(trials_.size());
  e.trial.basis_size = stats.basis_size;
  e.trial.basis_bits = shape.basis_bits;
  e.trial.anchor_count = stats.anchor_count;
  e.trial.delta_step = stats.delta_step;
  e.trial.delta_bits = delta_bits;
  e.trial.bpfv = stats.total_bpfv;
  e.trial.kg = stats.kg;  // the encoder decodes its own stream: KG needs no decode here
  e.trial.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  trials_.push_back(e.trial);
  if (rc_.on_trial) rc_.on_trial(trials_.back());
  if (measure) DDC_RETURN_IF_ERROR(Measure(&e));
  return e;
}

// The 1-D search over the δ bits x for one shape (step_search_encoder.h), on a g that
// increases with x and is 0 at the goal:
//   rate target:        g = ln(bpfv / R),          accepted when |bpfv/R - 1| <= min(tol/3, 1 %)
//   distortion target:  g = ln(Y (1 - tol/2) / D), accepted when Y (1 - tol) <= D <= Y
// The slope it learns carries over to the next shape. Returns an invalid candidate when the
// trial budget ran out before any trial of this shape.
Result<Candidate> Searcher::Evaluate(const TrialShape& shape, double start_bits,
                                     const Evaluated* seed) {
  const bool rate = RateTarget();
  const double tol = rc_.tolerance;
  const double rate_tol = std::min(tol / 3, 0.01);
  const RateMeasure measure = rate ? rc_.minimize : rc_.target;
  const double goal = rate ? rc_.value : rc_.value * (1 - tol / 2);
  double& slope = rate ? rate_slope_ : distortion_slope_;

  std::optional<Evaluated> chosen;  // best trial of this shape so far
  auto accepted = [&](const Evaluated& e) {
    if (rate) return std::abs(e.trial.bpfv / rc_.value - 1) <= rate_tol;
    const double d = Distortion(e, measure);
    return d <= rc_.value && d >= rc_.value * (1 - tol);
  };
  // Preference among this shape's trials: rate: closest rate; distortion: feasible
  // (D <= Y) with the least rate, else the least distortion.
  auto prefer = [&](const Evaluated& a, const Evaluated& b) {
    if (rate)
      return std::abs(std::log(a.trial.bpfv / goal)) < std::abs(std::log(b.trial.bpfv / goal));
    const bool fa = Distortion(a, measure) <= rc_.value, fb = Distortion(b, measure) <= rc_.value;
    if (fa != fb) return fa;
    return fa ? a.trial.bpfv < b.trial.bpfv : Distortion(a, measure) < Distortion(b, measure);
  };

  StepSearchOptions step;
  step.start = seed ? seed->trial.delta_bits : start_bits;
  step.min_x = kMinDeltaBits;
  step.max_x = kMaxDeltaBits;
  step.slope = slope;
  step.max_move = kMaxStepMove;
  step.max_evaluations = kMaxInnerTrials;
  // A distortion that stops falling with x is the PCA floor: the target is below what this
  // shape can reach.
  step.stop_at_floor = !rate;
  bool first = true;
  const auto evaluate = [&](double x) -> Result<std::optional<StepSample>> {
    const bool seeded = seed != nullptr && first;
    first = false;
    if (!seeded && !BudgetLeft()) return std::optional<StepSample>();
    Evaluated e;
    if (seeded) {
      e = *seed;
      if (measure == RateMeasure::kSted && !rate) DDC_RETURN_IF_ERROR(Measure(&e));
    } else {
      DDC_ASSIGN_OR_RETURN(e, Trial(shape, x, /*measure=*/measure == RateMeasure::kSted && !rate));
    }
    StepSample sample;
    sample.g = rate ? std::log(e.trial.bpfv / goal)
                    : std::log(goal / std::max(Distortion(e, measure), 1e-300));
    sample.accepted = accepted(e);
    if (!chosen || prefer(e, *chosen)) chosen = std::move(e);
    return std::optional<StepSample>(sample);
  };
  DDC_ASSIGN_OR_RETURN(const StepSearchResult searched, SearchStep(step, evaluate));
  slope = searched.slope;
  Candidate c;
  if (!chosen) return c;
  c.valid = true;
  c.shape = shape;
  if (measure == RateMeasure::kSted) DDC_RETURN_IF_ERROR(Measure(&*chosen));
  c.best = std::move(*chosen);
  Score(&c);
  return c;
}

void Searcher::Score(Candidate* c) const {
  const RateControlTrial& t = c->best.trial;
  if (RateTarget()) {
    c->met = std::abs(t.bpfv / rc_.value - 1) <= rc_.tolerance;
    if (!c->met || (rc_.minimize == RateMeasure::kSted && !t.measured)) {
      c->score = std::abs(std::log(t.bpfv / rc_.value));  // closest rate
      return;
    }
    // Distortion brought to the exact target rate assuming D ∝ 1/rate locally (the trials
    // of a shape land within 1 %, so this only breaks near-ties fairly).
    c->score = Distortion(c->best, rc_.minimize) * (t.bpfv / rc_.value);
  } else {
    // Met = feasible: a distortion below the target is never a miss (the step search aims
    // at the band [Y (1 - tol), Y] only so as not to spend more rate than needed).
    const double d = Distortion(c->best, rc_.target);
    c->met = d <= rc_.value;
    c->score = c->met ? t.bpfv * (d / rc_.value)  // rate brought to the target, D ∝ 1/rate
                      : d;                        // infeasible candidates rank by distortion
  }
}

bool Searcher::Better(const Candidate& a, const Candidate& b, double gain) {
  if (a.met != b.met) return a.met;
  return a.score < b.score * (1 - gain);
}

Result<bool> Searcher::TryShape(const TrialShape& shape, const Evaluated* reference,
                                bool follow_rule) {
  if (tried_.count(shape) || !BudgetLeft()) return false;
  tried_[shape] = true;
  const Evaluated* seed = reference != nullptr && reference->shape == shape ? reference : nullptr;
  DDC_ASSIGN_OR_RETURN(
      Candidate c,
      Evaluate(shape, reference ? StartBits(shape, *reference) : kStartDeltaBits, seed));
  if (!c.valid) return false;
  if (follow_rule && rc_.search_basis_bits && BudgetLeft()) {
    TrialShape fixed = shape;
    fixed.basis_bits = BasisBits(c.best.trial.delta_bits);
    if (fixed.basis_bits != shape.basis_bits && !tried_.count(fixed)) {
      tried_[fixed] = true;
      DDC_ASSIGN_OR_RETURN(Candidate again, Evaluate(fixed, StartBits(fixed, c.best), nullptr));
      if (again.valid && Better(again, c, 0)) c = std::move(again);
    }
  }
  if (!best_ || Better(c, *best_, kMoveGain)) {
    best_ = std::move(c);
    return true;
  }
  return false;
}

Status Searcher::RunPatternSearch() {
  // Moves in the order searched: r (multiplicative steps), anchors (doubling), basis bits
  // (+-1), r in finer steps.
  PatternSearchOptions options;
  const bool thorough = rc_.effort >= 2;
  if (thorough && rc_.search_basis_size) options.moves.push_back({PatternAxis::kBasisSize, 1.25});
  if (rc_.search_anchors) options.moves.push_back({PatternAxis::kAnchors, 2.0});
  if (thorough && rc_.search_basis_bits) options.moves.push_back({PatternAxis::kBasisBits, 1.0});
  if (thorough && rc_.search_basis_size) options.moves.push_back({PatternAxis::kBasisSize, 1.1});
  options.rounds = thorough ? 2 : 1;
  options.max_steps = 3;
  options.max_basis_size = MaxRank();
  options.max_anchor_count = animation_.num_vertices;
  options.min_basis_bits = 8;
  options.max_basis_bits = 24;

  PatternSearchCallbacks callbacks;
  callbacks.budget_left = [this] { return BudgetLeft(); };
  callbacks.rule_basis_bits = [this](const TrialShape& s) {
    return RuleShape(s.basis_size, s.anchor_count, &best_->best).basis_bits;
  };
  callbacks.try_shape = [this](const TrialShape& shape, PatternAxis axis,
                               int direction) -> Result<std::optional<TrialShape>> {
    const Evaluated reference = best_->best;  // TryShape may replace best_
    DDC_ASSIGN_OR_RETURN(const bool took,
                         TryShape(shape, &reference, axis != PatternAxis::kBasisBits));
    if (!took) return std::optional<TrialShape>();
    if (axis == PatternAxis::kBasisBits) bits_offset_ += direction;  // the rule follows a win
    return std::optional<TrialShape>(best_->shape);
  };
  return PatternSearch(best_->shape, options, callbacks).status();
}

Status Searcher::Run() {
  diagonal_ = FirstFrameReferenceExtent(animation_).diagonal;  // the encoder's unit too
  DDC_FAIL_IF(!(diagonal_ > 0) || !std::isfinite(diagonal_), kInvalidArgument,
              "the first frame has no extent: rate control needs a nonzero bounding box");
  {
    DDC_ASSIGN_OR_RETURN(const pca::TrajectoryRows trajectories,
                         pca::TrajectoryRows::OfAnimation(animation_));
    pca::PcaOptions pca_options;
    pca_options.rank = pca::RankChoice::Explicit(0);
    pca_options.threads = base_.threads;
    DDC_ASSIGN_OR_RETURN(const pca::PcaResult pca, pca::ComputePca(trajectories, pca_options));
    pca_kg_ = pca::PcaKgErrorPerRank(pca.spectrum, pca.total_energy);
    // Usable rank: eigenvalues above round-off (relative to the largest).
    Eigen::Index rank = 0;
    while (rank < pca.spectrum.size() && pca.spectrum[rank] > 1e-12 * pca.spectrum[0]) ++rank;
    pca_kg_.resize(static_cast<size_t>(std::max<Eigen::Index>(rank, 1)) + 1);
  }
  DDC_FAIL_IF(pca_kg_.size() < 2 || !(pca_kg_[0] > 0), kInvalidArgument,
              "the animation has no motion to encode (PCA rank 0)");

  const uint32_t V = animation_.num_vertices;
  const bool kg_like =
      RateTarget() ? rc_.minimize == RateMeasure::kKg : rc_.target == RateMeasure::kKg;
  uint32_t basis_size = base_.basis_size;
  uint32_t anchor_count = base_.anchor_count;
  if (rc_.search_anchors) {
    const double divisor = kg_like ? kKgAnchorDivisor : kStedAnchorDivisor;
    anchor_count = std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(V / divisor)));
  }
  std::optional<Evaluated> probe;
  if (rc_.search_basis_size) {
    if (rc_.target == RateMeasure::kKg) {
      basis_size = RankForPcaKg(kFloorShare * rc_.value);
    } else {
      // A probe at a small r measures the rate parts that do not grow with r (rate targets),
      // or relates STED to KG so that the KG rule applies (STED targets).
      // The probe is a trial, not a search: when the first shape below is the probe's (small
      // meshes, whose r rule gives kProbeBasisSize), its step search starts from this trial.
      const TrialShape probe_shape =
          RuleShape(std::min<uint32_t>(MaxRank(), kProbeBasisSize), anchor_count, nullptr);
      DDC_ASSIGN_OR_RETURN(probe, Trial(probe_shape, kStartDeltaBits, /*measure=*/!RateTarget()));
      if (RateTarget()) {
        double variable = 0;
        for (const SectionSize& s : probe->stream.stats.sections) {
          if (s.id == StreamSection::kBasis || s.id == StreamSection::kAnchors ||
              s.id == StreamSection::kDeltas) {
            variable += s.bpfv;
          }
        }
        const double budget =
            std::max(rc_.value - (probe->trial.bpfv - variable), 0.05 * rc_.value);
        basis_size = static_cast<uint32_t>(std::clamp<long>(
            std::lround(kBasisVectorsPerBpfv * std::sqrt(budget) * V / 10000.0), 1, MaxRank()));
      } else {
        const double ratio = probe->trial.kg / std::max(probe->trial.sted, 1e-300);
        basis_size = RankForPcaKg(kFloorShare * rc_.value * ratio);
      }
    }
  }
  // The first shape; its step search starts where the probe predicts the target (rate
  // targets), or from the probe itself when the shapes agree.
  const Evaluated* reference = probe ? &*probe : nullptr;
  DDC_RETURN_IF_ERROR(
      TryShape(RuleShape(basis_size, anchor_count, reference), reference, /*follow_rule=*/true)
          .status());
  if (!best_) return Status(StatusCode::kInternal, "rate control ran no trial");
  if (rc_.effort == 0) return Finish();

  // Fixed point on r: the r whose PCA floor is kFloorShare of the KG reached.
  if (rc_.search_basis_size && best_->shape.basis_size > 0) {
    for (int i = 0; i < 2 && BudgetLeft(); ++i) {
      const uint32_t r = RankForPcaKg(kFloorShare * best_->best.trial.kg);
      const double change = std::abs(double(r) - best_->shape.basis_size) / best_->shape.basis_size;
      if (change < 0.1) break;
      const Evaluated from = best_->best;
      DDC_ASSIGN_OR_RETURN(const bool took,
                           TryShape(RuleShape(r, best_->shape.anchor_count, &from), &from, true));
      if (!took) break;
    }
  }
  DDC_RETURN_IF_ERROR(RunPatternSearch());
  return Finish();
}

Status Searcher::Finish() {
  // The chosen stream's full quality report (STED, RMSE, ...) when the order allows it.
  return Measure(&best_->best);
}

RateControlResult Searcher::TakeResult() {
  RateControlResult result;
  result.stream = std::move(best_->best.stream);
  result.options = best_->best.options;
  result.target_met = best_->met;
  result.quality_measured = best_->best.trial.measured;
  result.quality = std::move(best_->best.quality);
  result.trials = std::move(trials_);
  result.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return result;
}

}  // namespace
}  // namespace codec

Result<RateControlResult> EncodeToTarget(const AnimatedMesh& animation, const EncoderOptions& base,
                                         const RateControlOptions& rc) {
  DDC_RETURN_IF_ERROR(base::CheckAnimationStorage(animation));
  return EncodeToTarget(ViewOf(animation), base, rc);
}

Result<RateControlResult> EncodeToTarget(const AnimationView& animation, const EncoderOptions& base,
                                         const RateControlOptions& rc) {
  DDC_RETURN_IF_ERROR(ValidateAnimation(animation));
  DDC_RETURN_IF_ERROR(ValidateEncoderOptions(base));
  DDC_RETURN_IF_ERROR(ValidateRateControlOptions(rc, base));
  try {
    codec::Searcher searcher(animation, base, rc);
    DDC_RETURN_IF_ERROR(searcher.Run());
    return searcher.TakeResult();
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory during rate control");
  }
}

}  // namespace ddc
