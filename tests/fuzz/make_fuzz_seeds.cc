// SPDX-License-Identifier: Apache-2.0
// Writes seed inputs for the fuzz targets from procedural animations (not a test):
//   make_fuzz_seeds OUT_DIR   ->  OUT_DIR/stream_decoder/, OUT_DIR/mesh_reader/, OUT_DIR/roundtrip/
// Every seed is small (tiny meshes, a few frames). The committed corpora under tests/fuzz/corpus/
// started from these and were then minimized from fuzzing runs (tests/fuzz/README.md).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"

namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.string().c_str());
    std::exit(1);
  }
}

std::vector<uint8_t> ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

ddc::AnimatedMesh Make(ddc::ProceduralKind kind, uint32_t frames, uint32_t resolution,
                       uint64_t seed) {
  ddc::ProceduralOptions options;
  options.frames = frames;
  options.resolution = resolution;
  options.seed = seed;
  ddc::Result<ddc::AnimatedMesh> m = ddc::MakeProceduralAnimation(kind, options);
  if (!m.ok()) {
    std::fprintf(stderr, "%s\n", m.status().ToString().c_str());
    std::exit(1);
  }
  return std::move(m).value();
}

constexpr ddc::ProceduralKind kKinds[4] = {ddc::ProceduralKind::kTube, ddc::ProceduralKind::kCloth,
                                           ddc::ProceduralKind::kTwoComponent,
                                           ddc::ProceduralKind::kSphere};

void StreamSeeds(const fs::path& dir) {
  // Every Laplacian kind, both vertex orders, all four shapes.
  for (int l = 0; l < 6; ++l) {
    const ddc::ProceduralKind kind = kKinds[l % 4];
    ddc::EncoderOptions options;
    options.laplacian = static_cast<ddc::LaplacianKind>(l);
    options.basis_size = 2 + l % 3;
    constexpr ddc::OrderMode kModes[] = {ddc::OrderMode::kAll, ddc::OrderMode::kVertices,
                                         ddc::OrderMode::kNone};
    options.keep_order = kModes[l % 3];
    options.threads = 1;
    ddc::Result<ddc::EncodedStream> s =
        ddc::Encode(Make(kind, 4 + l % 3, 3 + l % 2, 11 + l), options);
    if (!s.ok()) {
      std::fprintf(stderr, "%s\n", s.status().ToString().c_str());
      std::exit(1);
    }
    Write(dir / ("procedural_" + std::string(ddc::LaplacianKindName(options.laplacian)) + ".ddm"),
          s.value().bytes);
  }
}

void MeshSeeds(const fs::path& dir, const fs::path& scratch) {
  struct Format {
    ddc::MeshFormat format;
    uint8_t selector;  // byte 0 of the fuzz input: % 3 = OBJ, PLY, OFF
  };
  const Format formats[] = {{ddc::MeshFormat::kObj, 0},
                            {ddc::MeshFormat::kPlyAscii, 1},
                            {ddc::MeshFormat::kPlyBinaryLittleEndian, 1},
                            {ddc::MeshFormat::kPlyBinaryBigEndian, 1},
                            {ddc::MeshFormat::kOff, 2}};
  int n = 0;
  for (const Format& f : formats) {
    const ddc::AnimatedMesh m = Make(kKinds[n % 4], 2, 3, 5 + n);
    const fs::path a = scratch / "a", b = scratch / "b";
    if (!ddc::WriteMeshFile(m, 0, a.string(), f.format, true).ok() ||
        !ddc::WriteMeshFile(m, 1, b.string(), f.format, true).ok()) {
      std::fprintf(stderr, "cannot write a mesh file\n");
      std::exit(1);
    }
    const std::vector<uint8_t> frame0 = ReadAll(a), frame1 = ReadAll(b);
    // One file through the in-memory parser only; two frames through the folder reader too.
    std::vector<uint8_t> one{f.selector};
    one.insert(one.end(), frame0.begin(), frame0.end());
    std::vector<uint8_t> two{static_cast<uint8_t>(f.selector | 0x80)};
    two.insert(two.end(), frame0.begin(), frame0.end());
    for (char c : std::string("\n--\n")) two.push_back(static_cast<uint8_t>(c));
    two.insert(two.end(), frame1.begin(), frame1.end());
    const std::string name = ddc::MeshFormatName(f.format);
    Write(dir / (name + "_one_frame"), one);
    Write(dir / (name + "_two_frames"), two);
    ++n;
  }
}

void RoundTripSeeds(const fs::path& dir) {
  // Layout: roundtrip_fuzzer.cc. One seed per shape x Laplacian kind pair (6), full-rank fine
  // settings for some, and two with edits (moved and coincident vertices).
  for (int i = 0; i < 8; ++i) {
    const uint8_t kind = static_cast<uint8_t>(i % 4);
    const uint8_t laplacian = static_cast<uint8_t>(i % 6);
    const bool fine = i % 3 == 0;
    std::vector<uint8_t> seed = {
        static_cast<uint8_t>(kind | laplacian << 2),
        static_cast<uint8_t>(2 + (i % 2) * 0x10),  // 4 frames, resolution 3 or 4
        static_cast<uint8_t>(fine ? 255 : 3),      // full rank or r = 4
        static_cast<uint8_t>(fine ? 16 : 8),       // basis_bits 24 or 16
        static_cast<uint8_t>(fine ? 23 : 10),      // delta_bits 24 or 11
        6,                                         // weight_bits 10
        10,                                        // average_frame_bits 14
        static_cast<uint8_t>(i == 5 ? 1 : 0),      // vertex order dropped once
        static_cast<uint8_t>(i),
        0};
    if (i >= 6) {
      const uint8_t edits[] = {0, 3, 255, 40, 2, 5, 1, 6, 3, 7, 0, 200};
      seed.insert(seed.end(), std::begin(edits), std::end(edits));
    }
    Write(dir / ("seed_" + std::to_string(i)), seed);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* d : {"stream_decoder", "mesh_reader", "roundtrip", "scratch"})
    fs::create_directories(out / d);
  StreamSeeds(out / "stream_decoder");
  MeshSeeds(out / "mesh_reader", out / "scratch");
  RoundTripSeeds(out / "roundtrip");
  fs::remove_all(out / "scratch");
  return 0;
}
