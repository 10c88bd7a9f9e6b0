// SPDX-License-Identifier: Apache-2.0
// Text taken from a stream (metadata, frame names) shown safely: the UTF-8 decoding the
// terminal output and the JSON writer share.
#ifndef DDC_APPS_CLI_DISPLAY_TEXT_H_
#define DDC_APPS_CLI_DISPLAY_TEXT_H_

#include <cstddef>
#include <cstdint>
#include <string>

namespace ddc::cli {

// Text made safe for a terminal or a log: control characters (C0, DEL, C1), bytes that are
// not well-formed UTF-8, and '\\' are written as \xNN / \\, so that ESC and OSC sequences are
// shown, never obeyed.
std::string DisplayText(const std::string& text);

// Length of the well-formed UTF-8 sequence (RFC 3629) starting at s[i] (1 to 4; its value in
// *code_point), or 0 when none starts there. i < s.size().
size_t Utf8SequenceLength(const std::string& s, size_t i, uint32_t* code_point);

// C0, DEL and C1: what a terminal may obey rather than show.
bool IsControlCodePoint(uint32_t c);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_DISPLAY_TEXT_H_
