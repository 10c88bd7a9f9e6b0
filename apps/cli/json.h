// SPDX-License-Identifier: Apache-2.0
// The JSON the tools print (--json).
#ifndef DDC_APPS_CLI_JSON_H_
#define DDC_APPS_CLI_JSON_H_

#include <cstdint>
#include <string>
#include <vector>

namespace ddc::cli {

// A minimal JSON writer: objects, arrays, strings (escaped), numbers (%.9g; non-finite as
// null) and booleans. Commas are inserted automatically. The output is always valid JSON and
// plain to print: keys and values may hold any bytes (NUL included), control characters
// (C0, DEL, C1) become \u00XX, bytes that are not well-formed UTF-8 become U+FFFD.
class Json {
 public:
  Json& BeginObject(const char* key = nullptr);
  Json& EndObject();
  Json& BeginArray(const char* key = nullptr);
  Json& EndArray();
  Json& String(const char* key, const std::string& value);
  Json& String(const std::string& key, const std::string& value);  // key may hold NUL
  Json& Number(const char* key, double value);
  Json& Integer(const char* key, uint64_t value);
  Json& Bool(const char* key, bool value);
  // Array elements.
  Json& String(const std::string& value) { return String(nullptr, value); }
  Json& Number(double value) { return Number(nullptr, value); }
  const std::string& str() const { return out_; }

 private:
  void Prefix(const char* key);
  void Prefix(const std::string& key);
  static void Escape(const std::string& s, std::string* out);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
};

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_JSON_H_
