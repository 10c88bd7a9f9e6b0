// SPDX-License-Identifier: Apache-2.0
// The bytes of a stream handed to the decoder: a Python bytes object, immutable, so its buffer
// may be read with the GIL released.
#ifndef DDC_PYTHON_SRC_STREAM_BYTES_H_
#define DDC_PYTHON_SRC_STREAM_BYTES_H_

#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>

namespace ddc::python {

struct StreamBytes {
  explicit StreamBytes(const pybind11::bytes& bytes) {
    char* buffer = nullptr;
    Py_ssize_t length = 0;
    PyBytes_AsStringAndSize(bytes.ptr(), &buffer, &length);
    data = reinterpret_cast<const uint8_t*>(buffer);
    size = static_cast<size_t>(length);
  }
  const uint8_t* data = nullptr;
  size_t size = 0;
};

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_STREAM_BYTES_H_
