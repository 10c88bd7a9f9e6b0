// SPDX-License-Identifier: Apache-2.0
#include "status_error.h"

#include <exception>

#include "bindings.h"

namespace py = pybind11;

namespace ddc::python {

void RegisterStatusErrors(py::module_& m) {
  // The exception classes are Python's (ddcodec/_errors.py): subclassing ValueError, OSError or
  // MemoryError is a one-liner there. They are looked up when raised, so the extension imports
  // nothing at load time.
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const StatusError& e) {
      const py::object errors = py::module_::import("ddcodec._errors");
      const py::object error = errors.attr("error_from_status")(static_cast<int>(e.status().code()),
                                                                e.status().message());
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
    }
  });
  m.def(
      "status_code_name", [](int code) { return StatusCodeName(static_cast<StatusCode>(code)); },
      "The C++ StatusCode name of a code value, e.g. 3 -> 'CORRUPT_DATA'.");
}

}  // namespace ddc::python
