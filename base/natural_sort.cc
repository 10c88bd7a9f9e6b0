// SPDX-License-Identifier: Apache-2.0
#include "base/natural_sort.h"

#include <cstddef>
#include <string>

#include "ddcodec/animation_io.h"

namespace ddc::base {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

int NaturalCompare(std::string_view a, std::string_view b) {
  size_t i = 0;
  size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a[i]) && IsDigit(b[j])) {
      // Compare the two digit runs by value: skip leading zeros, then a longer run is
      // larger, and equal lengths compare digit by digit.
      size_t ai = i;
      size_t bj = j;
      while (ai < a.size() && a[ai] == '0') ++ai;
      while (bj < b.size() && b[bj] == '0') ++bj;
      size_t a_end = ai;
      size_t b_end = bj;
      while (a_end < a.size() && IsDigit(a[a_end])) ++a_end;
      while (b_end < b.size() && IsDigit(b[b_end])) ++b_end;
      const size_t a_len = a_end - ai;
      const size_t b_len = b_end - bj;
      if (a_len != b_len) return a_len < b_len ? -1 : 1;
      const int digits = a.substr(ai, a_len).compare(b.substr(bj, b_len));
      if (digits != 0) return digits < 0 ? -1 : 1;
      i = a_end;
      j = b_end;
      continue;
    }
    const unsigned char ca = static_cast<unsigned char>(a[i]);
    const unsigned char cb = static_cast<unsigned char>(b[j]);
    if (ca != cb) return ca < cb ? -1 : 1;
    ++i;
    ++j;
  }
  const bool a_done = i == a.size();
  const bool b_done = j == b.size();
  if (a_done != b_done) return a_done ? -1 : 1;
  // Equal by value: break the tie bytewise (only differing zero padding gets here).
  const int bytes = a.compare(b);
  return bytes < 0 ? -1 : (bytes > 0 ? 1 : 0);
}

}  // namespace ddc::base

namespace ddc {

bool NaturalLess(const std::string& a, const std::string& b) {
  return base::NaturalCompare(a, b) < 0;
}

}  // namespace ddc
