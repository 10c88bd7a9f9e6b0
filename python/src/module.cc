// SPDX-License-Identifier: Apache-2.0
// ddcodec._ddcodec: the extension under the Python package ddcodec (python/ddcodec/).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "ddcodec/version.h"

PYBIND11_MODULE(_ddcodec, m) {
  m.doc() =
      "The compiled core of the ddcodec package. Use the package (import ddcodec): it checks "
      "arguments and documents every function.";
  m.attr("__version__") = ddc::kVersionString;
  ddc::python::RegisterStatusErrors(m);
  ddc::python::RegisterOptions(m);
  ddc::python::RegisterEncode(m);
  ddc::python::RegisterDecode(m);
  ddc::python::RegisterAnimation(m);
  ddc::python::RegisterMetrics(m);
}
