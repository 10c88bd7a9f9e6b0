// SPDX-License-Identifier: Apache-2.0
// The library's report structs as Python dicts (keys = the C++ field names; per-frame series
// as float64 arrays), for results users print, log or put in a DataFrame.
#ifndef DDC_PYTHON_SRC_REPORT_DICTS_H_
#define DDC_PYTHON_SRC_REPORT_DICTS_H_

#include <pybind11/pybind11.h>

#include "ddcodec/animation_io.h"
#include "ddcodec/metrics.h"
#include "ddcodec/options.h"
#include "ddcodec/rate_control.h"

namespace ddc::python {

pybind11::dict EncodeStatsDict(const EncodeStats& stats);
pybind11::dict QualityReportDict(const QualityReport& report);
pybind11::dict RateControlTrialDict(const RateControlTrial& trial);
pybind11::dict MeshReportDict(const MeshReport& report);

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_REPORT_DICTS_H_
