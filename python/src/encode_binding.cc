// SPDX-License-Identifier: Apache-2.0
// encode: ddc::Encode, or ddc::EncodeToTarget when rate control options are given, on numpy
// arrays viewed in place, with the GIL released for the whole encode.
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arrays.h"
#include "attributes_dict.h"
#include "bindings.h"
#include "ddcodec/encoder.h"
#include "ddcodec/rate_control.h"
#include "report_dicts.h"
#include "status_error.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

py::bytes BytesOf(const std::vector<uint8_t>& bytes) {
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

py::tuple EncodeArrays(const PositionsArray& positions, const FacesArray& faces,
                       const std::vector<std::string>& frame_names,
                       const std::vector<double>& frame_times, const py::object& attributes_dict,
                       const EncoderOptions& options,
                       const std::optional<RateControlOptions>& rate_control) {
  AnimationView view = ViewOfArrays(positions, faces, frame_names.empty() ? nullptr : &frame_names);
  view.frame_times = &frame_times;
  const MeshAttributes attributes = AttributesOf(attributes_dict);
  view.attributes = &attributes;  // ValidateAnimation (in Encode) checks them against the mesh
  if (!rate_control) {
    Result<EncodedStream> encoded = [&] {
      py::gil_scoped_release release;
      return Encode(view, options);
    }();
    EncodedStream stream = ValueOrThrow(std::move(encoded));
    return py::make_tuple(BytesOf(stream.bytes), EncodeStatsDict(stream.stats));
  }
  Result<RateControlResult> controlled = [&] {
    py::gil_scoped_release release;
    return EncodeToTarget(view, options, *rate_control);
  }();
  const RateControlResult result = ValueOrThrow(std::move(controlled));
  py::dict stats = EncodeStatsDict(result.stream.stats);
  py::dict search;
  search["target_met"] = result.target_met;
  search["options"] = result.options;
  search["quality_measured"] = result.quality_measured;
  if (result.quality_measured) search["quality"] = QualityReportDict(result.quality);
  py::list trials;
  for (const RateControlTrial& t : result.trials) trials.append(RateControlTrialDict(t));
  search["trials"] = trials;
  search["seconds"] = result.seconds;
  stats["rate_control"] = search;
  return py::make_tuple(BytesOf(result.stream.bytes), stats);
}

}  // namespace

void RegisterEncode(py::module_& m) {
  // noconvert: an array of another dtype or layout is refused, never silently copied.
  m.def("encode", &EncodeArrays, py::arg("positions").noconvert(), py::arg("faces").noconvert(),
        py::arg("frame_names"), py::arg("frame_times"), py::arg("attributes"), py::arg("options"),
        py::arg("rate_control"),
        "encode(positions float32 (F, V, 3) C-contiguous, faces uint32 (T, 3) C-contiguous, "
        "frame_names, frame_times (seconds, or empty), attributes dict or None, EncoderOptions, "
        "RateControlOptions or None) -> (bytes, stats dict)");
}

}  // namespace ddc::python
