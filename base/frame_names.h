// SPDX-License-Identifier: Apache-2.0
// What a frame may be called. Frame names become file names (WriteAnimationFolder) and are
// stored in streams (docs/FORMAT.md, "Metadata keys"), so one rule serves the writer, the
// encoder (which refuses what its decoder would) and the decoder (which refuses streams whose
// names the writer would refuse, or that would escape the output folder).
#ifndef DDC_BASE_FRAME_NAMES_H_
#define DDC_BASE_FRAME_NAMES_H_

#include <string>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::base {

// Longest frame name, in bytes (with an extension it still fits NAME_MAX = 255).
inline constexpr size_t kMaxFrameNameBytes = 240;

// kInvalidArgument, naming the frame and (escaped) the name, unless every name is non-empty,
// at most kMaxFrameNameBytes long, does not start with '.' (hidden files are not read back;
// "." and ".." are folders), holds no '/', '\\' or control byte (0x00-0x1F, 0x7F: a NUL ends
// a file name, '\n' separates names in a stream, ESC would reach a terminal), and the names
// are in strictly increasing natural order (so that a folder reads back in frame order).
Status CheckFrameNames(const std::vector<std::string>& names);

// `name` for a message, in single quotes, its control bytes and '\\' written as \xNN / \\,
// so that a name taken from a stream cannot drive a terminal.
std::string QuotedName(const std::string& name);

}  // namespace ddc::base

#endif  // DDC_BASE_FRAME_NAMES_H_
