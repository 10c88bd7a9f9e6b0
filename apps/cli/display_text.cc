// SPDX-License-Identifier: Apache-2.0
#include "display_text.h"

#include <algorithm>
#include <cstdio>

namespace ddc::cli {

// Length of the well-formed UTF-8 sequence starting at s[i] (1 to 4; its value in
// *code_point), or 0 when none starts there.
size_t Utf8SequenceLength(const std::string& s, size_t i, uint32_t* code_point) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) {
    *code_point = lead;
    return 1;
  }
  size_t length;
  uint32_t value, min_value;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, value = lead & 0x1Fu, min_value = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, value = lead & 0x0Fu, min_value = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, value = lead & 0x07u, min_value = 0x10000;
  } else {
    return 0;  // a continuation byte, an overlong lead (C0, C1) or beyond U+10FFFF (F5..FF)
  }
  if (s.size() - i < length) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    value = (value << 6) | (byte(i + k) & 0x3Fu);
  }
  // Overlong forms, UTF-16 surrogates and values past U+10FFFF are not UTF-8 (RFC 3629).
  if (value < min_value || (value >= 0xD800 && value <= 0xDFFF) || value > 0x10FFFF) return 0;
  *code_point = value;
  return length;
}

// C0, DEL and C1: what a terminal may obey rather than show.
bool IsControlCodePoint(uint32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

std::string DisplayText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    uint32_t code_point = 0;
    const size_t length = Utf8SequenceLength(text, i, &code_point);
    if (length == 0 || IsControlCodePoint(code_point)) {
      // Every byte of the character: C1 controls are two bytes in UTF-8.
      for (size_t k = 0; k < std::max<size_t>(length, 1); ++k) {
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(text[i + k]));
        out += buffer;
      }
      i += std::max<size_t>(length, 1);
    } else if (text[i] == '\\') {
      out += "\\\\";
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
}

}  // namespace ddc::cli
