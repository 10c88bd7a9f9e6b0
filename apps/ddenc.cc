// SPDX-License-Identifier: Apache-2.0
// ddenc: encodes a folder of mesh frames (OBJ/PLY/OFF, one file per frame) into one .ddm
// stream, with fixed parameters (a preset, or options mirroring ddc::EncoderOptions) or by
// rate control to a target rate or distortion (ddc::EncodeToTarget).
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/failure_report.h"
#include "cli/json.h"
#include "cli/progress.h"
#include "cli/run_main.h"
#include "cli/safe_output.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/rate_control.h"

namespace {

constexpr const char* kTool = "ddenc";
using ddc::cli::ExitCode;
using ddc::cli::Phase;

// Presets: fixed parameters, relative to the data (basis size from the PCA floor, step from
// the bounding box), so they mean the same on any animation. Measured on samba in
// apps/README.md.
struct Preset {
  const char* name;
  double target_pca_kg;
  uint32_t basis_bits;
  uint32_t delta_bits;
  uint32_t anchor_divisor;  // anchors = V / divisor
};
constexpr Preset kPresets[] = {
    {"small", 0.4, 12, 7, 12},
    {"balanced", 0.2, 14, 10, 12},
    {"high", 0.08, 16, 12, 12},
};

const Preset* FindPreset(const std::string& name) {
  for (const Preset& p : kPresets) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string TrialText(const ddc::RateControlTrial& t) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer,
                "trial %u: r=%u bb=%u anchors=%u step=2^-%.2f -> %.4f bpfv, KG %.4f", t.index + 1,
                t.basis_size, t.basis_bits, t.anchor_count, t.delta_bits, t.bpfv, t.kg);
  std::string text = buffer;
  if (t.measured) {
    std::snprintf(buffer, sizeof buffer, ", STED %.5f", t.sted);
    text += buffer;
  }
  return text;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "ddenc: encodes an animated mesh (a folder with one OBJ/PLY/OFF file per frame, all with\n"
      "the same connectivity) into one .ddm stream. Fixed parameters come from a preset\n"
      "(default: balanced) and the options below; with --target-bpfv, --target-kg or\n"
      "--target-sted, rate control searches the basis size, basis bits, anchor count and step\n"
      "for the least distortion at that rate (or the least rate at that distortion); options\n"
      "given explicitly are then held fixed."};
  app.footer(
      "Examples:\n"
      "  ddenc frames/ -o anim.ddm                       # preset 'balanced'\n"
      "  ddenc frames/ -o anim.ddm --preset small --laplacian mv-average\n"
      "  ddenc frames/ -o anim.ddm --target-bpfv 1.0     # rate control, prints KG and STED\n"
      "  ddenc frames/ -o anim.ddm --target-kg 0.5 --json\n"
      "  ddenc frames/ -o anim.ddm --basis-size 55 --basis-bits 14 --delta-step 0.002 --force");

  std::string input;
  std::string output;
  bool force = false;
  bool quiet = false;
  bool json = false;
  bool measure = false;
  std::string preset_name = "balanced";
  std::string laplacian_name = "dd";
  ddc::EncoderOptions options;
  bool no_keep_order = false;
  double target_bpfv = 0;
  double target_kg = 0;
  double target_sted = 0;
  ddc::RateControlOptions rc;
  std::string minimize_name = "kg";
  bool best_effort = false;
  uint32_t threads = 0;

  app.add_option("INPUT_DIR", input, "folder of mesh frames")->required();
  app.add_option("-o,--output", output, "output .ddm file")->required();
  app.add_flag("-f,--force", force, "replace an existing output file");
  app.add_flag("-q,--quiet", quiet, "no progress line and no summary (errors only)");
  app.add_flag("--json", json, "print the summary as one JSON object on stdout");
  auto* preset_opt = app.add_option("--preset", preset_name, "small, balanced or high")
                         ->capture_default_str();
  app.add_option("--laplacian", laplacian_name,
                     "dd, dd-asym, mv-average, cotan-average, tutte or kirchhoff")
          ->capture_default_str();
  auto* basis_size_opt = app.add_option(
      "--basis-size", options.basis_size, "number r of principal trajectories (0: from --target-pca-kg)");
  auto* pca_kg_opt = app.add_option("--target-pca-kg", options.target_pca_kg,
                                    "with r = 0: smallest r whose PCA alone reaches this KG (%)");
  auto* basis_bits_opt = app.add_option("--basis-bits", options.basis_bits, "bits per basis value, 8..24");
  auto* delta_bits_opt = app.add_option("--delta-bits", options.delta_bits,
                                        "delta step = first-frame bbox diagonal * 2^-bits, 1..30");
  auto* delta_step_opt = app.add_option("--delta-step", options.delta_step,
                                        "absolute delta step in input units (overrides --delta-bits)");
  auto* anchors_opt = app.add_option("--anchors", options.anchor_count,
                                     "anchor vertices (at least one per component; 0: V/50)");
  app.add_option("--weight-bits", options.weight_bits,
                 "DD: bits per fixed-point weight, 4..20; 0: 8, or 12 where 8 would not decode")
      ->capture_default_str();
  app.add_option("--ridge", options.dd_ridge, "DD: ridge of the weight fit (0: unregularized)")
      ->capture_default_str();
  app.add_option("--average-frame-bits", options.average_frame_bits,
                 "mv-/cotan-average: bits per average-frame coordinate, 4..24")
      ->capture_default_str();
  app.add_flag("--no-keep-order", no_keep_order,
               "let the encoder reorder vertices and faces (smaller; the decoder returns the "
               "coder's order)");
  app.add_option("--threads", threads, "worker threads; 0 = all cores")->capture_default_str();
  app.add_flag("--measure", measure, "also decode and report KG, STED, RMSE (fixed parameters)");

  auto* bpfv_opt = app.add_option("--target-bpfv", target_bpfv, "rate control: bits per frame and vertex");
  auto* kg_opt = app.add_option("--target-kg", target_kg, "rate control: KG error in percent");
  auto* sted_opt = app.add_option("--target-sted", target_sted, "rate control: STED");
  bpfv_opt->excludes(kg_opt)->excludes(sted_opt);
  kg_opt->excludes(sted_opt);
  app.add_option("--tolerance", rc.tolerance,
                 "rate control: relative tolerance of a rate target (a distortion target is "
                 "never exceeded)")
      ->capture_default_str();
  app.add_option("--effort", rc.effort,
                 "rate control: 0 fast (step only), 1 also basis size and anchors, 2 also basis bits")
      ->capture_default_str();
  app.add_option("--minimize", minimize_name, "rate control, rate targets: kg or sted")
      ->capture_default_str();
  app.add_option("--max-trials", rc.max_trials, "rate control: cap on trial encodes")
      ->capture_default_str();
  app.add_flag("--best-effort", best_effort,
               "rate control: write the closest result even when the target is missed");

  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;
  // From here on every failure also reaches stdout as JSON with --json.
  const ddc::cli::FailureReport fail(kTool, json);

  // --- Values that CLI11 cannot check alone.
  const ddc::Result<ddc::LaplacianKind> kind = ddc::ParseLaplacianKind(laplacian_name);
  if (!kind.ok()) return fail(kind.status(), Phase::kUsage);
  options.laplacian = kind.value();
  const Preset* preset = FindPreset(preset_name);
  if (preset == nullptr) {
    return fail(ExitCode::kUsage,
                          "unknown preset '" + preset_name + "' (valid: small, balanced, high)");
  }
  const bool targeted = bpfv_opt->count() + kg_opt->count() + sted_opt->count() > 0;
  if (targeted && (delta_bits_opt->count() || delta_step_opt->count())) {
    return fail(ExitCode::kUsage,
                          "--delta-bits / --delta-step cannot be combined with a target: rate "
                          "control chooses the step");
  }
  if (targeted && preset_opt->count()) {
    return fail(ExitCode::kUsage, "--preset cannot be combined with a target");
  }
  if (!targeted) {
    // The preset fills what was not given explicitly.
    if (!basis_size_opt->count() && !pca_kg_opt->count()) options.target_pca_kg = preset->target_pca_kg;
    if (!basis_bits_opt->count()) options.basis_bits = preset->basis_bits;
    if (!delta_bits_opt->count()) options.delta_bits = preset->delta_bits;
  }
  options.keep_vertex_order = !no_keep_order;
  options.threads = threads;
  if (const ddc::Status s = ddc::ValidateEncoderOptions(options); !s.ok()) {
    return fail(s, Phase::kUsage);
  }
  if (targeted) {
    if (bpfv_opt->count()) {
      rc.target = ddc::RateMeasure::kBpfv;
      rc.value = target_bpfv;
    } else if (kg_opt->count()) {
      rc.target = ddc::RateMeasure::kKg;
      rc.value = target_kg;
    } else {
      rc.target = ddc::RateMeasure::kSted;
      rc.value = target_sted;
    }
    if (minimize_name == "kg") {
      rc.minimize = ddc::RateMeasure::kKg;
    } else if (minimize_name == "sted") {
      rc.minimize = ddc::RateMeasure::kSted;
    } else {
      return fail(ExitCode::kUsage,
                            "unknown --minimize '" + minimize_name + "' (valid: kg, sted)");
    }
    if (!(rc.value > 0) || !std::isfinite(rc.value)) {
      return fail(ExitCode::kUsage, "the target must be a positive number");
    }
    if (rc.effort > 2) return fail(ExitCode::kUsage, "--effort must be 0, 1 or 2");
    if (!(rc.tolerance > 0 && rc.tolerance <= 0.5)) {
      return fail(ExitCode::kUsage, "--tolerance must be in (0, 0.5]");
    }
    if (rc.max_trials < 4) return fail(ExitCode::kUsage, "--max-trials must be >= 4");
    const bool sted = rc.target == ddc::RateMeasure::kSted ||
                      (rc.target == ddc::RateMeasure::kBpfv && rc.minimize == ddc::RateMeasure::kSted);
    if (sted && no_keep_order) {
      return fail(ExitCode::kUsage,
                            "STED (--target-sted, --minimize sted) needs the vertex order: drop "
                            "--no-keep-order");
    }
    rc.search_basis_size = !basis_size_opt->count() && !pca_kg_opt->count();
    rc.search_basis_bits = !basis_bits_opt->count();
    rc.search_anchors = !anchors_opt->count();
    rc.metrics.num_threads = threads;
  } else if (!anchors_opt->count()) {
    options.anchor_count = 0;  // set from V below, once it is known
  }

  if (measure && no_keep_order) {
    return fail(ExitCode::kUsage, "--measure needs the vertex order: drop --no-keep-order");
  }

  // --- Refuse an existing output before doing any work.
  if (const ddc::Status s = ddc::cli::CheckOutputFile(output, force); !s.ok()) {
    return fail(s, Phase::kWriteOutput);
  }

  ddc::cli::Progress progress(quiet || json);
  auto start = std::chrono::steady_clock::now();
  ddc::ReadOptions read_options;
  read_options.threads = threads;
  std::optional<ddc::Result<ddc::AnimationReadResult>> read;
  ddc::cli::RunWithProgress(&progress, "reading", nullptr,
                            [&] { read.emplace(ddc::ReadAnimationFolder(input, read_options)); });
  if (!read->ok()) return fail(read->status(), Phase::kReadInput);
  ddc::AnimatedMesh& animation = read->value().animation;
  // Kept for the report: without --measure the encoder takes the animation over.
  const uint32_t num_frames = animation.num_frames, num_vertices = animation.num_vertices;
  const auto num_triangles = animation.num_triangles();
  const double read_seconds = ddc::cli::SecondsSince(start);
  char text[160];
  std::snprintf(text, sizeof text, "%u frames, %u vertices, %.1f MB in %.2f s", animation.num_frames,
                animation.num_vertices, read->value().report.bytes_read / 1e6, read_seconds);
  progress.Done("reading", text);
  if (!targeted && !anchors_opt->count()) {
    options.anchor_count = std::max<uint32_t>(1, animation.num_vertices / preset->anchor_divisor);
  }

  // --- Encode.
  start = std::chrono::steady_clock::now();
  std::optional<ddc::Result<ddc::EncodedStream>> encoded;
  std::optional<ddc::Result<ddc::RateControlResult>> controlled;
  ddc::cli::SharedText trial_text;
  if (targeted) {
    // The progress line shows the latest trial and the best one that meets the target.
    std::string best;
    double best_score = 0;
    rc.on_trial = [&](const ddc::RateControlTrial& t) {
      const bool uses_sted = rc.target == ddc::RateMeasure::kSted ||
                             (rc.target == ddc::RateMeasure::kBpfv && rc.minimize == ddc::RateMeasure::kSted);
      if (t.measured || !uses_sted) {
        const double d = rc.minimize == ddc::RateMeasure::kSted ? t.sted : t.kg;
        bool meets = false;
        double score = 0;
        if (rc.target == ddc::RateMeasure::kBpfv) {
          meets = std::abs(t.bpfv / rc.value - 1) <= rc.tolerance;
          score = d;
        } else {
          meets = (rc.target == ddc::RateMeasure::kKg ? t.kg : t.sted) <= rc.value;
          score = t.bpfv;
        }
        if (meets && (best.empty() || score < best_score)) {
          best_score = score;
          char b[96];
          std::snprintf(b, sizeof b, " | best %.4f bpfv, KG %.4f", t.bpfv, t.kg);
          best = b;
        }
      }
      trial_text.Set(TrialText(t) + best);
    };
    ddc::cli::RunWithProgress(&progress, "encoding", &trial_text,
                              [&] { controlled.emplace(ddc::EncodeToTarget(animation, options, rc)); });
    if (!controlled->ok()) return fail(controlled->status(), Phase::kProcess);
  } else {
    ddc::cli::RunWithProgress(&progress, "encoding", nullptr,
                              [&] {
                                // --measure compares against the animation afterwards; otherwise
                                // the encoder may release it halfway (a lower peak).
                                encoded.emplace(measure ? ddc::Encode(animation, options)
                                                        : ddc::Encode(std::move(animation), options));
                              });
    if (!encoded->ok()) return fail(encoded->status(), Phase::kProcess);
  }
  const double encode_seconds = ddc::cli::SecondsSince(start);
  const ddc::EncodedStream& stream = targeted ? controlled->value().stream : encoded->value();
  const ddc::EncodeStats& stats = stream.stats;
  const ddc::EncoderOptions& used = targeted ? controlled->value().options : options;
  std::snprintf(text, sizeof text, "%.4f bpfv in %.2f s", stats.total_bpfv, encode_seconds);
  progress.Done("encoding", targeted ? text + std::string(", ") +
                                           std::to_string(controlled->value().trials.size()) + " trials"
                                     : text);

  // --- Quality: rate control measured it; fixed parameters only with --measure.
  bool have_quality = false;
  ddc::QualityReport quality;
  if (targeted) {
    have_quality = controlled->value().quality_measured;
    quality = controlled->value().quality;
  } else if (measure) {
    const auto decoded = ddc::Decode(stream.bytes.data(), stream.bytes.size());
    if (!decoded.ok()) return fail(decoded.status(), Phase::kProcess);
    ddc::MetricOptions metric_options;
    metric_options.num_threads = threads;
    const auto compared = ddc::CompareAnimations(animation, decoded.value(), metric_options);
    if (!compared.ok()) return fail(compared.status(), Phase::kProcess);
    quality = compared.value();
    have_quality = true;
  }

  const bool met = !targeted || controlled->value().target_met;
  if (!met && !best_effort) {
    std::snprintf(text, sizeof text,
                  "rate control missed --target-%s %g: closest reached %.4f bpfv%s (nothing written; "
                  "--best-effort writes it anyway)",
                  ddc::RateMeasureName(rc.target), rc.value, stats.total_bpfv,
                  have_quality ? (", KG " + std::to_string(quality.kg) + ", STED " +
                                  std::to_string(quality.sted)).c_str()
                               : "");
    return fail(ExitCode::kTargetMissed, text);
  }

  // --- Write.
  start = std::chrono::steady_clock::now();
  if (const ddc::Status s = ddc::cli::WriteFileAtomically(output, stream.bytes, force); !s.ok()) {
    return fail(s, Phase::kWriteOutput);
  }
  const double write_seconds = ddc::cli::SecondsSince(start);
  progress.Done("writing", output);

  if (json) {
    ddc::cli::Json j;
    j.BeginObject();
    j.String("input", input).String("output", output);
    j.Integer("frames", num_frames).Integer("vertices", num_vertices);
    j.Integer("triangles", num_triangles);
    j.Integer("bytes", stats.total_bytes).Number("bpfv", stats.total_bpfv);
    j.BeginObject("options");
    j.String("laplacian", ddc::LaplacianKindName(used.laplacian));
    j.Integer("basis_size", stats.basis_size).Integer("basis_bits", used.basis_bits);
    j.Number("delta_step", stats.delta_step).Integer("anchors", stats.anchor_count);
    j.Integer("weight_bits", stats.weight_bits).Number("ridge", used.dd_ridge);
    j.Number("ridge_used", stats.dd_ridge_used);
    j.Integer("average_frame_bits", used.average_frame_bits);
    j.Bool("keep_vertex_order", used.keep_vertex_order);
    j.EndObject();
    j.Number("pca_kg", stats.pca_kg).Number("decoder_kg", stats.kg);
    j.Number("reference_diagonal", stats.reference_diagonal);
    j.Integer("unreferenced_vertices", stats.unreferenced_vertices);
    j.Integer("components", stats.num_components);
    j.BeginObject("sections");
    for (const ddc::SectionSize& s : stats.sections) {
      j.BeginObject(s.name.c_str()).Integer("bytes", s.bytes).Number("bpfv", s.bpfv).EndObject();
    }
    j.EndObject();
    j.BeginObject("timings");
    j.Number("read", read_seconds).Number("encode", encode_seconds).Number("write", write_seconds);
    for (const ddc::StageTime& t : stats.timings) j.Number(("encode." + t.name).c_str(), t.seconds);
    j.EndObject();
    if (have_quality) {
      j.BeginObject("quality");
      j.Number("kg", quality.kg).Number("sted", quality.sted);
      j.Number("sted_spatial", quality.sted_spatial).Number("sted_temporal", quality.sted_temporal);
      j.Number("rmse", quality.rmse).Number("max_error", quality.max_error);
      j.EndObject();
    }
    if (targeted) {
      const ddc::RateControlResult& r = controlled->value();
      j.BeginObject("rate_control");
      j.String("target", ddc::RateMeasureName(rc.target)).Number("value", rc.value);
      j.Number("tolerance", rc.tolerance).Bool("met", r.target_met);
      j.Integer("effort", rc.effort).Number("seconds", r.seconds);
      j.BeginArray("trials");
      for (const ddc::RateControlTrial& t : r.trials) {
        j.BeginObject().Integer("basis_size", t.basis_size).Integer("basis_bits", t.basis_bits);
        j.Integer("anchors", t.anchor_count).Number("delta_step", t.delta_step);
        j.Number("delta_bits", t.delta_bits).Number("bpfv", t.bpfv);
        if (t.measured) j.Number("kg", t.kg).Number("sted", t.sted);
        j.Number("seconds", t.seconds).EndObject();
      }
      j.EndArray().EndObject();
    }
    j.EndObject();
    std::printf("%s\n", j.str().c_str());
  } else if (!quiet) {
    std::printf("%s: %s -> %s: %u frames x %u vertices, %zu triangles\n", kTool, input.c_str(),
                output.c_str(), num_frames, num_vertices, num_triangles);
    std::printf("  %s, r=%u, basis bits %u, step %.6g, %u anchors, PCA KG %.4f %%\n",
                ddc::LaplacianKindName(used.laplacian), stats.basis_size, used.basis_bits,
                stats.delta_step, stats.anchor_count, stats.pca_kg);
    std::printf("  relative steps in frame 0's bbox diagonal %.6g", stats.reference_diagonal);
    if (stats.unreferenced_vertices > 0) {
      std::printf(" (%u unreferenced vertices left out of the box, still coded)", stats.unreferenced_vertices);
    }
    std::printf("\n");
    for (const ddc::SectionSize& s : stats.sections) {
      std::printf("  %-14s %10" PRIu64 " B %8.4f bpfv\n", s.name.c_str(), s.bytes, s.bpfv);
    }
    std::printf("  %-14s %10" PRIu64 " B %8.4f bpfv\n", "total", stats.total_bytes, stats.total_bpfv);
    if (targeted) {
      const ddc::RateControlResult& r = controlled->value();
      std::printf("  target %s %g%s: reached %.4f bpfv after %zu trials in %.1f s\n",
                  ddc::RateMeasureName(rc.target), rc.value, r.target_met ? " met" : " MISSED",
                  stats.total_bpfv, r.trials.size(), r.seconds);
    }
    if (have_quality) {
      std::printf("  KG %.4f %%  STED %.5f (spatial %.5f, temporal %.4f)  RMSE %.3g  max %.3g "
                  "(of the bbox diagonal)\n",
                  quality.kg, quality.sted, quality.sted_spatial, quality.sted_temporal, quality.rmse,
                  quality.max_error);
    } else {
      std::printf("  KG %.4f %% (the encoder's own measure)%s\n", stats.kg,
                  no_keep_order ? "; STED not measured: the vertex order was not kept" : "");
    }
    std::printf("  read %.2f s, encode %.2f s, write %.3f s\n", read_seconds, encode_seconds,
                write_seconds);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
