// SPDX-License-Identifier: Apache-2.0
// The option structs of the public API as Python classes with the C++ field names (the
// package's keyword arguments), the presets, and the names of the Laplacians.
#include <pybind11/stl.h>

#include <set>
#include <string>

#include "bindings.h"
#include "ddcodec/decoder.h"
#include "ddcodec/laplacian_kind.h"
#include "ddcodec/metrics.h"
#include "ddcodec/options.h"
#include "ddcodec/order_mode.h"
#include "ddcodec/presets.h"
#include "ddcodec/rate_control.h"
#include "status_error.h"
#include "struct_binding.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

void BindEncoderOptions(py::module_& m) {
  StructBinding<EncoderOptions>(m, "EncoderOptions", "ddc::EncoderOptions (ddcodec/options.h).")
      .Property(
          "laplacian",
          [](const EncoderOptions& o) { return std::string(LaplacianKindName(o.laplacian)); },
          [](EncoderOptions& o, const std::string& name) {
            o.laplacian = ValueOrThrow(ParseLaplacianKind(name, IsStreamLaplacian));
          },
          "the Laplacian by name: dd, dd-asym, mv-average, cotan-average, tutte, kirchhoff")
      .Field("basis_size", &EncoderOptions::basis_size, "r; 0: from target_pca_kg")
      .Field("target_pca_kg", &EncoderOptions::target_pca_kg, "KG (%) of the PCA alone, r = 0")
      .Field("basis_bits", &EncoderOptions::basis_bits, "bits per basis value, 8..24")
      .Field("delta_step", &EncoderOptions::delta_step, "absolute delta step; 0: delta_bits")
      .Field("delta_bits", &EncoderOptions::delta_bits, "step = bbox diagonal * 2^-delta_bits")
      .Field("anchor_count", &EncoderOptions::anchor_count, "anchor vertices; 0: automatic")
      .Field("weight_bits", &EncoderOptions::weight_bits, "DD: bits per weight; 0: automatic")
      .Field("dd_ridge", &EncoderOptions::dd_ridge, "DD: ridge of the weight fit")
      .Field("average_frame_bits", &EncoderOptions::average_frame_bits,
             "average-frame kinds: bits per coordinate")
      .Property(
          "keep_order",
          [](const EncoderOptions& o) { return std::string(OrderModeName(o.keep_order)); },
          [](EncoderOptions& o, const std::string& name) {
            o.keep_order = ValueOrThrow(ParseOrderMode(name));
          },
          "the input order the decoder gives back: all, vertices (faces in the coder's order) "
          "or none")
      .Field("texcoord_bits", &EncoderOptions::texcoord_bits,
             "bits per texture coordinate, 1..24; 0: exact float32")
      .Field("color_bits", &EncoderOptions::color_bits, "bits per colour channel, 1..16")
      .Field("threads", &EncoderOptions::threads, "worker threads; 0: all cores")
      .Finish();
  m.def(
      "validate_encoder_options",
      [](const EncoderOptions& options) { ThrowIfError(ValidateEncoderOptions(options)); },
      "Raises InvalidInput naming the first field out of range.");
}

void BindMetricOptions(py::module_& m) {
  StructBinding<StedOptions>(m, "StedOptions", "ddc::StedOptions (ddcodec/metrics.h).")
      .Field("spatial_width", &StedOptions::spatial_width, "topological neighbourhood width")
      .Field("temporal_window", &StedOptions::temporal_window, "temporal half-width h")
      .Field("dt", &StedOptions::dt, "time component of a temporal edge, in diameters")
      .Field("c", &StedOptions::c, "weight of the temporal part")
      .Field("diameter", &StedOptions::diameter, "D in input units; 0: computed")
      .Field("exact_diameter_max_vertices", &StedOptions::exact_diameter_max_vertices,
             "exact diameter up to this many vertices")
      .Field("diameter_tolerance", &StedOptions::diameter_tolerance, "of the estimated D")
      .Finish();
  StructBinding<MetricOptions>(m, "MetricOptions", "ddc::MetricOptions (ddcodec/metrics.h).")
      .Field("sted", &MetricOptions::sted, "StedOptions")
      .Field("threads", &MetricOptions::threads, "worker threads; 0: all cores")
      .Finish();
}

