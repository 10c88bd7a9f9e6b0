// SPDX-License-Identifier: Apache-2.0
// compare: ddc::CompareAnimations on two position arrays sharing one connectivity, viewed in
// place, with the GIL released.
#include "arrays.h"
#include "bindings.h"
#include "ddcodec/metrics.h"
#include "report_dicts.h"
#include "status_error.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

py::dict CompareArrays(const PositionsArray& original, const PositionsArray& distorted,
                       const FacesArray& faces, const MetricOptions& options) {
  const AnimationView a = ViewOfArrays(original, faces, nullptr, "original");
  const AnimationView b = ViewOfArrays(distorted, faces, nullptr, "distorted");
  Result<QualityReport> compared = [&] {
    py::gil_scoped_release release;
    return CompareAnimations(a, b, options);
  }();
  return QualityReportDict(ValueOrThrow(std::move(compared)));
}

}  // namespace

void RegisterMetrics(py::module_& m) {
  m.def("compare", &CompareArrays, py::arg("original").noconvert(),
        py::arg("distorted").noconvert(), py::arg("faces").noconvert(), py::arg("options"),
        "ddc::CompareAnimations -> QualityReport as a dict");
}

}  // namespace ddc::python
