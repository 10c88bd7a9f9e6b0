// SPDX-License-Identifier: Apache-2.0
// The parts of the extension module ddcodec._ddcodec, one Register function per file. The
// module is a client of the public API (include/ddcodec/) only; argument niceties (Python
// ranges, dtype conversions, keyword defaults, docstrings users read) live in the pure-Python
// package python/ddcodec/.
#ifndef DDC_PYTHON_SRC_BINDINGS_H_
#define DDC_PYTHON_SRC_BINDINGS_H_

#include <pybind11/pybind11.h>

namespace ddc::python {

void RegisterStatusErrors(pybind11::module_& m);  // status_error.cc
void RegisterOptions(pybind11::module_& m);       // options_binding.cc
void RegisterEncode(pybind11::module_& m);        // encode_binding.cc
void RegisterDecode(pybind11::module_& m);        // decode_binding.cc
void RegisterAnimation(pybind11::module_& m);     // animation_binding.cc
void RegisterMetrics(pybind11::module_& m);       // metrics_binding.cc

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_BINDINGS_H_
