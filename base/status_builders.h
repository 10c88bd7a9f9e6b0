// SPDX-License-Identifier: Apache-2.0
// One constructor per common StatusCode, so that modules do not each define their own
// "Status Invalid(message)". The message is kept as given: callers' messages are part of
// the documented errors (docs/ERRORS.md) and some tests compare them. Not installed.
#ifndef DDC_BASE_STATUS_BUILDERS_H_
#define DDC_BASE_STATUS_BUILDERS_H_

#include <string>
#include <utility>

#include "ddcodec/status.h"

namespace ddc {

inline Status InvalidArgument(std::string message) {
  return Status(StatusCode::kInvalidArgument, std::move(message));
}

inline Status IoError(std::string message) {
  return Status(StatusCode::kIoError, std::move(message));
}

inline Status NumericalFailure(std::string message) {
  return Status(StatusCode::kNumericalFailure, std::move(message));
}

// What a `catch (const std::bad_alloc&)` at an API boundary returns: kResourceExhausted with
// `message` ("out of memory while encoding"). No exception crosses the public API, and
// running out of memory on a large input is a result the caller can act on, not a crash.
inline Status OutOfMemory(std::string message) {
  return Status(StatusCode::kResourceExhausted, std::move(message));
}

}  // namespace ddc

#endif  // DDC_BASE_STATUS_BUILDERS_H_
