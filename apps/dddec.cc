// SPDX-License-Identifier: Apache-2.0
// dddec: decodes a .ddm stream (a file, or stdin for "-") into a folder of mesh files, one per
// frame, named as the encoder's input frames were (or 0000, 0001, ... when the stream holds no
// names), into a point cache (PC2/MDD) with its base mesh beside it, or into one binary glTF
// file (.glb) whose morph targets replay the frames.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/decode_limits.h"
#include "cli/exit_codes.h"
#include "cli/files.h"
#include "cli/progress.h"
#include "cli/run_main.h"
#include "cli/safe_output.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"

namespace {

constexpr const char* kTool = "dddec";
constexpr const char* kFormats = "obj, ply (binary LE), ply-ascii, ply-be, off; pc2, mdd; glb";
using ddc::cli::ExitCode;
using ddc::cli::Phase;

// "A:B" (frames A .. B-1), "A:" (A to the end), ":B", or "A" (frame A only); 0-based.
// An end B past the stream is clamped to it, with a note in *note (a range taken from another,
// longer take still decodes what exists). Returns false on a malformed range or one that
// selects no frame of the stream.
bool ParseFrameRange(const std::string& text, uint32_t num_frames, uint32_t* first, uint32_t* count,
                     std::string* error, std::string* note) {
  auto parse = [](const std::string& s, uint64_t* out) {
    if (s.empty() || s.size() > 10) return false;
    uint64_t v = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
      v = v * 10 + static_cast<uint64_t>(c - '0');
    }
    *out = v;
    return true;
  };
  const size_t colon = text.find(':');
  uint64_t a = 0, b = num_frames;
  bool well_formed;
  if (colon == std::string::npos) {
    well_formed = parse(text, &a);
    b = a + 1;
  } else {
    const std::string left = text.substr(0, colon), right = text.substr(colon + 1);
    well_formed = (left.empty() || parse(left, &a)) && (right.empty() || parse(right, &b));
  }
  if (!well_formed) {
    *error = "malformed --frames '" + text + "' (use A:B, A:, :B or A)";
    return false;
  }
  if (a >= b || a >= num_frames) {
    *error = "--frames " + text + " selects no frames of the stream's " +
             std::to_string(num_frames) +
             " (valid: A:B with 0 <= A < B <= " + std::to_string(num_frames) +
             ", 0-based, end exclusive)";
    return false;
  }
  if (b > num_frames) {
    *note = "--frames " + text + " clamped to " + std::to_string(a) + ":" +
            std::to_string(num_frames) + " (the stream has " + std::to_string(num_frames) +
            " frames)";
    b = num_frames;
  }
  *first = static_cast<uint32_t>(a);
  *count = static_cast<uint32_t>(b - a);
  return true;
}

// Where the decoded frames go: a folder of mesh files, or a point cache plus its base mesh.
struct Destination {
  bool gltf = false;  // one .glb file
  bool point_cache = false;
  ddc::MeshFormat mesh_format = ddc::MeshFormat::kObj;  // folder only
  ddc::PointCacheFormat cache_format = ddc::PointCacheFormat::kPc2;
  std::string base_mesh;  // point cache only: OUT with its extension replaced by .obj
};

bool HasGlbExtension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == ".glb";
}

