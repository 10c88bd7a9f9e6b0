// SPDX-License-Identifier: Apache-2.0
// ddcmp: compares a decoded (or otherwise distorted) animation with its original: KG error,
// STED, RMSE and maximum vertex error (ddc::CompareAnimations).
#include <CLI/CLI.hpp>
#include <cinttypes>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/files.h"
#include "cli/json.h"
#include "cli/run_main.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"
#include "ddcodec/metrics.h"

namespace {

constexpr const char* kTool = "ddcmp";
using ddc::cli::ExitCode;
using ddc::cli::Phase;

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A folder of frames, a .ddm stream (decoded in memory), or a .pc2 / .mdd point cache read
// against base_mesh (a usage error when there is none).
ddc::Result<ddc::AnimatedMesh> Load(const std::string& path, const std::string& base_mesh,
                                    unsigned threads, Phase* phase) {
  if (ddc::cli::IsRegularFile(path) && ddc::PointCacheFormatForPath(path).ok()) {
    if (base_mesh.empty()) {
      *phase = Phase::kUsage;
      return ddc::Status(ddc::StatusCode::kInvalidArgument,
                         "point cache " + path + " needs --mesh BASE (its connectivity)");
    }
    *phase = Phase::kReadInput;
    ddc::Result<ddc::AnimationReadResult> read = ddc::ReadPointCache(path, base_mesh);
    if (!read.ok()) return read.status();
    return std::move(read.value().animation);
  }
  if (ddc::cli::IsRegularFile(path) && EndsWith(path, ".ddm")) {
    *phase = Phase::kReadInput;
    ddc::Result<std::vector<uint8_t>> bytes = ddc::cli::ReadFileBytes(path);
    if (!bytes.ok()) return bytes.status();
    *phase = Phase::kReadStream;
    ddc::Result<ddc::AnimatedMesh> decoded =
        ddc::Decode(bytes.value().data(), bytes.value().size());
    if (!decoded.ok())
      return ddc::Status(decoded.status().code(), path + ": " + decoded.status().message());
    return decoded;
  }
  *phase = Phase::kReadInput;
  ddc::ReadOptions options;
  options.threads = threads;
  ddc::Result<ddc::AnimationReadResult> read = ddc::ReadAnimationFolder(path, options);
  if (!read.ok()) return read.status();
  return std::move(read.value().animation);
}

int Main(int argc, char** argv) {
  CLI::App app{
      "ddcmp: compares TEST with ORIG (the original), frame by frame and vertex by vertex: KG\n"
      "error (Karni & Gotsman, percent), STED (Vasa & Skala; spatial and temporal parts), and\n"
      "RMSE and maximum vertex error relative to ORIG's first-frame bounding-box diagonal.\n"
      "Both must have the same vertices, triangles (same list, same order) and frames.\n"
      "Either may be a folder of frames, a .ddm stream (decoded in memory), or a .pc2 / .mdd\n"
      "point cache with --mesh naming the base mesh (the connectivity, shared by both)."};
  app.footer(
      "Examples:\n"
      "  ddcmp frames/ decoded/\n"
      "  ddcmp frames/ anim.ddm --json --per-frame\n"
      "  ddcmp cache.pc2 decoded.mdd --mesh base.obj");
  std::string original_path;
  std::string test_path;
  bool json = false;
  bool per_frame = false;
  unsigned threads = 0;
  std::string base_mesh;
  app.add_option("ORIG_DIR", original_path, "original animation (folder, .ddm, or .pc2 / .mdd)")
      ->required();
  app.add_option("TEST_DIR", test_path, "animation to compare (folder, .ddm, or .pc2 / .mdd)")
      ->required();
  app.add_option("--mesh", base_mesh, "base mesh (OBJ/PLY/OFF) of ORIG / TEST point caches");
  app.add_flag("--json", json, "print one JSON object");
  app.add_flag("--per-frame", per_frame, "also print the per-frame KG, RMSE and max error");
  app.add_option("--threads", threads, "reader and metric threads; 0 = all cores")
      ->capture_default_str();
  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;

  const auto is_cache = [](const std::string& path) {
    return ddc::PointCacheFormatForPath(path).ok();
  };
  if (!base_mesh.empty() && !is_cache(original_path) && !is_cache(test_path)) {
    return ddc::cli::Fail(kTool, ExitCode::kUsage,
                          "--mesh is only for a point cache ORIG or TEST (.pc2 / .mdd)");
  }
  Phase phase = Phase::kReadInput;
  ddc::Result<ddc::AnimatedMesh> original = Load(original_path, base_mesh, threads, &phase);
  if (!original.ok()) return ddc::cli::Fail(kTool, original.status(), phase);
  ddc::Result<ddc::AnimatedMesh> test = Load(test_path, base_mesh, threads, &phase);
  if (!test.ok()) return ddc::cli::Fail(kTool, test.status(), phase);
  const ddc::AnimatedMesh& a = original.value();
  const ddc::AnimatedMesh& b = test.value();

  // The clear refusals, before any metric.
  auto differ = [&](const char* what, uint64_t x, uint64_t y) {
    return ddc::cli::Fail(kTool, ExitCode::kInput,
                          std::string("cannot compare: ") + what + " differ: " + original_path +
                              " has " + std::to_string(x) + ", " + test_path + " has " +
                              std::to_string(y));
  };
  if (a.num_vertices != b.num_vertices)
    return differ("vertex counts", a.num_vertices, b.num_vertices);
  if (a.num_triangles() != b.num_triangles()) {
    return differ("triangle counts", a.num_triangles(), b.num_triangles());
  }
  if (a.num_frames != b.num_frames) return differ("frame counts", a.num_frames, b.num_frames);
  // The same oriented triangles in any order and rotation: what a stream keeping only the
  // vertex order (ddenc --keep-order vertices, the default) gives back.
  const ddc::TriangleMismatch mismatch = ddc::FindUnmatchedTriangle(
      a.triangles.data(), a.num_triangles(), b.triangles.data(), b.num_triangles());
  if (mismatch.found) {
    char text[512];
    std::snprintf(text, sizeof text,
                  "cannot compare: triangle %zu (%u %u %u) of %s is not among the triangles of "
                  "%s (in any order and corner rotation); was TEST encoded with --keep-order "
                  "none?",
                  mismatch.index, mismatch.corners[0], mismatch.corners[1], mismatch.corners[2],
                  (mismatch.in_first ? original_path : test_path).c_str(),
                  (mismatch.in_first ? test_path : original_path).c_str());
    return ddc::cli::Fail(kTool, ExitCode::kInput, text);
  }

  ddc::MetricOptions options;
  options.threads = threads;
  const ddc::Result<ddc::QualityReport> report = ddc::CompareAnimations(a, b, options);
  if (!report.ok()) return ddc::cli::Fail(kTool, report.status(), Phase::kProcess);
  const ddc::QualityReport& q = report.value();

  if (json) {
    ddc::cli::Json j;
    j.BeginObject();
    j.String("original", original_path).String("test", test_path);
    j.Integer("frames", a.num_frames).Integer("vertices", a.num_vertices);
    j.Integer("triangles", a.num_triangles());
    j.Number("kg", q.kg).Number("sted", q.sted).Number("sted_spatial", q.sted_spatial);
    j.Number("sted_temporal", q.sted_temporal)
        .Number("rmse", q.rmse)
        .Number("max_error", q.max_error);
    j.Number("bbox_diagonal", q.bbox_diagonal).Number("diameter", q.diameter);
    j.Bool("diameter_exact", q.diameter_exact);
    if (per_frame) {
      j.BeginArray("frame_kg");
      for (double v : q.frame_kg) j.Number(v);
      j.EndArray().BeginArray("frame_rmse");
      for (double v : q.frame_rmse) j.Number(v);
      j.EndArray().BeginArray("frame_max_error");
      for (double v : q.frame_max_error) j.Number(v);
      j.EndArray().BeginArray("frame_sted_spatial");
      for (double v : q.frame_sted_spatial) j.Number(v);
      j.EndArray();
    }
    j.EndObject();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf("%s vs %s: %u frames x %u vertices, %zu triangles\n", original_path.c_str(),
              test_path.c_str(), a.num_frames, a.num_vertices, a.num_triangles());
  std::printf("  KG         %.6f %%\n", q.kg);
  std::printf("  STED       %.6f (spatial %.6f, temporal %.6f)\n", q.sted, q.sted_spatial,
              q.sted_temporal);
  std::printf("  RMSE       %.6g of the bbox diagonal (%.6g)\n", q.rmse, q.bbox_diagonal);
  std::printf("  max error  %.6g of the bbox diagonal\n", q.max_error);
  if (per_frame) {
    std::printf("  %6s %12s %12s %12s\n", "frame", "KG %", "RMSE", "max");
    for (uint32_t f = 0; f < a.num_frames; ++f) {
      std::printf("  %6u %12.6f %12.6g %12.6g\n", f, q.frame_kg[f], q.frame_rmse[f],
                  q.frame_max_error[f]);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
