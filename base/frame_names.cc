// SPDX-License-Identifier: Apache-2.0
#include "base/frame_names.h"

#include <cstdio>

#include "base/natural_sort.h"
#include "base/status_builders.h"

namespace ddc::base {
namespace {

bool IsControl(unsigned char c) { return c < 0x20 || c == 0x7F; }

// Why `name` cannot be a frame name, or empty when it can (the order is checked apart).
std::string Defect(const std::string& name) {
  if (name.empty()) return "is an empty name";
  if (name[0] == '.') return "starts with '.' (hidden files are not read)";
  if (name.size() > kMaxFrameNameBytes) return "is too long";
  for (const char c : name) {
    if (c == '/' || c == '\\' || IsControl(static_cast<unsigned char>(c))) {
      return "holds '/', '\\' or a control character";
    }
  }
  return "";
}

}  // namespace

std::string QuotedName(const std::string& name) {
  std::string out = "'";
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\\') {
      out += "\\\\";
    } else if (IsControl(u)) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "'";
}

Status CheckFrameNames(const std::vector<std::string>& names) {
  for (size_t f = 0; f < names.size(); ++f) {
    const std::string& name = names[f];
    if (const std::string defect = Defect(name); !defect.empty()) {
      // An empty name has nothing to quote; its wording is the one tests and users know.
      if (name.empty()) return InvalidArgument("frame " + std::to_string(f) + " has an empty name");
      return InvalidArgument("frame " + std::to_string(f) + " name " +
                             QuotedName(name.substr(0, 64)) + " " + defect);
    }
    if (f > 0 && NaturalCompare(names[f - 1], name) >= 0) {
      return InvalidArgument(
          "frame names " + QuotedName(names[f - 1]) + " (frame " + std::to_string(f - 1) +
          ") and " + QuotedName(name) + " (frame " + std::to_string(f) +
          ") are not in increasing natural order: the files would read back in another order");
    }
  }
  return OkStatus();
}

}  // namespace ddc::base