// --format (when given) or else OUT's extension decides: .glb or --format glb make a glTF
// file; .pc2 / .mdd, or --format pc2|mdd, a point cache; anything else a folder. Returns false with
// *error on a usage error.
bool ChooseDestination(const std::string& output, const std::string& format_name, bool format_given,
                       Destination* out, std::string* error) {
  if (format_name == "glb" || (!format_given && HasGlbExtension(output))) {
    out->gltf = true;
    return true;
  }
  const ddc::Result<ddc::PointCacheFormat> by_name = ddc::ParsePointCacheFormat(format_name);
  const ddc::Result<ddc::PointCacheFormat> by_path = ddc::PointCacheFormatForPath(output);
  if (by_name.ok() || (!format_given && by_path.ok())) {
    out->point_cache = true;
    out->cache_format = by_name.ok() ? by_name.value() : by_path.value();
    const size_t slash = output.find_last_of('/');
    const size_t dot = output.find_last_of('.');
    const bool has_extension =
        dot != std::string::npos && dot > (slash == std::string::npos ? 0 : slash + 1);
    out->base_mesh = (has_extension ? output.substr(0, dot) : output) + ".obj";
    if (out->base_mesh == output) {
      *error = "-o " + output + " would be both the point cache and its base mesh: name the " +
               "cache .pc2 or .mdd";
      return false;
    }
    return true;
  }
  const ddc::Result<ddc::MeshFormat> format = ddc::ParseMeshFormat(format_name);
  if (!format.ok()) {
    *error = "unknown mesh format '" + format_name + "' (valid: " + kFormats + ")";
    return false;
  }
  if (by_path.ok()) {
    *error = "--format " + format_name + " writes a folder, but -o " + output +
             " names a point cache (use --format pc2 or mdd, or another output name)";
    return false;
  }
  if (HasGlbExtension(output)) {
    *error = "--format " + format_name + " writes a folder, but -o " + output +
             " names a glTF file (use --format glb, or another output name)";
    return false;
  }
  out->mesh_format = format.value();
  return true;
}

// The point cache (frames produced one at a time) into temps[0] and the base mesh, the first
// decoded frame with the faces, as OBJ into temps[1].
ddc::Status WriteCacheAndBaseMesh(const ddc::FrameDecoder& decoder, uint32_t first, uint32_t count,
                                  const ddc::FrameProducer& produce, const Destination& d,
                                  const std::vector<double>& frame_times,
                                  const std::vector<std::string>& temps) {
  if (ddc::Status s = ddc::WritePointCache(decoder.num_vertices(), count, produce, temps[0],
                                           d.cache_format, /*overwrite=*/false, frame_times);
      !s.ok()) {
    return s;
  }
  ddc::AnimatedMesh base;
  base.num_vertices = decoder.num_vertices();
  base.num_frames = 1;
  base.triangles = decoder.triangles();
  base.attributes = decoder.attributes();
  base.positions.resize(size_t{base.num_vertices} * 3);
  if (ddc::Status s = decoder.DecodeFrames(first, 1, base.positions.data()); !s.ok()) return s;
  return ddc::WriteMeshFile(base, 0, temps[1], ddc::MeshFormat::kObj);
}

