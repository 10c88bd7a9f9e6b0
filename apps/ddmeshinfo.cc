// SPDX-License-Identifier: Apache-2.0
// ddmeshinfo: reads an animation (a folder of OBJ/PLY/OFF frames, or one mesh file), prints
// what was read, and optionally writes it back in another format.
//   ddmeshinfo INPUT [--threads N] [--write OUT_DIR [--format ply] [--force]]
// The "positions hash" (FNV-1a 64 over the float32 bits, frame-major, then the triangle
// indices) is equal for two reads exactly when they hold the same data: it shows a
// write-and-read-back round trip is bit-exact.
// Exit status: the ddcodec tools' table (apps/README.md, docs/ERRORS.md).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/files.h"
#include "cli/run_main.h"
#include "cli/safe_output.h"
#include "ddcodec/animation_io.h"

namespace {

constexpr const char* kTool = "ddmeshinfo";
using ddc::cli::Phase;

uint64_t Fnv1a(uint64_t hash, const void* data, size_t size) {
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

int Main(int argc, char** argv) {
  CLI::App app{"Reads an animated mesh (folder of frames or one file) and reports what it holds."};
  std::string input;
  std::string write_dir;
  std::string format_name = "ply";
  bool force = false;
  ddc::ReadOptions read_options;
  app.add_option("INPUT", input, "folder of .obj/.ply/.off frames, or one mesh file")->required();
  app.add_option("--threads", read_options.threads, "reader/writer threads; 0 = all cores")
      ->capture_default_str();
  app.add_option("--write", write_dir, "also write the animation into this folder");
  app.add_option("--format", format_name, "format for --write: obj, ply, ply-ascii, ply-be, off")
      ->capture_default_str();
  app.add_flag("-f,--force", force, "let --write replace an existing non-empty folder");
  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;
  std::optional<ddc::MeshFormat> write_format;
  if (!write_dir.empty()) {  // refuse a bad --write before reading
    const ddc::Result<ddc::MeshFormat> format = ddc::ParseMeshFormat(format_name);
    if (!format.ok()) return ddc::cli::Fail(kTool, format.status(), Phase::kUsage);
    write_format = format.value();
    if (const ddc::Status s = ddc::cli::CheckOutputFolder(write_dir, force); !s.ok()) {
      return ddc::cli::Fail(kTool, s, Phase::kWriteOutput);
    }
  }

  const auto start = std::chrono::steady_clock::now();
  const ddc::Result<ddc::AnimationReadResult> read =
      ddc::cli::IsRegularFile(input) ? ddc::ReadMeshFile(input)
                                     : ddc::ReadAnimationFolder(input, read_options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!read.ok()) return ddc::cli::Fail(kTool, read.status(), Phase::kReadInput);
  const ddc::AnimatedMesh& a = read.value().animation;
  const ddc::MeshReport& r = read.value().report;

  float lo[3] = {a.positions[0], a.positions[1], a.positions[2]};
  float hi[3] = {lo[0], lo[1], lo[2]};
  for (uint32_t v = 0; v < a.num_vertices; ++v) {
    for (int k = 0; k < 3; ++k) {
      const float x = a.positions[size_t{v} * 3 + k];
      lo[k] = x < lo[k] ? x : lo[k];
      hi[k] = x > hi[k] ? x : hi[k];
    }
  }
  uint64_t hash = 0xcbf29ce484222325ull;
  hash = Fnv1a(hash, a.positions.data(), a.positions.size() * sizeof(float));
  hash = Fnv1a(hash, a.triangles.data(), a.triangles.size() * sizeof(uint32_t));

  std::printf("read %s: %s, %.1f MB in %.3f s (%.0f MB/s)\n", input.c_str(),
              ddc::MeshFormatName(r.format), r.bytes_read / 1e6, seconds,
              seconds > 0 ? r.bytes_read / 1e6 / seconds : 0.0);
  std::printf("  frames               %u (%s ... %s)\n", r.num_frames,
              a.frame_names.empty() ? "-" : a.frame_names.front().c_str(),
              a.frame_names.empty() ? "-" : a.frame_names.back().c_str());
  std::printf("  vertices             %u\n", r.num_vertices);
  std::printf("  triangles            %" PRIu64 " (from %" PRIu64 " faces, %" PRIu64
              " polygons split)\n",
              r.num_triangles, r.num_input_faces, r.num_polygons_split);
  std::printf("  components           %u\n", r.num_components);
  std::printf("  unreferenced verts   %u\n", r.num_unreferenced_vertices);
  std::printf("  degenerate triangles %" PRIu64 "\n", r.num_degenerate_triangles);
  std::printf("  edges                %" PRIu64 " (boundary %" PRIu64 ", non-manifold %" PRIu64
              ")\n",
              r.num_edges, r.num_boundary_edges, r.num_non_manifold_edges);
  std::printf("  frame 0 bounding box [%g %g %g] .. [%g %g %g]\n", lo[0], lo[1], lo[2], hi[0],
              hi[1], hi[2]);
  std::printf("  positions hash       %016" PRIx64 "\n", hash);

  if (write_format) {
    ddc::WriteOptions write_options;
    write_options.threads = read_options.threads;
    const ddc::Status written =
        ddc::cli::WriteFolderAtomically(write_dir, force, [&](const std::string& temp) {
          return ddc::WriteAnimationFolder(a, temp, *write_format, write_options);
        });
    if (!written.ok()) return ddc::cli::Fail(kTool, written, Phase::kWriteOutput);
    std::printf("wrote %s: %u frames as %s\n", write_dir.c_str(), a.num_frames,
                ddc::MeshFormatName(*write_format));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
