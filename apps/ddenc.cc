// SPDX-License-Identifier: Apache-2.0
// ddenc: encodes a folder of mesh frames (OBJ/PLY/OFF, one file per frame), or a point cache
// (PC2/MDD) with its base mesh, into one .ddm stream (a file, or stdout for "-"), with fixed
// parameters (a preset, or options mirroring ddc::EncoderOptions) or by rate control to a target
// rate or distortion (ddc::EncodeToTarget). Main is parse (ReadCommandLine, CheckRequest) -> read
// -> encode (EncodeFixed or EncodeTargeted) -> write -> report (PrintJson or PrintText).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/failure_report.h"
#include "cli/files.h"
#include "cli/json.h"
#include "cli/progress.h"
#include "cli/run_main.h"
#include "cli/safe_output.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/presets.h"
#include "ddcodec/rate_control.h"

namespace {

constexpr const char* kTool = "ddenc";
using ddc::cli::ExitCode;
using ddc::cli::Phase;

// The flags every stage reads as given.
struct Flags {
  std::string input;
  std::string mesh;              // --mesh: the base mesh of a point-cache input
  ddc::GltfReadOptions gltf;     // --animation, --fps: a glTF or Assimp input
  bool animation_given = false;  // --animation
  bool fps_given = false;        // --fps
  std::string input_format;      // --input-format: the reader, whatever the extension says
  std::string output;
  bool force = false;
  bool quiet = false;
  bool json = false;
  bool measure = false;
  bool best_effort = false;
};

// The command line as given, before the checks CLI11 cannot make alone.
struct CommandLine {
  Flags flags;
  std::string preset_name = ddc::kDefaultEncoderPreset;
  std::string laplacian_name = "dd";
  ddc::EncoderOptions options;
  std::string keep_order_name = "vertices";
  bool keep_order_given = false;
  bool no_keep_order = false;  // the older spelling of --keep-order none
  double target_bpfv = 0;
  double target_kg = 0;
  double target_sted = 0;
  ddc::RateControlOptions rc;
  std::string minimize_name = "kg";
  uint32_t threads = 0;
  // Which options were given: a preset fills the others, rate control searches them.
  bool preset_given = false;
  bool basis_size_given = false;
  bool pca_kg_given = false;
  bool basis_bits_given = false;
  bool delta_bits_given = false;
  bool delta_step_given = false;
  bool anchors_given = false;
  bool bpfv_given = false;
  bool kg_given = false;
  bool sted_given = false;
};

// What to do, checked.
struct Request {
  Flags flags;
  bool point_cache = false;       // the input is a .pc2 / .mdd file read against flags.mesh
  bool gltf = false;              // the input is a .glb / .gltf animation
  bool assimp = false;            // the input is read with Assimp (FBX, Collada, ...)
  bool stream_to_stdout = false;  // -o -
  ddc::EncoderOptions options;    // the base options of rate control when targeted
  bool targeted = false;
  ddc::RateControlOptions rc;  // targeted only
  // Fixed parameters: the preset and the fields given explicitly. ReadInput applies it again
  // once V, hence the preset's anchor count, is known.
  std::optional<ddc::EncoderPreset> preset;
  ddc::PresetFieldsGiven given;
};

// The animation read, and what the report needs of it after the encoder took it over.
struct Input {
  ddc::AnimatedMesh animation;
  uint32_t num_frames = 0;
  uint32_t num_vertices = 0;
  size_t num_triangles = 0;
  double seconds = 0;
};

// A stream ready to write, and how it was found.
struct Encoding {
  ddc::EncodedStream stream;
  ddc::EncoderOptions options;  // the options that reproduce `stream`
  // Rate control only: the search (its stream moved to `stream`).
  std::optional<ddc::RateControlResult> search;
  bool have_quality = false;  // rate control measured it; fixed parameters only with --measure
  ddc::QualityReport quality;
  double seconds = 0;  // encode (the whole search when targeted)
  bool target_met() const { return !search || search->target_met; }
};

// What INPUT's help says Assimp adds.
std::string AssimpFormatsHelp() {
  if (!ddc::HasAssimpSupport()) return "this build has no Assimp";
  return ".fbx, .dae, .x, .ms3d, .smd, .3ds, .b3d, .bvh, .md5mesh and other formats it imports";
}

// Returns -1 when the tool should go on, otherwise the exit code to return now.
int ReadCommandLine(int argc, char** argv, CommandLine* line) {
  CLI::App app{
      "ddenc: encodes an animated mesh (a folder with one OBJ/PLY/OFF file per frame, all with\n"
      "the same connectivity; a .pc2 / .mdd point cache with --mesh giving the connectivity; a\n"
      "glTF animation; or an FBX, Collada, ... scene read through Assimp) into one .ddm stream\n"
      "(-o - writes it to stdout; the summary then goes to stderr). Frame times (glTF and\n"
      "Assimp sample times, MDD times, or --fps) are stored with it. Fixed parameters come from\n"
      "a preset (default: balanced) and the options below; with --target-bpfv, --target-kg or\n"
      "--target-sted, rate control searches the basis size, basis bits, anchor count and step\n"
      "for the least distortion at that rate (or the least rate at that distortion); options\n"
      "given explicitly are then held fixed."};
  app.footer(
      "Examples:\n"
      "  ddenc frames/ -o anim.ddm                       # preset 'balanced'\n"
      "  ddenc frames/ -o anim.ddm --preset small --laplacian mv-average\n"
      "  ddenc frames/ -o anim.ddm --target-bpfv 1.0     # rate control, prints KG and STED\n"
      "  ddenc frames/ -o anim.ddm --target-kg 0.5 --json\n"
      "  ddenc frames/ -o anim.ddm --basis-size 55 --basis-bits 14 --delta-step 0.002 --force\n"
      "  ddenc cache.pc2 --mesh base.obj -o anim.ddm     # point cache (also .mdd)\n"
      "  ddenc anim.glb --animation walk -o anim.ddm     # glTF 2.0 (also .gltf)\n"
      "  ddenc anim.fbx --fps 30 -o anim.ddm             # FBX, Collada, ... through Assimp\n"
      "  ddenc anim.glb --input-format assimp -o a.ddm   # the glTF read by Assimp instead\n"
      "  ddenc frames/ -o - | dddec - -o decoded/        # through a pipe");

  ddc::EncoderOptions& options = line->options;
  ddc::RateControlOptions& rc = line->rc;
  app.add_option("INPUT", line->flags.input,
                 "folder of mesh frames, a .pc2 / .mdd point cache (with --mesh), a .glb / "
                 ".gltf animation, or an animated scene Assimp reads (" +
                     AssimpFormatsHelp() + ")")
      ->required();
  app.add_option("--mesh", line->flags.mesh,
                 "base mesh (OBJ/PLY/OFF) giving a point cache's connectivity");
  auto* animation_opt =
      app.add_option("--animation", line->flags.gltf.animation,
                     "glTF or Assimp input: the animation to read, by name or index (default: "
                     "the first)");
  auto* fps_opt =
      app.add_option("--fps", line->flags.gltf.fps,
                     "glTF or Assimp input: sample at N frames per second (default: at the "
                     "keyframe times, or 30 when they exceed 10000); other inputs: frame f is "
                     "shown at f / N seconds (stored in the stream; replaces an MDD's times)")
          ->check(CLI::NonNegativeNumber);
  app.add_option("--input-format", line->flags.input_format,
                 "read INPUT as this, whatever its extension: folder, gltf, pc2, mdd (with "
                 "--mesh) or assimp (e.g. a .glb read through Assimp to compare)");
  app.callback([line, animation_opt, fps_opt] {
    line->flags.animation_given = animation_opt->count() > 0;
    line->flags.fps_given = fps_opt->count() > 0;
  });
  app.add_option("-o,--output", line->flags.output, "output .ddm file, or - for stdout")
      ->required();
  app.add_flag("-f,--force", line->flags.force, "replace an existing output file");
  app.add_flag("-q,--quiet", line->flags.quiet, "no progress line and no summary (errors only)");
  app.add_flag("--json", line->flags.json,
               "print the summary as one JSON object on stdout (not with -o -)");
  auto* preset_opt = app.add_option("--preset", line->preset_name, "small, balanced or high")
                         ->capture_default_str();
  app.add_option("--laplacian", line->laplacian_name,
                 ddc::LaplacianKindNames(ddc::IsStreamLaplacian) +
                     " (also dd-symmetric, dd-asymmetric: older names of dd, dd-asym)")
      ->capture_default_str();
  auto* basis_size_opt =
      app.add_option("--basis-size", options.basis_size,
                     "number r of principal trajectories (0: from --target-pca-kg)");
  auto* pca_kg_opt = app.add_option("--target-pca-kg", options.target_pca_kg,
                                    "with r = 0: smallest r whose PCA alone reaches this KG (%)");
  auto* basis_bits_opt =
      app.add_option("--basis-bits", options.basis_bits, "bits per basis value, 8..24");
  auto* delta_bits_opt = app.add_option("--delta-bits", options.delta_bits,
                                        "delta step = first-frame bbox diagonal * 2^-bits, 1..30");
  auto* delta_step_opt =
      app.add_option("--delta-step", options.delta_step,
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
  app.add_option("--uv-bits", options.texcoord_bits,
                 "bits per texture coordinate, 1..24 (quantized over their range), or 0 to keep "
                 "them exactly")
      ->capture_default_str();
  app.add_option("--color-bits", options.color_bits, "bits per vertex colour channel, 1..16")
      ->capture_default_str();
  auto* keep_order_opt =
      app.add_option("--keep-order", line->keep_order_name,
                     "the input order the decoder gives back: all (vertices and faces), "
                     "vertices (faces in the coder's order; smaller) or none (smallest; "
                     "vertices and faces in the coder's order)")
          ->capture_default_str();
  app.add_flag("--no-keep-order", line->no_keep_order, "same as --keep-order none");
  app.add_option("--threads", line->threads, "worker threads; 0 = all cores")
      ->capture_default_str();
  app.add_flag("--measure", line->flags.measure,
               "also decode and report KG, STED, RMSE (fixed parameters)");

  auto* bpfv_opt =
      app.add_option("--target-bpfv", line->target_bpfv, "rate control: bits per frame and vertex");
  auto* kg_opt =
      app.add_option("--target-kg", line->target_kg, "rate control: KG error in percent");
  auto* sted_opt = app.add_option("--target-sted", line->target_sted, "rate control: STED");
  bpfv_opt->excludes(kg_opt)->excludes(sted_opt);
  kg_opt->excludes(sted_opt);
  app.add_option("--tolerance", rc.tolerance,
                 "rate control: relative tolerance of a rate target (a distortion target is "
                 "never exceeded)")
      ->capture_default_str();
  app.add_option(
         "--effort", rc.effort,
         "rate control: 0 fast (step only), 1 also basis size and anchors, 2 also basis bits")
      ->capture_default_str();
  app.add_option("--minimize", line->minimize_name, "rate control, rate targets: kg or sted")
      ->capture_default_str();
  app.add_option("--max-trials", rc.max_trials, "rate control: cap on trial encodes")
      ->capture_default_str();
  app.add_flag("--best-effort", line->flags.best_effort,
               "rate control: write the closest result even when the target is missed");

  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) {
    return code;
  }
  line->preset_given = preset_opt->count() > 0;
  line->basis_size_given = basis_size_opt->count() > 0;
  line->pca_kg_given = pca_kg_opt->count() > 0;
  line->basis_bits_given = basis_bits_opt->count() > 0;
  line->delta_bits_given = delta_bits_opt->count() > 0;
  line->delta_step_given = delta_step_opt->count() > 0;
  line->anchors_given = anchors_opt->count() > 0;
  line->keep_order_given = keep_order_opt->count() > 0;
  line->bpfv_given = bpfv_opt->count() > 0;
  line->kg_given = kg_opt->count() > 0;
  line->sted_given = sted_opt->count() > 0;
  return -1;
}

// A rate-control problem in ddenc's terms (its option names); empty for those no command line
// can cause.
std::string RateControlUsageError(ddc::RateControlProblem problem,
                                  const std::string& minimize_name) {
  switch (problem) {
    case ddc::RateControlProblem::kBadMinimize:
      return "unknown --minimize '" + minimize_name + "' (valid: kg, sted)";
    case ddc::RateControlProblem::kBadValue:
      return "the target must be a positive number";
    case ddc::RateControlProblem::kBadEffort:
      return "--effort must be 0, 1 or 2";
    case ddc::RateControlProblem::kBadTolerance:
      return "--tolerance must be in (0, 0.5]";
    case ddc::RateControlProblem::kTooFewTrials:
      return "--max-trials must be >= 4";
    case ddc::RateControlProblem::kStedWithoutVertexOrder:
      return "STED (--target-sted, --minimize sted) needs the vertex order: use --keep-order "
             "vertices or all, not none";
    case ddc::RateControlProblem::kNone:
    case ddc::RateControlProblem::kUnknownTarget:
      break;
  }
  return "";
}

// The rate-control part of CheckRequest: the target and --minimize, the library's check of
// them named in ddenc's options, and what the search may choose.
int CheckRateControl(const CommandLine& line, const ddc::EncoderOptions& options,
                     const ddc::cli::FailureReport& fail, ddc::RateControlOptions* rc) {
  if (line.bpfv_given) {
    rc->target = ddc::RateMeasure::kBpfv;
    rc->value = line.target_bpfv;
  } else if (line.kg_given) {
    rc->target = ddc::RateMeasure::kKg;
    rc->value = line.target_kg;
  } else {
    rc->target = ddc::RateMeasure::kSted;
    rc->value = line.target_sted;
  }
  const ddc::Result<ddc::RateMeasure> minimize = ddc::ParseRateMeasure(line.minimize_name);
  if (!minimize.ok()) {
    return fail(ExitCode::kUsage,
                RateControlUsageError(ddc::RateControlProblem::kBadMinimize, line.minimize_name));
  }
  rc->minimize = minimize.value();
  const ddc::RateControlProblem problem = ddc::FindRateControlProblem(*rc, options);
  if (const std::string error = RateControlUsageError(problem, line.minimize_name);
      !error.empty()) {
    return fail(ExitCode::kUsage, error);
  }
  if (const ddc::Status s = ddc::ValidateRateControlOptions(*rc, options); !s.ok()) {
    return fail(s, Phase::kUsage);
  }
  rc->search_basis_size = !line.basis_size_given && !line.pca_kg_given;
  rc->search_basis_bits = !line.basis_bits_given;
  rc->search_anchors = !line.anchors_given;
  rc->metrics.threads = line.threads;
  return -1;
}

// The reader --input-format names, or the one the input's extension chooses. Returns -1
// when the tool should go on, otherwise the exit code to return now.
int ChooseReader(const Flags& flags, const ddc::cli::FailureReport& fail, Request* request) {
  const bool folder = ddc::cli::IsDirectory(flags.input);
  if (flags.input_format.empty()) {
    request->point_cache = ddc::PointCacheFormatForPath(flags.input).ok() && !folder;
    request->gltf = ddc::IsGltfPath(flags.input) && !folder;
    request->assimp = ddc::IsAssimpPath(flags.input) && !folder;
    return -1;
  }
  const std::string& format = flags.input_format;
  if (format == "folder") return -1;
  if (format == "gltf") {
    request->gltf = true;
  } else if (format == "assimp") {
    request->assimp = true;
  } else if (format == "pc2" || format == "mdd") {
    // ReadPointCache takes the cache's format from its extension: it must agree.
    const auto from_path = ddc::PointCacheFormatForPath(flags.input);
    if (!from_path.ok() || format != ddc::PointCacheFormatName(from_path.value())) {
      return fail(ExitCode::kUsage, "--input-format " + format + " needs a ." + format +
                                        " file (the point cache reader goes by the extension); " +
                                        flags.input + " is not one");
    }
    request->point_cache = true;
  } else {
    return fail(ExitCode::kUsage, "--input-format: unknown format '" + format +
                                      "' (accepted: folder, gltf, pc2, mdd, assimp)");
  }
  return -1;
}

// The input's kind (a point cache needs --mesh, a folder takes none) and a stdout output.
int CheckInputAndOutput(const Flags& flags, const ddc::cli::FailureReport& fail, Request* request) {
  if (const int code = ChooseReader(flags, fail, request); code >= 0) return code;
  const bool scene = request->gltf || request->assimp;
  if (!scene && flags.animation_given) {
    return fail(ExitCode::kUsage,
                "--animation is only for a glTF input (.glb / .gltf) or one read with Assimp "
                "(.fbx, .dae, ...); " +
                    flags.input + " is neither");
  }
  if (!scene && flags.fps_given && !(flags.gltf.fps > 0)) {
    return fail(ExitCode::kUsage, "--fps must be positive for " + flags.input +
                                      " (0, the keyframe times, is for glTF and Assimp inputs)");
  }
  if (request->point_cache && flags.mesh.empty()) {
    return fail(ExitCode::kUsage, "point cache input " + flags.input +
                                      " needs --mesh BASE (an OBJ/PLY/OFF file with its faces)");
  }
  if (!request->point_cache && !flags.mesh.empty()) {
    const char* read_as = request->gltf     ? "a glTF animation"
                          : request->assimp ? "a scene through Assimp"
                                            : "a folder of frames";
    return fail(ExitCode::kUsage, "--mesh is only for a point cache input (.pc2 / .mdd); " +
                                      flags.input + " is read as " + read_as);
  }
  request->stream_to_stdout = ddc::cli::IsStandardStream(flags.output);
  if (request->stream_to_stdout && flags.json) {
    return fail(ExitCode::kUsage,
                "--json cannot be combined with -o - (stdout carries the stream)");
  }
  if (request->stream_to_stdout && ::isatty(STDOUT_FILENO)) {
    return fail(ExitCode::kUsage,
                "-o - would write a binary stream to a terminal: redirect or pipe stdout");
  }
  return -1;
}

// The checks CLI11 cannot make alone, in the order their errors are reported. Returns -1 when
// the tool should go on, otherwise the exit code to return now (the failure reported).
int CheckRequest(const CommandLine& line, const ddc::cli::FailureReport& fail, Request* request) {
  request->flags = line.flags;
  if (const int code = CheckInputAndOutput(line.flags, fail, request); code >= 0) return code;
  ddc::EncoderOptions& options = request->options;
  options = line.options;
  ddc::RateControlOptions& rc = request->rc;
  rc = line.rc;

  const ddc::Result<ddc::LaplacianKind> kind =
      ddc::ParseLaplacianKind(line.laplacian_name, ddc::IsStreamLaplacian);
  if (!kind.ok()) return fail(kind.status(), Phase::kUsage);
  options.laplacian = kind.value();
  const ddc::Result<ddc::EncoderPreset> preset = ddc::FindEncoderPreset(line.preset_name);
  if (!preset.ok()) return fail(ExitCode::kUsage, preset.status().message());
  request->targeted = line.bpfv_given || line.kg_given || line.sted_given;
  const bool targeted = request->targeted;
  if (targeted && (line.delta_bits_given || line.delta_step_given)) {
    return fail(ExitCode::kUsage,
                "--delta-bits / --delta-step cannot be combined with a target: rate "
                "control chooses the step");
  }
  if (targeted && line.preset_given) {
    return fail(ExitCode::kUsage, "--preset cannot be combined with a target");
  }
  if (!targeted) {
    // The preset fills what was not given explicitly; its anchor count is provisional (V = 0)
    // until ReadInput knows V.
    request->preset = preset.value();
    request->given.basis_size = line.basis_size_given;
    request->given.target_pca_kg = line.pca_kg_given;
    request->given.basis_bits = line.basis_bits_given;
    request->given.delta_bits = line.delta_bits_given;
    request->given.anchor_count = line.anchors_given;
    options = ddc::ApplyEncoderPreset(preset.value(), request->given, 0, options);
  }
  if (line.no_keep_order && line.keep_order_given && line.keep_order_name != "none") {
    return fail(ExitCode::kUsage,
                "--no-keep-order cannot be combined with --keep-order " + line.keep_order_name);
  }
  const ddc::Result<ddc::OrderMode> keep_order =
      ddc::ParseOrderMode(line.no_keep_order ? "none" : line.keep_order_name);
  if (!keep_order.ok())
    return fail(ExitCode::kUsage, "--keep-order: " + keep_order.status().message());
  options.keep_order = keep_order.value();
  options.threads = line.threads;
  if (const ddc::Status s = ddc::ValidateEncoderOptions(options); !s.ok()) {
    return fail(s, Phase::kUsage);
  }
  if (targeted) {
    if (const int code = CheckRateControl(line, options, fail, &rc); code >= 0) return code;
  }

  if (line.flags.measure && !ddc::KeepsVertexOrder(options.keep_order)) {
    return fail(ExitCode::kUsage,
                "--measure needs the vertex order: use --keep-order vertices or all, not none");
  }
  return -1;
}

// Reads the input folder; the preset's anchor count follows from its vertex count.
ddc::Status ReadInput(Request* request, ddc::cli::Progress* progress, Input* input) {
  const auto start = std::chrono::steady_clock::now();
  ddc::ReadOptions read_options;
  read_options.threads = request->options.threads;
  std::optional<ddc::Result<ddc::AnimationReadResult>> read;
  ddc::cli::RunWithProgress(progress, "reading", nullptr, [&] {
    if (request->gltf) {
      read.emplace(ddc::ReadGltfAnimation(request->flags.input, request->flags.gltf));
    } else if (request->assimp) {
      ddc::AssimpReadOptions assimp_options;
      assimp_options.animation = request->flags.gltf.animation;
      assimp_options.fps = request->flags.gltf.fps;
      read.emplace(ddc::ReadAssimpAnimation(request->flags.input, assimp_options));
    } else if (request->point_cache) {
      read.emplace(ddc::ReadPointCache(request->flags.input, request->flags.mesh, read_options));
    } else {
      read.emplace(ddc::ReadAnimationFolder(request->flags.input, read_options));
    }
  });
  if (!read->ok()) return read->status();
  input->animation = std::move(read->value().animation);
  if (!request->gltf && !request->assimp && request->flags.fps_given) {
    ddc::AnimatedMesh& timed = input->animation;
    timed.frame_times.resize(timed.num_frames);
    for (uint32_t f = 0; f < timed.num_frames; ++f) {
      timed.frame_times[f] = f / request->flags.gltf.fps;
    }
  }
  const ddc::AnimatedMesh& animation = input->animation;
  input->num_frames = animation.num_frames;
  input->num_vertices = animation.num_vertices;
  input->num_triangles = animation.num_triangles();
  input->seconds = ddc::cli::SecondsSince(start);
  char text[160];
  std::snprintf(text, sizeof text, "%u frames, %u vertices, %.1f MB in %.2f s",
                animation.num_frames, animation.num_vertices, read->value().report.bytes_read / 1e6,
                input->seconds);
  progress->Done("reading", text);
  if (request->preset) {
    request->options = ddc::ApplyEncoderPreset(*request->preset, request->given,
                                               animation.num_vertices, request->options);
  }
  return ddc::OkStatus();
}

// Fixed parameters: one Encode, and with --measure a decode compared with the input.
ddc::Result<Encoding> EncodeFixed(const Request& request, ddc::AnimatedMesh* animation,
                                  ddc::cli::Progress* progress) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<ddc::Result<ddc::EncodedStream>> encoded;
  ddc::cli::RunWithProgress(progress, "encoding", nullptr, [&] {
    // --measure compares against the animation afterwards; otherwise the encoder may release
    // it halfway (a lower peak).
    encoded.emplace(request.flags.measure ? ddc::Encode(*animation, request.options)
                                          : ddc::Encode(std::move(*animation), request.options));
  });
  if (!encoded->ok()) return encoded->status();
  Encoding encoding;
  encoding.stream = std::move(encoded->value());
  encoding.options = request.options;
  encoding.seconds = ddc::cli::SecondsSince(start);
  char text[160];
  std::snprintf(text, sizeof text, "%.4f bpfv in %.2f s", encoding.stream.stats.total_bpfv,
                encoding.seconds);
  progress->Done("encoding", text);
  if (request.flags.measure) {
    const ddc::EncodedStream& stream = encoding.stream;
    const auto decoded = ddc::Decode(stream.bytes.data(), stream.bytes.size());
    if (!decoded.ok()) return decoded.status();
    ddc::MetricOptions metric_options;
    metric_options.threads = request.options.threads;
    const auto compared = ddc::CompareAnimations(*animation, decoded.value(), metric_options);
    if (!compared.ok()) return compared.status();
    encoding.quality = compared.value();
    encoding.have_quality = true;
  }
  return encoding;
}