int Main(int argc, char** argv) {
  CLI::App app{
      "dddec: decodes a .ddm stream (written by ddenc; - reads it from stdin) into a folder\n"
      "with one mesh file per frame. Frames get the names of the encoder's input files; the\n"
      "folder is written atomically (a temporary sibling folder renamed at the end).\n"
      "With -o OUT.pc2 or OUT.mdd (or --format pc2|mdd) it writes a point cache instead, and\n"
      "beside it the base mesh OUT.obj: the first decoded frame with the faces (the cache\n"
      "holds positions only). Both files are written atomically, frame by frame.\n"
      "With -o OUT.glb (or --format glb) it writes one binary glTF 2.0 file: frame 0 as the\n"
      "mesh, the other frames as morph targets played by a weights animation at the frame\n"
      "times stored in the stream (the input's: glTF sample times, MDD times), or at --fps\n"
      "(default 30 when the stream stores none). An MDD cache stores those times too."};
  app.footer(
      "Examples:\n"
      "  dddec anim.ddm -o decoded/\n"
      "  dddec anim.ddm -o decoded/ --format ply --frames 10:20 --force\n"
      "  dddec anim.ddm -o out.pc2                # out.pc2 + out.obj (also .mdd)\n"
      "  dddec anim.ddm -o out.glb --fps 24       # glTF morph-target animation\n"
      "  ddenc frames/ -o - | dddec - -o decoded/ # through a pipe");
  std::string input;
  std::string output;
  std::string format_name = "obj";
  std::string frames;
  bool force = false;
  bool quiet = false;
  unsigned threads = 0;
  double fps = 0.0;  // 0: the stream's frame times, else 30 fps
  app.add_option("IN", input, ".ddm stream, or - for stdin")->required();
  app.add_option(
         "-o,--output", output,
         "output folder (must not exist or be empty, unless --force), or a .pc2 / .mdd "
         "point cache (its base mesh .obj beside it; neither may exist, unless --force), or a "
         ".glb file")
      ->required();
  auto* format_opt = app.add_option("--format", format_name, kFormats)->capture_default_str();
  app.add_option("--frames", frames, "frame range A:B (0-based, B exclusive), A:, :B or A");
  app.add_flag("-f,--force", force, "replace an existing non-empty output folder");
  app.add_flag("-q,--quiet", quiet, "no progress line and no summary");
  app.add_option("--fps", fps,
                 "glb only: frames per second of the animation, instead of the frame times the "
                 "stream stores (without them: 30)")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "threads of the solve and of the writers; 0 = all cores")
      ->capture_default_str();
  ddc::cli::DecodeLimitOptions limit_options;
  ddc::cli::AddDecodeLimitOptions(&app, &limit_options);
  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;

  Destination destination;
  if (std::string error;
      !ChooseDestination(output, format_name, format_opt->count() > 0, &destination, &error)) {
    return ddc::cli::Fail(kTool, ExitCode::kUsage, error);
  }
  // Refuse before decoding (the writers check again).
  if (destination.gltf) {
    if (const ddc::Status s = ddc::cli::CheckOutputFile(output, force); !s.ok()) {
      return ddc::cli::Fail(kTool, s, Phase::kWriteOutput);
    }
  } else if (destination.point_cache) {
    for (const std::string& path : {output, destination.base_mesh}) {
      if (const ddc::Status s = ddc::cli::CheckOutputFile(path, force); !s.ok()) {
        return ddc::cli::Fail(kTool, s, Phase::kWriteOutput);
      }
    }
  } else if (const ddc::Status s = ddc::cli::CheckOutputFolder(output, force); !s.ok()) {
    return ddc::cli::Fail(kTool, s, Phase::kWriteOutput);
  }

  ddc::cli::Progress progress(quiet);
  auto start = std::chrono::steady_clock::now();
  const ddc::Result<std::vector<uint8_t>> bytes = ddc::cli::ReadFileOrStdin(input);
  if (!bytes.ok()) return ddc::cli::Fail(kTool, bytes.status(), Phase::kReadInput);
  const std::vector<uint8_t>& data = bytes.value();
  const ddc::Result<ddc::StreamInfo> info = ddc::PeekStreamInfo(data.data(), data.size());
  if (!info.ok()) return ddc::cli::Fail(kTool, info.status(), Phase::kReadStream);
  // A stream without frames is corrupt (exit 3), whatever --frames asks for.
  if (info.value().num_frames == 0) {
    return ddc::cli::Fail(kTool, ddc::Status(ddc::StatusCode::kCorruptData, "header: zero frames"),
                          Phase::kReadStream);
  }
  if (const ddc::Status s = ddc::cli::CheckModelMemory(info.value(), limit_options); !s.ok()) {
    return ddc::cli::Fail(kTool, ddc::cli::WithLimitHint(s), Phase::kReadStream);
  }
  uint32_t first = 0, count = info.value().num_frames;
  if (!frames.empty()) {
    std::string error, note;
    if (!ParseFrameRange(frames, info.value().num_frames, &first, &count, &error, &note)) {
      return ddc::cli::Fail(kTool, ExitCode::kUsage, error);
    }
    if (!note.empty()) std::fprintf(stderr, "%s: note: %s\n", kTool, note.c_str());
  }
  if (destination.gltf && count > ddc::kMaxGltfFrames) {
    return ddc::cli::Fail(kTool, ExitCode::kUsage,
                          "a .glb holds at most " + std::to_string(ddc::kMaxGltfFrames) +
                              " frames (its weights grow as frames squared), the request has " +
                              std::to_string(count) + ": use --frames or a point cache (.pc2)");
  }
  // Decoding proper (parse, solve) happens once here; frames are synthesized one at a time
  // by the writer threads, so the whole animation is never held in memory.
  std::optional<ddc::Result<ddc::FrameDecoder>> decoded;
  ddc::cli::RunWithProgress(&progress, "decoding", nullptr, [&] {
    decoded.emplace(ddc::FrameDecoder::Open(data.data(), data.size(),
                                            ddc::cli::ToDecoderLimits(limit_options),
                                            ddc::DecoderOptions{threads}));
  });
  if (!decoded->ok())
    return ddc::cli::Fail(kTool, ddc::cli::WithLimitHint(decoded->status()), Phase::kReadStream);
  const ddc::FrameDecoder& decoder = decoded->value();
  const double decode_seconds = ddc::cli::SecondsSince(start);
  progress.Done("decoding", std::to_string(count) + " frames in " +
                                std::to_string(decode_seconds).substr(0, 5) + " s");
  std::vector<double> frame_times;  // of the range; empty when the stream stores none
  if (!decoder.frame_times().empty()) {
    frame_times.assign(decoder.frame_times().begin() + first,
                       decoder.frame_times().begin() + first + count);
  }
  std::vector<std::string> frame_names;
  if (decoder.frame_names().empty()) {
    // Number by the frame's index in the whole stream, so that ranges fit together.
    const uint32_t total = info.value().num_frames;
    int digits = 4;
    for (uint32_t n = total > 0 ? total - 1 : 0; n >= 10000; n /= 10) ++digits;
    for (uint32_t f = 0; f < count; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "%0*u", digits, first + f);
      frame_names.push_back(name);
    }
  } else {
    frame_names.assign(decoder.frame_names().begin() + first,
                       decoder.frame_names().begin() + first + count);
  }

  start = std::chrono::steady_clock::now();
  ddc::WriteOptions write_options;
  write_options.threads = threads;
  const ddc::FrameProducer produce = [&decoder, first](uint32_t f, float* positions) {
    return decoder.DecodeFrames(first + f, 1, positions);
  };
  ddc::Status written;
  // The outputs go into a temporary sibling that replaces them only once complete; an
  // interrupt meanwhile removes it and leaves any old output as it was.
  ddc::cli::RunWithProgress(&progress, "writing", nullptr, [&] {
    if (destination.gltf) {
      written = ddc::cli::WriteFilesAtomically(
          {output}, force, [&](const std::vector<std::string>& temps) {
            ddc::GltfWriteOptions gltf_options;
            gltf_options.fps = fps;
            if (fps == 0) gltf_options.frame_times = frame_times;
            return ddc::WriteGltfAnimation(decoder.num_vertices(), count, decoder.triangles(),
                                           decoder.attributes(), produce, temps[0], gltf_options);
          });
      return;
    }
    if (destination.point_cache) {
      written = ddc::cli::WriteFilesAtomically(
          {output, destination.base_mesh}, force, [&](const std::vector<std::string>& temps) {
            return WriteCacheAndBaseMesh(decoder, first, count, produce, destination, frame_times,
                                         temps);
          });
      return;
    }
    written = ddc::cli::WriteFolderAtomically(output, force, [&](const std::string& temp) {
      return ddc::WriteAnimationFolder(decoder.num_vertices(), count, decoder.triangles(),
                                       frame_names, decoder.attributes(), produce, temp,
                                       destination.mesh_format, write_options);
    });
  });
  if (!written.ok()) return ddc::cli::Fail(kTool, written, Phase::kWriteOutput);
  progress.Done("writing", output);
  if (!quiet) {
    const std::string timing = fps > 0               ? "at " + std::to_string(fps) + " fps"
                               : frame_times.empty() ? "at 30 fps"
                                                     : "at the stream's frame times";
    const std::string what =
        destination.gltf ? "glTF binary (morph targets " + timing + ")"
        : destination.point_cache
            ? std::string(ddc::PointCacheFormatName(destination.cache_format)) +
                  " point cache, base mesh " + destination.base_mesh
            : ddc::MeshFormatName(destination.mesh_format);
    std::printf(
        "%s: %s -> %s: %u frames (%u..%u of %u) x %u vertices, %zu triangles, as %s "
        "(decode %.2f s, synthesize and write %.2f s)\n",
        kTool, input.c_str(), output.c_str(), count, first, first + count - 1,
        info.value().num_frames, decoder.num_vertices(), decoder.triangles().size() / 3,
        what.c_str(), decode_seconds, ddc::cli::SecondsSince(start));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
