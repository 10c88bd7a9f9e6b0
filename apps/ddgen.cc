// SPDX-License-Identifier: Apache-2.0
// ddgen: writes a procedural animation (ddcodec/procedural.h) as a folder of mesh files.
//   ddgen OUT_DIR --kind tube|cloth|two-component|sphere [--frames 60] [--resolution N]
//         [--seed S] [--format obj|ply|ply-ascii|ply-be|off] [--force]
// Exit status: the ddcodec tools' table (apps/README.md, docs/ERRORS.md).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <string>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/run_main.h"
#include "cli/safe_output.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"

namespace {

constexpr const char* kTool = "ddgen";
using ddc::cli::Phase;

int Main(int argc, char** argv) {
  CLI::App app{"Writes a procedural animated mesh (deterministic, seeded) as a folder of files."};
  std::string out_dir;
  std::string kind_name = "tube";
  std::string format_name = "obj";
  ddc::ProceduralOptions options;
  bool force = false;
  unsigned threads = 0;
  app.add_option("OUT_DIR", out_dir, "output folder (must not exist or be empty, unless --force)")
      ->required();
  app.add_option("--kind", kind_name, "tube, cloth, two-component or sphere")
      ->capture_default_str();
  app.add_option("--frames", options.frames, "number of frames (30 per second of motion)")
      ->capture_default_str();
  app.add_option("--resolution", options.resolution, "shape resolution; 0 = the kind's default")
      ->capture_default_str();
  app.add_option("--seed", options.seed, "seed of the surface detail and motion phases")
      ->capture_default_str();
  app.add_option("--format", format_name, "obj, ply (binary LE), ply-ascii, ply-be or off")
      ->capture_default_str();
  app.add_flag("-f,--force", force, "replace an existing non-empty OUT_DIR");
  app.add_option("--threads", threads, "writer threads; 0 = all cores")->capture_default_str();
  if (const int code = ddc::cli::ParseCommandLine(&app, kTool, argc, argv); code >= 0) return code;

  const ddc::Result<ddc::ProceduralKind> kind = ddc::ParseProceduralKind(kind_name);
  if (!kind.ok()) return ddc::cli::Fail(kTool, kind.status(), Phase::kUsage);
  const ddc::Result<ddc::MeshFormat> format = ddc::ParseMeshFormat(format_name);
  if (!format.ok()) return ddc::cli::Fail(kTool, format.status(), Phase::kUsage);
  if (const ddc::Status s = ddc::cli::CheckOutputFolder(out_dir, force); !s.ok()) {
    return ddc::cli::Fail(kTool, s, Phase::kWriteOutput);
  }
  const ddc::Result<ddc::AnimatedMesh> animation =
      ddc::MakeProceduralAnimation(kind.value(), options);
  if (!animation.ok()) return ddc::cli::Fail(kTool, animation.status(), Phase::kUsage);
  ddc::WriteOptions write_options;
  write_options.threads = threads;
  const ddc::Status written =
      ddc::cli::WriteFolderAtomically(out_dir, force, [&](const std::string& temp) {
        return ddc::WriteAnimationFolder(animation.value(), temp, format.value(), write_options);
      });
  if (!written.ok()) return ddc::cli::Fail(kTool, written, Phase::kWriteOutput);
  const ddc::AnimatedMesh& a = animation.value();
  std::printf("ddgen: wrote %s: %u frames of '%s' (seed %llu), %u vertices, %zu triangles, as %s\n",
              out_dir.c_str(), a.num_frames, ddc::ProceduralKindName(kind.value()),
              static_cast<unsigned long long>(options.seed), a.num_vertices, a.num_triangles(),
              ddc::MeshFormatName(format.value()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return ddc::cli::RunMain(kTool, Main, argc, argv); }
