// SPDX-License-Identifier: Apache-2.0
// dddec: decodes a .ddm stream into a folder of mesh files, one per frame, named as the
// encoder's input frames were (or 0000, 0001, ... when the stream holds no names).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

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

int Main(int argc, char** argv) {
  CLI::App app{
      "dddec: decodes a .ddm stream (written by ddenc) into a folder with one mesh file per\n"
      "frame. Frames get the names of the encoder's input files; the folder is written\n"
      "atomically (a temporary sibling folder renamed at the end)."};
  app.footer(
      "Examples:\n"
      "  dddec anim.ddm -o decoded/\n"
      "  dddec anim.ddm -o decoded/ --format ply --frames 10:20 --force");
  std::string input;
  std::string output;
  std::string format_name = "obj";
  std::string frames;
  bool force = false;
  bool quiet = false;
  unsigned threads = 0;
  app.add_option("IN", input, ".ddm stream")->required();
  app.add_option("-o,--output", output,
                 "output folder (must not exist or be empty, unless --force)")
      ->required();
  app.add_option("--format", format_name, "obj, ply (binary LE), ply-ascii, ply-be or off")
      ->capture_default_str();
  app.add_option("--frames", frames, "frame range A:B (0-based, B exclusive), A:, :B or A");
  app.add_flag("-f,--force", force, "replace an existing non-empty output folder");
  app.add_flag("-q,--quiet", quiet, "no progress line and no summary");
  app.add_option("--threads", threads, "writer threads; 0 = all cores")->capture_default_str();
  ddc::cli::DecodeLimitOptions limit_options;
  ddc::cli::AddDecodeLimitOptions(&app, &limit_options);
  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;

  const ddc::Result<ddc::MeshFormat> format = ddc::ParseMeshFormat(format_name);
  if (!format.ok()) return ddc::cli::Fail(kTool, format.status(), Phase::kUsage);
  // Refuse before decoding (WriteFolderAtomically checks again).
  if (const ddc::Status s = ddc::cli::CheckOutputFolder(output, force); !s.ok()) {
    return ddc::cli::Fail(kTool, s, Phase::kWriteOutput);
  }

  ddc::cli::Progress progress(quiet);
  auto start = std::chrono::steady_clock::now();
  const ddc::Result<std::vector<uint8_t>> bytes = ddc::cli::ReadFileBytes(input);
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
  // Decoding proper (parse, solve) happens once here; frames are synthesized one at a time
  // by the writer threads, so the whole animation is never held in memory.
  std::optional<ddc::Result<ddc::FrameDecoder>> decoded;
  ddc::cli::RunWithProgress(&progress, "decoding", nullptr, [&] {
    decoded.emplace(ddc::FrameDecoder::Open(data.data(), data.size(),
                                            ddc::cli::ToDecoderLimits(limit_options)));
  });
  if (!decoded->ok())
    return ddc::cli::Fail(kTool, ddc::cli::WithLimitHint(decoded->status()), Phase::kReadStream);
  const ddc::FrameDecoder& decoder = decoded->value();
  const double decode_seconds = ddc::cli::SecondsSince(start);
  progress.Done("decoding", std::to_string(count) + " frames in " +
                                std::to_string(decode_seconds).substr(0, 5) + " s");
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
  // The frames go into a temporary sibling folder that replaces the output only once complete;
  // an interrupt meanwhile removes it and leaves any old output as it was.
  ddc::cli::RunWithProgress(&progress, "writing", nullptr, [&] {
    written = ddc::cli::WriteFolderAtomically(output, force, [&](const std::string& temp) {
      return ddc::WriteAnimationFolder(decoder.num_vertices(), count, decoder.triangles(),
                                       frame_names, produce, temp, format.value(), write_options);
    });
  });
  if (!written.ok()) return ddc::cli::Fail(kTool, written, Phase::kWriteOutput);
  progress.Done("writing", output);
  if (!quiet) {
    std::printf(
        "%s: %s -> %s: %u frames (%u..%u of %u) x %u vertices, %zu triangles, as %s "
        "(decode %.2f s, synthesize and write %.2f s)\n",
        kTool, input.c_str(), output.c_str(), count, first, first + count - 1,
        info.value().num_frames, decoder.num_vertices(), decoder.triangles().size() / 3,
        ddc::MeshFormatName(format.value()), decode_seconds, ddc::cli::SecondsSince(start));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