void BindRateControlOptions(py::module_& m) {
  StructBinding<RateControlOptions>(m, "RateControlOptions",
                                    "ddc::RateControlOptions (ddcodec/rate_control.h), without "
                                    "the progress callback.")
      .Property(
          "target", [](const RateControlOptions& o) { return RateMeasureName(o.target); },
          [](RateControlOptions& o, const std::string& name) {
            o.target = ValueOrThrow(ParseRateMeasure(name));
          },
          "what the target measures: bpfv, kg or sted")
      .Field("value", &RateControlOptions::value, "the target's value")
      .Field("tolerance", &RateControlOptions::tolerance, "relative tolerance, (0, 0.5]")
      .Property(
          "minimize", [](const RateControlOptions& o) { return RateMeasureName(o.minimize); },
          [](RateControlOptions& o, const std::string& name) {
            o.minimize = ValueOrThrow(ParseRateMeasure(name));
          },
          "rate targets: the distortion minimized, kg or sted")
      .Field("effort", &RateControlOptions::effort, "0, 1 or 2")
      .Field("search_basis_size", &RateControlOptions::search_basis_size, "search r")
      .Field("search_basis_bits", &RateControlOptions::search_basis_bits, "search basis bits")
      .Field("search_anchors", &RateControlOptions::search_anchors, "search the anchor count")
      .Field("max_trials", &RateControlOptions::max_trials, "cap on trial encodes, >= 4")
      .Field("metrics", &RateControlOptions::metrics, "MetricOptions of the measurements")
      .Finish();
  m.def(
      "validate_rate_control_options",
      [](const RateControlOptions& rc, const EncoderOptions& base) {
        ThrowIfError(ValidateRateControlOptions(rc, base));
      },
      "Raises InvalidInput when rate control cannot run with these options.");
}

void BindDecoderLimits(py::module_& m) {
  StructBinding<DecoderLimits>(m, "DecoderLimits", "ddc::DecoderLimits (ddcodec/decoder.h).")
      .Field("max_vertices", &DecoderLimits::max_vertices, "")
      .Field("max_triangles", &DecoderLimits::max_triangles, "")
      .Field("max_frames", &DecoderLimits::max_frames, "")
      .Field("max_basis_size", &DecoderLimits::max_basis_size, "")
      .Field("max_output_bytes", &DecoderLimits::max_output_bytes, "bytes of decoded positions")
      .Finish();
}

void BindPresets(py::module_& m) {
  m.def(
      "presets",
      [] {
        py::list out;
        for (const EncoderPreset& p : EncoderPresets()) {
          py::dict d;
          d["name"] = p.name;
          d["target_pca_kg"] = p.target_pca_kg;
          d["basis_bits"] = p.basis_bits;
          d["delta_bits"] = p.delta_bits;
          d["anchor_divisor"] = p.anchor_divisor;
          out.append(d);
        }
        return out;
      },
      "Every preset, smallest stream first, as dicts of the fields it sets.");
  m.attr("default_preset") = kDefaultEncoderPreset;
  m.def(
      "apply_preset",
      [](const std::string& name, const std::set<std::string>& given, uint32_t num_vertices,
         EncoderOptions options) {
        const EncoderPreset preset = ValueOrThrow(FindEncoderPreset(name));
        PresetFieldsGiven fields;
        fields.basis_size = given.count("basis_size") > 0;
        fields.target_pca_kg = given.count("target_pca_kg") > 0;
        fields.basis_bits = given.count("basis_bits") > 0;
        fields.delta_bits = given.count("delta_bits") > 0;
        fields.anchor_count = given.count("anchor_count") > 0;
        return ApplyEncoderPreset(preset, fields, num_vertices, options);
      },
      py::arg("name"), py::arg("given"), py::arg("num_vertices"), py::arg("options"),
      "ddc::ApplyEncoderPreset: `options` with the preset's value in each field not named in "
      "`given`.");
  m.def(
      "laplacian_names",
      [] {
        py::list out;
        for (const LaplacianKind kind : kAllLaplacianKinds) {
          if (IsStreamLaplacian(kind)) out.append(LaplacianKindName(kind));
        }
        return out;
      },
      "The Laplacians a stream can use, by name.");
}

}  // namespace

void RegisterOptions(py::module_& m) {
  BindEncoderOptions(m);
  BindMetricOptions(m);
  BindRateControlOptions(m);
  BindDecoderLimits(m);
  BindPresets(m);
}

}  // namespace ddc::python
