// SPDX-License-Identifier: Apache-2.0
// ddinfo: what a .ddm stream holds: its header, the encoder options stored in it, and the
// bytes and bits per frame and vertex of every chunk. Verifies the container (framing and
// every checksum) without decoding the payloads; --verify also decodes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/arguments.h"
#include "cli/decode_limits.h"
#include "cli/display_text.h"
#include "cli/exit_codes.h"
#include "cli/files.h"
#include "cli/json.h"
#include "cli/progress.h"
#include "cli/run_main.h"
#include "ddcodec/decoder.h"
#include "ddcodec/inspect.h"

namespace {

constexpr const char* kTool = "ddinfo";
using ddc::cli::Phase;

// Decodes every frame, a block at a time, so that verifying needs the model but never the
// whole animation; DecodeFrames also checks that every coordinate is finite.
// *attributes receives the stream's mesh attributes.
ddc::Status VerifyDecodes(const std::vector<uint8_t>& data,
                          const ddc::cli::DecodeLimitOptions& limit_options,
                          ddc::MeshAttributes* attributes) {
  const ddc::Result<ddc::StreamInfo> info = ddc::PeekStreamInfo(data.data(), data.size());
  if (!info.ok()) return info.status();
  if (ddc::Status s = ddc::cli::CheckModelMemory(info.value(), limit_options); !s.ok()) return s;
  const ddc::Result<ddc::FrameDecoder> decoder =
      ddc::FrameDecoder::Open(data.data(), data.size(), ddc::cli::ToDecoderLimits(limit_options));
  if (!decoder.ok()) return decoder.status();
  const ddc::FrameDecoder& d = decoder.value();
  *attributes = d.attributes();
  const size_t frame_floats = size_t{d.num_vertices()} * 3;
  constexpr size_t kBlockFloats = size_t{1} << 21;  // 8 MiB of positions at a time
  const uint32_t per_block = static_cast<uint32_t>(
      std::max<size_t>(1, std::min<size_t>(d.num_frames(), kBlockFloats / frame_floats)));
  std::vector<float> block(per_block * frame_floats);
  for (uint32_t first = 0; first < d.num_frames(); first += per_block) {
    const uint32_t count = std::min(per_block, d.num_frames() - first);
    if (ddc::Status s = d.DecodeFrames(first, count, block.data()); !s.ok()) return s;
  }
  return ddc::OkStatus();
}

// "84 polygons, 94 texture coordinates, RGBA colours, 2 groups, 2 materials (tube.mtl)", or
// "none stored".
std::string AttributeSummary(const ddc::MeshAttributes& a) {
  std::string out;
  auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (!a.polygon_sizes.empty()) add(std::to_string(a.polygon_sizes.size()) + " polygons");
  if (!a.texcoords.empty()) add(std::to_string(a.texcoords.size() / 2) + " texture coordinates");
  if (a.color_channels != 0) add(a.color_channels == 4 ? "RGBA colours" : "RGB colours");
  if (!a.group_names.empty()) add(std::to_string(a.group_names.size()) + " groups");
  if (!a.material_names.empty()) add(std::to_string(a.material_names.size()) + " materials");
  if (!a.material_library.empty()) {
    add("material library " + ddc::cli::DisplayText(a.material_library));
  }
  return out.empty() ? "none stored" : out;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "ddinfo: prints the header of a .ddm stream, the encoder options stored in it, and the\n"
      "size of each chunk in bytes and bits per frame and vertex (bpfv). The container's\n"
      "checksums are verified; payloads are decoded only with --verify."};
  app.footer(
      "Examples:\n"
      "  ddinfo anim.ddm\n"
      "  ddinfo anim.ddm --json --verify\n"
      "  ddenc frames/ -o - | ddinfo -              # - reads the stream from stdin");
  std::string input;
  bool json = false;
  bool verify = false;
  app.add_option("IN", input, ".ddm stream, or - for stdin")->required();
  app.add_flag("--json", json, "print one JSON object");
  app.add_flag("--verify", verify, "also decode the whole stream (slower; proves it decodes)");
  ddc::cli::DecodeLimitOptions limit_options;  // --verify only: inspecting sizes nothing
  ddc::cli::AddDecodeLimitOptions(&app, &limit_options);
  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;

