// SPDX-License-Identifier: Apache-2.0
// Hand-written scanning primitives shared by the text parsers (OBJ, OFF, ASCII PLY). They work
// on [p, end) with a readable sentinel at *end and never read past it.
#ifndef DDC_MESH_TEXT_SCAN_H_
#define DDC_MESH_TEXT_SCAN_H_

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>

namespace ddc::mesh {

inline bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
inline bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }
inline bool IsDigit(char c) { return c >= '0' && c <= '9'; }
// Ends a number token: blank, line end, comment start.
inline bool EndsToken(char c) { return IsBlank(c) || IsLineEnd(c) || c == '#'; }

inline const char* SkipBlanks(const char* p, const char* end) {
  while (p < end && IsBlank(*p)) ++p;
  return p;
}

// Moves past the end of the current line ("\n", "\r\n" or a lone "\r"); returns end if none.
inline const char* SkipLine(const char* p, const char* end) {
  while (p < end && !IsLineEnd(*p)) ++p;
  if (p < end) {
    if (*p == '\r' && p + 1 < end && p[1] == '\n') ++p;
    ++p;
  }
  return p;
}

// True at p == end, a line end, or a comment: nothing more on this line.
inline bool AtLineEnd(const char* p, const char* end) {
  return p >= end || IsLineEnd(*p) || *p == '#';
}

enum class NumberError { kOk, kNotANumber, kNaN, kInfinite, kTooLarge };

// Parses a decimal number at p (no leading blanks; an optional '+' is accepted) into the
// nearest float32 (correct rounding straight from the text, never via double), and moves p
// past it. The number must be followed by a blank, a line end, '#' or end. Values too small
// for float32 round to a subnormal or zero; too large ones are kTooLarge. "nan" and "inf"
// are rejected as kNaN / kInfinite.
inline NumberError ParseFloat(const char*& p, const char* end, float* out) {
  const char* start = p;
  if (start < end && *start == '+' && start + 1 < end && start[1] != '-' && start[1] != '+') {
    ++start;
  }
  float value = 0.0f;
  auto [ptr, ec] = std::from_chars(start, end, value, std::chars_format::general);
  if (ec == std::errc::invalid_argument || (ptr < end && !EndsToken(*ptr))) {
    return NumberError::kNotANumber;
  }
  if (ec == std::errc::result_out_of_range) {
    // Out of float32 range: too large is an error, too small underflows like the hardware.
    double wide = 0.0;
    auto [wide_ptr, wide_ec] = std::from_chars(start, end, wide, std::chars_format::general);
    if (wide_ptr != ptr) return NumberError::kNotANumber;
    if (wide_ec == std::errc::result_out_of_range) {
      // Beyond double too: decide by the exponent's sign ("1e-400" vs "1e400").
      const char* e = static_cast<const char*>(std::memchr(start, 'e', ptr - start));
      if (e == nullptr) e = static_cast<const char*>(std::memchr(start, 'E', ptr - start));
      if (e == nullptr || e + 1 >= ptr || e[1] != '-') return NumberError::kTooLarge;
      value = (*start == '-') ? -0.0f : 0.0f;
    } else {
      if (std::fabs(wide) > std::numeric_limits<float>::max()) return NumberError::kTooLarge;
      value = static_cast<float>(wide);
    }
  }
  if (std::isnan(value)) return NumberError::kNaN;
  if (std::isinf(value)) return NumberError::kInfinite;
  *out = value;
  p = ptr;
  return NumberError::kOk;
}

// Parses an optionally signed decimal integer with |value| < 2^62 at p; moves p past the
// digits. Does not check what follows. Returns false when no digit is there or on overflow.
inline bool ParseInteger(const char*& p, const char* end, int64_t* out) {
  const char* q = p;
  bool negative = false;
  if (q < end && (*q == '-' || *q == '+')) {
    negative = *q == '-';
    ++q;
  }
  if (q >= end || !IsDigit(*q)) return false;
  int64_t value = 0;
  constexpr int64_t kLimit = int64_t{1} << 62;
  while (q < end && IsDigit(*q)) {
    const int digit = *q - '0';
    if (value > (kLimit - 1 - digit) / 10) return false;  // value * 10 + digit >= 2^62
    value = value * 10 + digit;
    ++q;
  }
  *out = negative ? -value : value;
  p = q;
  return true;
}

// The token at p for an error message: up to 24 printable characters, quoted; "end of line"
// or "end of file" when there is none.
inline std::string TokenForMessage(const char* p, const char* end) {
  if (p >= end) return "end of file";
  if (IsLineEnd(*p)) return "end of line";
  std::string token = "'";
  for (int i = 0; i < 24 && p < end && !IsBlank(*p) && !IsLineEnd(*p); ++i, ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c >= 0x20 && c < 0x7f) {
      token += static_cast<char>(c);
    } else {
      static const char kHex[] = "0123456789abcdef";
      token += "\\x";
      token += kHex[c >> 4];
      token += kHex[c & 15];
    }
  }
  return token + "'";
}

inline const char* NumberErrorText(NumberError error) {
  switch (error) {
    case NumberError::kOk:
      return "ok";
    case NumberError::kNotANumber:
      return "expected a number";
    case NumberError::kNaN:
      return "coordinate is NaN";
    case NumberError::kInfinite:
      return "coordinate is infinite";
    case NumberError::kTooLarge:
      return "coordinate out of float32 range";
  }
  return "bad number";
}

}  // namespace ddc::mesh

#endif  // DDC_MESH_TEXT_SCAN_H_