// The progress line of rate control: the latest trial and the best one so far that meets the
// target.
class TrialProgress {
 public:
  explicit TrialProgress(const ddc::RateControlOptions& rc)
      : rc_(rc), uses_sted_(ddc::RateControlUsesSted(rc)) {}
  const ddc::cli::SharedText* text() const { return &text_; }

  void Add(const ddc::RateControlTrial& t) {
    if (t.measured || !uses_sted_) {
      const double d = rc_.minimize == ddc::RateMeasure::kSted ? t.sted : t.kg;
      bool meets = false;
      double score = 0;
      if (rc_.target == ddc::RateMeasure::kBpfv) {
        meets = std::abs(t.bpfv / rc_.value - 1) <= rc_.tolerance;
        score = d;
      } else {
        meets = (rc_.target == ddc::RateMeasure::kKg ? t.kg : t.sted) <= rc_.value;
        score = t.bpfv;
      }
      if (meets && (best_.empty() || score < best_score_)) {
        best_score_ = score;
        char b[96];
        std::snprintf(b, sizeof b, " | best %.4f bpfv, KG %.4f", t.bpfv, t.kg);
        best_ = b;
      }
    }
    text_.Set(TrialText(t) + best_);
  }

 private:
  static std::string TrialText(const ddc::RateControlTrial& t) {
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

  const ddc::RateControlOptions& rc_;
  const bool uses_sted_;
  std::string best_;
  double best_score_ = 0;
  ddc::cli::SharedText text_;
};

// Rate control: the search of ddc::EncodeToTarget, which also measures the quality.
ddc::Result<Encoding> EncodeTargeted(const Request& request, const ddc::AnimatedMesh& animation,
                                     ddc::cli::Progress* progress) {
  const auto start = std::chrono::steady_clock::now();
  ddc::RateControlOptions rc = request.rc;
  TrialProgress trials(rc);
  rc.on_trial = [&](const ddc::RateControlTrial& t) { trials.Add(t); };
  std::optional<ddc::Result<ddc::RateControlResult>> controlled;
  ddc::cli::RunWithProgress(progress, "encoding", trials.text(), [&] {
    controlled.emplace(ddc::EncodeToTarget(animation, request.options, rc));
  });
  if (!controlled->ok()) return controlled->status();
  Encoding encoding;
  ddc::RateControlResult& search = encoding.search.emplace(std::move(controlled->value()));
  encoding.stream = std::move(search.stream);
  encoding.options = search.options;
  encoding.have_quality = search.quality_measured;
  encoding.quality = search.quality;
  encoding.seconds = ddc::cli::SecondsSince(start);
  char text[160];
  std::snprintf(text, sizeof text, "%.4f bpfv in %.2f s", encoding.stream.stats.total_bpfv,
                encoding.seconds);
  progress->Done("encoding",
                 text + std::string(", ") + std::to_string(search.trials.size()) + " trials");
  return encoding;
}

// The exit-5 message of a missed target.
std::string MissedTargetText(const ddc::RateControlOptions& rc, const Encoding& encoding) {
  const ddc::QualityReport& quality = encoding.quality;
  char text[160];
  std::snprintf(text, sizeof text,
                "rate control missed --target-%s %g: closest reached %.4f bpfv%s (nothing written; "
                "--best-effort writes it anyway)",
                ddc::RateMeasureName(rc.target), rc.value, encoding.stream.stats.total_bpfv,
                encoding.have_quality ? (", KG " + std::to_string(quality.kg) + ", STED " +
                                         std::to_string(quality.sted))
                                            .c_str()
                                      : "");
  return text;
}

void PrintJson(const Request& request, const Input& input, const Encoding& encoding,
               double write_seconds) {
  const ddc::EncodeStats& stats = encoding.stream.stats;
  const ddc::EncoderOptions& used = encoding.options;
  const ddc::QualityReport& quality = encoding.quality;
  ddc::cli::Json j;
  j.BeginObject();
  j.String("input", request.flags.input).String("output", request.flags.output);
  j.Integer("frames", input.num_frames).Integer("vertices", input.num_vertices);
  j.Integer("triangles", input.num_triangles);
  j.Integer("bytes", stats.total_bytes).Number("bpfv", stats.total_bpfv);
  j.BeginObject("options");
  j.String("laplacian", ddc::LaplacianKindName(used.laplacian));
  j.Integer("basis_size", stats.basis_size).Integer("basis_bits", used.basis_bits);
  j.Number("delta_step", stats.delta_step).Integer("anchors", stats.anchor_count);
  j.Integer("weight_bits", stats.weight_bits).Number("ridge", used.dd_ridge);
  j.Number("ridge_used", stats.dd_ridge_used);
  j.Integer("average_frame_bits", used.average_frame_bits);
  j.String("keep_order", ddc::OrderModeName(used.keep_order));
  j.Integer("uv_bits", used.texcoord_bits).Integer("color_bits", used.color_bits);
  j.EndObject();
  j.Integer("polygons_triangulated", stats.polygons_triangulated);
  j.Number("pca_kg", stats.pca_kg).Number("decoder_kg", stats.kg);
  j.Number("reference_diagonal", stats.reference_diagonal);
  j.Integer("unreferenced_vertices", stats.unreferenced_vertices);
  j.Integer("components", stats.num_components);
  j.BeginObject("sections");
  for (const ddc::SectionSize& s : stats.sections) {
    j.BeginObject(ddc::StreamSectionName(s.id)).Integer("bytes", s.bytes);
    j.Number("bpfv", s.bpfv).EndObject();
  }
  j.EndObject();
  j.BeginObject("timings");
  j.Number("read", input.seconds).Number("encode", encoding.seconds);
  j.Number("write", write_seconds);
  for (const ddc::StageTime& t : stats.timings) {
    j.Number(("encode." + t.name).c_str(), t.seconds);
  }
  j.EndObject();
  if (encoding.have_quality) {
    j.BeginObject("quality");
    j.Number("kg", quality.kg).Number("sted", quality.sted);
    j.Number("sted_spatial", quality.sted_spatial).Number("sted_temporal", quality.sted_temporal);
    j.Number("rmse", quality.rmse).Number("max_error", quality.max_error);
    j.EndObject();
  }
  if (encoding.search) {
    const ddc::RateControlOptions& rc = request.rc;
    const ddc::RateControlResult& r = *encoding.search;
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
}

// out: stdout, or stderr when stdout carries the stream.
void PrintText(const Request& request, const Input& input, const Encoding& encoding,
               double write_seconds, std::FILE* out) {
  const ddc::EncodeStats& stats = encoding.stream.stats;
  const ddc::EncoderOptions& used = encoding.options;
  const ddc::QualityReport& quality = encoding.quality;
  std::fprintf(out, "%s: %s -> %s: %u frames x %u vertices, %zu triangles\n", kTool,
               request.flags.input.c_str(), request.flags.output.c_str(), input.num_frames,
               input.num_vertices, input.num_triangles);
  std::fprintf(out, "  %s, r=%u, basis bits %u, step %.6g, %u anchors, PCA KG %.4f %%\n",
               ddc::LaplacianKindName(used.laplacian), stats.basis_size, used.basis_bits,
               stats.delta_step, stats.anchor_count, stats.pca_kg);
  std::fprintf(out, "  relative steps in frame 0's bbox diagonal %.6g", stats.reference_diagonal);
  if (stats.unreferenced_vertices > 0) {
    std::fprintf(out, " (%u unreferenced vertices left out of the box, still coded)",
                 stats.unreferenced_vertices);
  }
  std::fprintf(out, "\n");
  for (const ddc::SectionSize& s : stats.sections) {
    std::fprintf(out, "  %-14s %10" PRIu64 " B %8.4f bpfv\n", ddc::StreamSectionName(s.id), s.bytes,
                 s.bpfv);
  }
  std::fprintf(out, "  %-14s %10" PRIu64 " B %8.4f bpfv\n", "total", stats.total_bytes,
               stats.total_bpfv);
  if (encoding.search) {
    const ddc::RateControlResult& r = *encoding.search;
    std::fprintf(out, "  target %s %g%s: reached %.4f bpfv after %zu trials in %.1f s\n",
                 ddc::RateMeasureName(request.rc.target), request.rc.value,
                 r.target_met ? " met" : " MISSED", stats.total_bpfv, r.trials.size(), r.seconds);
  }
  if (encoding.have_quality) {
    std::fprintf(out,
                 "  KG %.4f %%  STED %.5f (spatial %.5f, temporal %.4f)  RMSE %.3g  max %.3g "
                 "(of the bbox diagonal)\n",
                 quality.kg, quality.sted, quality.sted_spatial, quality.sted_temporal,
                 quality.rmse, quality.max_error);
  } else {
    std::fprintf(out, "  KG %.4f %% (the encoder's own measure)%s\n", stats.kg,
                 ddc::KeepsVertexOrder(request.options.keep_order)
                     ? ""
                     : "; STED not measured: the vertex order was not kept");
  }
  if (stats.polygons_triangulated > 0) {
    std::fprintf(out,
                 "  note: %u polygons cannot be rebuilt from the stream (a repeated corner, or a "
                 "diagonal that more than two triangles share) and decode as their triangles\n",
                 stats.polygons_triangulated);
  }
  std::fprintf(out, "  read %.2f s, encode %.2f s, write %.3f s\n", input.seconds, encoding.seconds,
               write_seconds);
}

int Main(int argc, char** argv) {
  CommandLine line;
  if (const int code = ReadCommandLine(argc, argv, &line); code >= 0) return code;
  // From here on every failure also reaches stdout as JSON with --json (refused with -o -:
  // stdout is then the stream's, and a reader must see nothing there on failure).
  const ddc::cli::FailureReport fail(
      kTool, line.flags.json && !ddc::cli::IsStandardStream(line.flags.output));
  Request request;
  if (const int code = CheckRequest(line, fail, &request); code >= 0) return code;

  // Refuse an existing output before doing any work.
  if (request.stream_to_stdout) {
    // A reader that goes away (dddec refusing its output) is a write error, not a kill.
    std::signal(SIGPIPE, SIG_IGN);
  } else if (const ddc::Status s =
                 ddc::cli::CheckOutputFile(request.flags.output, request.flags.force);
             !s.ok()) {
    return fail(s, Phase::kWriteOutput);
  }

  ddc::cli::Progress progress(request.flags.quiet || request.flags.json);
  Input input;
  if (const ddc::Status s = ReadInput(&request, &progress, &input); !s.ok()) {
    return fail(s, Phase::kReadInput);
  }

  ddc::Result<Encoding> encoded = request.targeted
                                      ? EncodeTargeted(request, input.animation, &progress)
                                      : EncodeFixed(request, &input.animation, &progress);
  if (!encoded.ok()) return fail(encoded.status(), Phase::kProcess);
  const Encoding& encoding = encoded.value();
  if (!encoding.target_met() && !request.flags.best_effort) {
    return fail(ExitCode::kTargetMissed, MissedTargetText(request.rc, encoding));
  }

  const auto start = std::chrono::steady_clock::now();
  // To stdout only once the stream is complete: a failure before writes nothing there.
  const ddc::Status written =
      request.stream_to_stdout
          ? ddc::cli::WriteToStdout(encoding.stream.bytes)
          : ddc::cli::WriteFileAtomically(request.flags.output, encoding.stream.bytes,
                                          request.flags.force);
  if (!written.ok()) return fail(written, Phase::kWriteOutput);
  const double write_seconds = ddc::cli::SecondsSince(start);
  progress.Done("writing", request.flags.output);

  if (request.flags.json) {
    PrintJson(request, input, encoding, write_seconds);
  } else if (!request.flags.quiet) {
    PrintText(request, input, encoding, write_seconds, request.stream_to_stdout ? stderr : stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
