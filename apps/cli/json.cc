// SPDX-License-Identifier: Apache-2.0
#include "json.h"

#include <cstdio>

#include "display_text.h"

namespace ddc::cli {

void Json::Prefix(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
  if (key != nullptr) {
    Escape(key, &out_);
    out_ += ':';
  }
}

void Json::Prefix(const std::string& key) {
  Prefix(static_cast<const char*>(nullptr));
  Escape(key, &out_);
  out_ += ':';
}

void Json::Escape(const std::string& s, std::string* out) {
  *out += '"';
  for (size_t i = 0; i < s.size();) {
    const auto u = static_cast<unsigned char>(s[i]);
    uint32_t code_point = 0;
    const size_t length = Utf8SequenceLength(s, i, &code_point);
    if (length == 0) {
      *out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER for a byte outside UTF-8
      ++i;
    } else if (u == '"' || u == '\\') {
      *out += '\\';
      *out += s[i++];
    } else if (IsControlCodePoint(code_point)) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(code_point));
      *out += buffer;
      i += length;
    } else {
      out->append(s, i, length);
      i += length;
    }
  }
  *out += '"';
}

Json& Json::BeginObject(const char* key) {
  Prefix(key);
  out_ += '{';
  first_.push_back(true);
  return *this;
}

Json& Json::EndObject() {
  out_ += '}';
  first_.pop_back();
  return *this;
}

Json& Json::BeginArray(const char* key) {
  Prefix(key);
  out_ += '[';
  first_.push_back(true);
  return *this;
}

Json& Json::EndArray() {
  out_ += ']';
  first_.pop_back();
  return *this;
}

Json& Json::String(const char* key, const std::string& value) {
  Prefix(key);
  Escape(value, &out_);
  return *this;
}

Json& Json::String(const std::string& key, const std::string& value) {
  Prefix(key);
  Escape(value, &out_);
  return *this;
}

Json& Json::Number(const char* key, double value) {
  Prefix(key);
  if (value != value || value - value != 0) {
    out_ += "null";
  } else {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    out_ += buffer;
  }
  return *this;
}

Json& Json::Integer(const char* key, uint64_t value) {
  Prefix(key);
  out_ += std::to_string(value);
  return *this;
}

Json& Json::Bool(const char* key, bool value) {
  Prefix(key);
  out_ += value ? "true" : "false";
  return *this;
}

}  // namespace ddc::cli
