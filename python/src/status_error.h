// SPDX-License-Identifier: Apache-2.0
// A non-OK ddc::Status on its way to Python, where the translator registered by
// RegisterStatusErrors turns it into the ddcodec.Error subclass of its family
// (python/ddcodec/_errors.py), with the status's message and code.
#ifndef DDC_PYTHON_SRC_STATUS_ERROR_H_
#define DDC_PYTHON_SRC_STATUS_ERROR_H_

#include <stdexcept>
#include <utility>

#include "ddcodec/status.h"

namespace ddc::python {

class StatusError : public std::runtime_error {
 public:
  explicit StatusError(Status status)
      : std::runtime_error(status.ToString()), status_(std::move(status)) {}
  const Status& status() const { return status_; }

 private:
  Status status_;
};

// Throws StatusError unless `status` is OK. Call with the GIL held (after the library call).
inline void ThrowIfError(const Status& status) {
  if (!status.ok()) throw StatusError(status);
}

template <typename T>
T ValueOrThrow(Result<T>&& result) {
  ThrowIfError(result.status());
  return std::move(result).value();
}

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_STATUS_ERROR_H_