  const ddc::Result<std::vector<uint8_t>> bytes = ddc::cli::ReadFileOrStdin(input);
  if (!bytes.ok()) return ddc::cli::Fail(kTool, bytes.status(), Phase::kReadInput);
  const std::vector<uint8_t>& data = bytes.value();
  const ddc::Result<ddc::StreamLayout> layout = ddc::InspectStream(data.data(), data.size());
  if (!layout.ok()) return ddc::cli::Fail(kTool, layout.status(), Phase::kReadStream);
  const auto metadata = ddc::ReadStreamMetadata(data.data(), data.size());
  if (!metadata.ok()) return ddc::cli::Fail(kTool, metadata.status(), Phase::kReadStream);
  const auto names = ddc::ReadStreamFrameNames(data.data(), data.size());
  if (!names.ok()) return ddc::cli::Fail(kTool, names.status(), Phase::kReadStream);
  const auto times = ddc::ReadStreamFrameTimes(data.data(), data.size());
  if (!times.ok()) return ddc::cli::Fail(kTool, times.status(), Phase::kReadStream);
  double decode_seconds = 0;
  ddc::MeshAttributes attributes;
  if (verify) {
    const auto start = std::chrono::steady_clock::now();
    const ddc::Status decoded = VerifyDecodes(data, limit_options, &attributes);
    if (!decoded.ok())
      return ddc::cli::Fail(kTool, ddc::cli::WithLimitHint(decoded), Phase::kReadStream);
    decode_seconds = ddc::cli::SecondsSince(start);
  }

  const ddc::StreamLayout& l = layout.value();
  const ddc::StreamInfo& info = l.info;
  const double vertex_frames = double(info.num_vertices) * info.num_frames;
  auto bpfv = [&](uint64_t n) { return vertex_frames > 0 ? 8.0 * double(n) / vertex_frames : 0.0; };
  const std::vector<std::pair<std::string, std::string>>& options = metadata.value();
  const std::vector<std::string>& frame_names = names.value();
  const std::vector<double>& frame_times = times.value();

  if (json) {
    ddc::cli::Json j;
    j.BeginObject();
    j.String("file", input).Integer("bytes", l.total_bytes).Number("bpfv", bpfv(l.total_bytes));
    j.Integer("format_version", info.format_version);
    j.Integer("vertices", info.num_vertices).Integer("triangles", info.num_triangles);
    j.Integer("frames", info.num_frames).Integer("basis_size", info.basis_size);
    j.String("laplacian", ddc::LaplacianKindName(info.laplacian));
    j.String("order", ddc::OrderModeName(info.order));
    j.Bool("vertex_order_kept", info.vertex_order_kept);
    j.BeginObject("metadata");
    for (const auto& [key, value] : options) j.String(key, value);
    j.EndObject();
    j.BeginArray("frame_names");
    for (const std::string& n : frame_names) j.String(n);
    j.EndArray();
    j.BeginArray("frame_times");
    for (const double t : frame_times) j.Number(t);
    j.EndArray();
    j.BeginArray("chunks");
    j.BeginObject().String("name", "header").Integer("offset", 0).Integer("bytes", l.header_bytes);
    j.Number("bpfv", bpfv(l.header_bytes)).EndObject();
    for (const ddc::StreamChunk& c : l.chunks) {
      j.BeginObject().String("name", c.name).Integer("id", c.id).Bool("required", c.required);
      j.Integer("offset", c.offset).Integer("payload_bytes", c.payload_bytes);
      j.Integer("bytes", c.total_bytes).Number("bpfv", bpfv(c.total_bytes)).EndObject();
    }
    if (l.unknown_chunk_bytes > 0) {
      j.BeginObject().String("name", "unknown").Integer("bytes", l.unknown_chunk_bytes);
      j.Number("bpfv", bpfv(l.unknown_chunk_bytes)).EndObject();
    }
    j.BeginObject().String("name", "end").Integer("offset", l.total_bytes - l.end_chunk_bytes);
    j.Integer("bytes", l.end_chunk_bytes).Number("bpfv", bpfv(l.end_chunk_bytes)).EndObject();
    j.EndArray();
    if (verify) {
      j.Bool("decoded", true).Number("decode_seconds", decode_seconds);
      j.BeginObject("attributes");
      j.Integer("polygons", attributes.polygon_sizes.size());
      j.Integer("texcoords", attributes.texcoords.size() / 2);
      j.Integer("color_channels", attributes.color_channels);
      j.Integer("groups", attributes.group_names.size());
      j.Integer("materials", attributes.material_names.size());
      j.String("material_library", attributes.material_library);
      j.EndObject();
    }
    j.EndObject();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }

