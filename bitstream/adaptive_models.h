// SPDX-License-Identifier: Apache-2.0
// Adaptive probability models for the range coder. Each model object is one independent context
// set: the caller creates one per stream (e.g. per PCA coefficient column) on both sides, in the
// same state, and feeds them the same symbol sequence. The state and its update rules are integer
// only and specified in docs/FORMAT.md ("Entropy coder"), so encoder and decoder stay bit-exact.
//
// Coding happens through the models:
//   model.Encode(encoder, value)   defined inline in "bitstream/range_encoder.h"
//   model.Decode(decoder)          defined inline in "bitstream/range_decoder.h"
// so a decoder-only translation unit never includes encoder code. Thread safety: a model is
// mutated by every call; use one per thread (copying a model copies its state).
#ifndef DDC_BITSTREAM_ADAPTIVE_MODELS_H_
#define DDC_BITSTREAM_ADAPTIVE_MODELS_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitstream/range_coder_shared.h"

namespace ddc::bitstream {

class RangeEncoder;
class RangeDecoder;

// Adaptive probability of one binary event. State: p = P(bit == 0) in units of 2^-32, and the
// number n of bits seen (saturating). Update after each bit x (target t = 2^32 if x == 0, else 0):
//   while n < 2^s - 2:  p += (t - p) * floor(2^16 / (n + 2)) / 2^16   (rate ~ 1/(n+2): a
//                       Krichevsky-Trofimov count estimator, fast learning), then ++n;
//   afterwards:         p += (t - p) / 2^s                            (exponential forgetting,
//                       window ~ 2^s bits, tracks drifting statistics).
// s = adaptation_shift in [1, 15] (clamped). Larger s: closer to the static entropy on stationary
// data, slower tracking of changes. The default suits i.i.d.-like residual columns.
class AdaptiveBitModel {
 public:
  static constexpr int kDefaultAdaptationShift = 12;
  static constexpr int kMinAdaptationShift = 1;
  static constexpr int kMaxAdaptationShift = 15;

  explicit AdaptiveBitModel(int adaptation_shift = kDefaultAdaptationShift)
      : shift_(static_cast<uint8_t>(adaptation_shift < kMinAdaptationShift   ? kMinAdaptationShift
                                    : adaptation_shift > kMaxAdaptationShift ? kMaxAdaptationShift
                                                                             : adaptation_shift)) {}

  // P(bit == 0) in units of 2^-16, always in [1, 2^16 - 1].
  uint32_t P0() const {
    const uint32_t p = p_ >> 16;
    return p + (p == 0);
  }
  // Learns one coded bit (0 or 1). Called by Encode/Decode; exposed for tests and cost estimates.
  void Update(uint32_t bit) {
    const uint32_t limit = (1u << shift_) - 2;
    if (count_ < limit) {
      const uint32_t rate = kProbOne / (count_ + 2u);  // in units of 2^-16, <= 2^15
      ++count_;
      if (bit == 0) {
        p_ += static_cast<uint32_t>((((uint64_t{1} << 32) - p_) * rate) >> 16);
      } else {
        p_ -= static_cast<uint32_t>((static_cast<uint64_t>(p_) * rate) >> 16);
      }
    } else if (bit == 0) {
      p_ += static_cast<uint32_t>(((uint64_t{1} << 32) - p_) >> shift_);
    } else {
      p_ -= p_ >> shift_;
    }
  }

  inline void Encode(RangeEncoder& enc, uint32_t bit);  // bit: 0 or nonzero (= 1)
  inline uint32_t Decode(RangeDecoder& dec);            // returns 0 or 1

 private:
  uint32_t p_ = 1u << 31;  // P(0) = 1/2; invariant 1 <= p_ <= 2^32 - 1
  uint16_t count_ = 0;
  uint8_t shift_;
};

// Adaptive distribution over symbols 0..num_symbols-1 (num_symbols clamped to [1, kMaxSymbols]).
// Frequencies start at 1 and grow by kIncrement per coded symbol; when the total would exceed
// 2^16 every frequency is halved (f = (f + 1) / 2, so none reaches 0). Encode and decode cost
// O(num_symbols) (cumulative sums by linear scan): intended for small alphabets (<= ~64).
class AdaptiveFrequencyModel {
 public:
  static constexpr uint32_t kMaxSymbols = 4096;
  static constexpr uint32_t kIncrement = 32;

  explicit AdaptiveFrequencyModel(uint32_t num_symbols);

  uint32_t num_symbols() const { return static_cast<uint32_t>(freq_.size()); }
  uint32_t total() const { return total_; }
  uint32_t frequency(uint32_t symbol) const { return freq_[symbol]; }
  void Update(uint32_t symbol) {
    freq_[symbol] += kIncrement;
    total_ += kIncrement;
    if (total_ > kMaxFrequencyTotal) Rescale();
  }

  // Precondition: symbol < num_symbols().
  inline void Encode(RangeEncoder& enc, uint32_t symbol);
  // Returns a symbol < num_symbols().
  inline uint32_t Decode(RangeDecoder& dec);

 private:
  void Rescale();

  std::vector<uint32_t> freq_;
  uint32_t total_;
};

// Adaptive coder for signed integers with heavy-tailed, roughly Laplacian distributions of any
// scale; supports every int32_t value, INT32_MIN..INT32_MAX. Binarization of v:
//   1. zero flag (one context): 1 if v == 0, else 0;                         [v == 0: done]
//   2. sign (one context): 1 if v < 0;
//   3. magnitude class k = floor(log2 |v|) in 0..31, 5 bits MSB first through a binary tree of
//      31 contexts (so the class distribution is learned exactly, whatever the scale);
//   4. the k bits of |v| below its leading 1, MSB first: the first min(k, 3) through a binary
//      tree of contexts private to class k (7 per class), the remaining k - 3 as raw
//      equiprobable bits.
// See bitstream/README.md for why. All contexts use the same adaptation_shift.
class AdaptiveIntegerModel {
 public:
  static constexpr int kContextMantissaBits = 3;
  static constexpr int kNumClasses = 32;

  explicit AdaptiveIntegerModel(int adaptation_shift = AdaptiveBitModel::kDefaultAdaptationShift);

  inline void Encode(RangeEncoder& enc, int32_t value);
  // A stream that decodes to a magnitude outside int32_t (impossible from a valid encoder)
  // marks the decoder corrupt and returns 0.
  inline int32_t Decode(RangeDecoder& dec);

 private:
  static constexpr int kMantissaContextsPerClass = 1 << kContextMantissaBits;  // node 1..7 used

  AdaptiveBitModel zero_;
  AdaptiveBitModel sign_;
  std::array<AdaptiveBitModel, kNumClasses> class_tree_;  // nodes 1..31
  std::array<AdaptiveBitModel, kNumClasses * kMantissaContextsPerClass> mantissa_;
};

}  // namespace ddc::bitstream

#endif  // DDC_BITSTREAM_ADAPTIVE_MODELS_H_
