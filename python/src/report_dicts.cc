// SPDX-License-Identifier: Apache-2.0
#include "report_dicts.h"

#include <pybind11/numpy.h>

#include <utility>
#include <vector>

#include "arrays.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

py::array_t<double> Series(const std::vector<double>& values) {
  std::vector<double> copy = values;
  const auto n = static_cast<py::ssize_t>(copy.size());
  return OwningArray(std::move(copy), {n});
}

}  // namespace

py::dict EncodeStatsDict(const EncodeStats& s) {
  py::dict d;
  d["total_bytes"] = s.total_bytes;
  d["total_bpfv"] = s.total_bpfv;
  py::dict sections;
  for (const SectionSize& section : s.sections) {
    py::dict entry;
    entry["bytes"] = section.bytes;
    entry["bpfv"] = section.bpfv;
    sections[StreamSectionName(section.id)] = entry;
  }
  d["sections"] = sections;
  py::dict timings;
  for (const StageTime& t : s.timings) timings[t.name.c_str()] = t.seconds;
  d["timings"] = timings;
  d["basis_size"] = s.basis_size;
  d["anchor_count"] = s.anchor_count;
  d["weight_bits"] = s.weight_bits;
  d["num_components"] = s.num_components;
  d["delta_step"] = s.delta_step;
  d["reference_diagonal"] = s.reference_diagonal;
  d["unreferenced_vertices"] = s.unreferenced_vertices;
  d["pca_kg"] = s.pca_kg;
  d["kg"] = s.kg;
  d["dd_ridge_used"] = s.dd_ridge_used;
  d["polygons_triangulated"] = s.polygons_triangulated;
  return d;
}

py::dict QualityReportDict(const QualityReport& q) {
  py::dict d;
  d["kg"] = q.kg;
  d["sted"] = q.sted;
  d["sted_spatial"] = q.sted_spatial;
  d["sted_temporal"] = q.sted_temporal;
  d["rmse"] = q.rmse;
  d["max_error"] = q.max_error;
  d["bbox_diagonal"] = q.bbox_diagonal;
  d["diameter"] = q.diameter;
  d["diameter_upper_bound"] = q.diameter_upper_bound;
  d["diameter_exact"] = q.diameter_exact;
  d["frame_kg"] = Series(q.frame_kg);
  d["frame_rmse"] = Series(q.frame_rmse);
  d["frame_max_error"] = Series(q.frame_max_error);
  d["frame_sted_spatial"] = Series(q.frame_sted_spatial);
  d["frame_sted_temporal"] = Series(q.frame_sted_temporal);
  return d;
}

py::dict RateControlTrialDict(const RateControlTrial& t) {
  py::dict d;
  d["index"] = t.index;
  d["basis_size"] = t.basis_size;
  d["basis_bits"] = t.basis_bits;
  d["anchor_count"] = t.anchor_count;
  d["delta_step"] = t.delta_step;
  d["delta_bits"] = t.delta_bits;
  d["bpfv"] = t.bpfv;
  d["kg"] = t.kg;
  d["measured"] = t.measured;
  d["sted"] = t.sted;
  d["seconds"] = t.seconds;
  return d;
}

py::dict MeshReportDict(const MeshReport& r) {
  py::dict d;
  d["format"] = MeshFormatName(r.format);
  d["num_vertices"] = r.num_vertices;
  d["num_frames"] = r.num_frames;
  d["num_triangles"] = r.num_triangles;
  d["num_input_faces"] = r.num_input_faces;
  d["num_polygons_split"] = r.num_polygons_split;
  d["num_components"] = r.num_components;
  d["num_unreferenced_vertices"] = r.num_unreferenced_vertices;
  d["num_degenerate_triangles"] = r.num_degenerate_triangles;
  d["num_edges"] = r.num_edges;
  d["num_boundary_edges"] = r.num_boundary_edges;
  d["num_non_manifold_edges"] = r.num_non_manifold_edges;
  d["bytes_read"] = r.bytes_read;
  return d;
}

}  // namespace ddc::python