  std::printf("%s: %" PRIu64 " bytes, %.4f bpfv, format version %u\n", input.c_str(), l.total_bytes,
              bpfv(l.total_bytes), info.format_version);
  std::printf(
      "  vertices %u, triangles %u, frames %u, basis size %u, laplacian %s, order kept: %s\n",
      info.num_vertices, info.num_triangles, info.num_frames, info.basis_size,
      ddc::LaplacianKindName(info.laplacian), ddc::OrderModeName(info.order));
  if (!options.empty()) {
    std::printf("  stored metadata:\n");
    for (const auto& [key, value] : options) {
      std::printf("    %-26s %s\n", ddc::cli::DisplayText(key).c_str(),
                  ddc::cli::DisplayText(value).c_str());
    }
  }
  if (!frame_names.empty()) {
    std::printf("  frame names: %s ... %s\n", ddc::cli::DisplayText(frame_names.front()).c_str(),
                ddc::cli::DisplayText(frame_names.back()).c_str());
  } else {
    std::printf("  frame names: none stored\n");
  }
  if (frame_times.size() > 1) {
    // The mean rate: exact for the uniform times most inputs have.
    const double span = frame_times.back() - frame_times.front();
    std::printf("  frame times: %.6g s ... %.6g s, %.6g fps on average\n", frame_times.front(),
                frame_times.back(), double(frame_times.size() - 1) / span);
  } else if (frame_times.size() == 1) {
    std::printf("  frame times: %.6g s\n", frame_times.front());
  } else {
    std::printf("  frame times: none stored\n");
  }
  std::printf("  %-14s %10s %10s %10s %9s\n", "chunk", "offset", "payload", "bytes", "bpfv");
  std::printf("  %-14s %10d %10s %10" PRIu64 " %9.4f\n", "header", 0, "-", l.header_bytes,
              bpfv(l.header_bytes));
  for (const ddc::StreamChunk& c : l.chunks) {
    std::printf("  %-14s %10" PRIu64 " %10" PRIu64 " %10" PRIu64 " %9.4f\n", c.name.c_str(),
                c.offset, c.payload_bytes, c.total_bytes, bpfv(c.total_bytes));
  }
  if (l.unknown_chunk_bytes > 0) {
    std::printf("  %-14s %10s %10s %10" PRIu64 " %9.4f\n", "unknown", "-", "-",
                l.unknown_chunk_bytes, bpfv(l.unknown_chunk_bytes));
  }
  std::printf("  %-14s %10" PRIu64 " %10s %10" PRIu64 " %9.4f\n", "end",
              l.total_bytes - l.end_chunk_bytes, "-", l.end_chunk_bytes, bpfv(l.end_chunk_bytes));
  if (verify) std::printf("  attributes: %s\n", AttributeSummary(attributes).c_str());
  std::printf(
      "  container verified (checksums)%s\n",
      verify ? (", decoded in " + std::to_string(decode_seconds).substr(0, 5) + " s").c_str() : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
