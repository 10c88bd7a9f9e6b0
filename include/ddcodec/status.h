// SPDX-License-Identifier: Apache-2.0
// Error reporting for every ddcodec function: a Status (stable code + message) or a
// Result<T> (a value or a non-OK Status). No exception crosses the API.
#ifndef DDCODEC_STATUS_H_
#define DDCODEC_STATUS_H_

#include <optional>
#include <string>
#include <utility>

#include "ddcodec/export.h"

namespace ddc {

// Stable values (logs, CLI exit codes, bindings): append only, never renumber.
enum class StatusCode : int {
  kOk = 0,
  kInvalidArgument = 1,  // the caller broke a documented precondition, or input data is malformed
  kTruncated = 2,        // input ended early; more bytes could help
  kCorruptData = 3,      // not a valid .ddm stream (bad magic, checksum, inconsistent payload)
  kUnsupportedVersion = 4,  // stream from a newer or unknown format version
  kLimitExceeded = 5,       // the stream asks for more than the caller's DecoderLimits allow
  kNumericalFailure = 6,    // e.g. a sparse factorization found a matrix not positive definite
  kResourceExhausted = 7,   // allocation failed
  kInternal = 8,            // an invariant failed: a bug, please report it
  kIoError = 9,             // a file could not be opened, read or written
};

// Upper-case name of a code, e.g. "CORRUPT_DATA". Never null.
DDC_EXPORT const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "CORRUPT_DATA: range decoder ran past chunk 3"; "OK" for success.
  DDC_EXPORT std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status OkStatus() { return Status(); }

// A value of type T or the Status that explains why there is none. T need not be
// default-constructible. Constructing from an OK Status is a bug (it becomes kInternal).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}         // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {  // NOLINT: implicit by design
    if (status_.ok()) status_ = Status(StatusCode::kInternal, "Result built from an OK status");
  }

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  // Preconditions: ok(). Accessing the value of an error Result is undefined.
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace ddc

#endif  // DDCODEC_STATUS_H_
