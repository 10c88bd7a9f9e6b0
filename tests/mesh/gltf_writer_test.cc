// SPDX-License-Identifier: Apache-2.0
// WriteGltfAnimation: the .glb read back by hand (header, chunks, JSON with nlohmann-json,
// accessors by byte offset), the frames rebuilt from base + targets x weights as a viewer
// does in float32, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc::mesh {
namespace {

using nlohmann::json;
using test::TempDir;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

uint32_t Word(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes.at(at + i));
  return v;
}

// A .glb taken apart, checking the container rules of the glTF 2.0 spec on the way.
struct Glb {
  json gltf;
  std::string bin;

  static Glb Parse(const std::string& bytes) {
    Glb glb;
    EXPECT_GE(bytes.size(), 28u);
    EXPECT_EQ(Word(bytes, 0), 0x46546C67u);  // "glTF"
    EXPECT_EQ(Word(bytes, 4), 2u);
    EXPECT_EQ(Word(bytes, 8), bytes.size());
    const uint32_t json_length = Word(bytes, 12);
    EXPECT_EQ(Word(bytes, 16), 0x4E4F534Au);  // "JSON"
    EXPECT_EQ(json_length % 4, 0u);
    const std::string text = bytes.substr(20, json_length);
    const size_t end = text.find_last_of('}');
    for (size_t i = end + 1; i < text.size(); ++i) EXPECT_EQ(text[i], ' ') << "JSON padding";
    glb.gltf = json::parse(text);
    const size_t bin_at = 20 + size_t{json_length};
    const uint32_t bin_length = Word(bytes, bin_at);
    EXPECT_EQ(Word(bytes, bin_at + 4), 0x004E4942u);  // "BIN\0"
    EXPECT_EQ(bin_length % 4, 0u);
    EXPECT_EQ(bin_at + 8 + bin_length, bytes.size());
    glb.bin = bytes.substr(bin_at + 8, bin_length);
    return glb;
  }

  // The accessor's elements as raw 32-bit words (or 16-bit for UNSIGNED_SHORT), checking its
  // view's alignment and bounds.
  std::vector<uint32_t> Elements(int accessor) const {
    const json& a = gltf["accessors"][accessor];
    const json& view = gltf["bufferViews"][a["bufferView"].get<int>()];
    const size_t offset = view["byteOffset"].get<size_t>() + a.value("byteOffset", size_t{0});
    EXPECT_EQ(offset % 4, 0u);
    EXPECT_FALSE(view.contains("byteStride"));
    const int component = a["componentType"];
    const size_t size = component == 5123 ? 2 : 4;
    const std::string type = a["type"];
    const size_t per = type == "VEC3" ? 3 : 1;
    const size_t count = a["count"].get<size_t>() * per;
    EXPECT_EQ(view["byteLength"].get<size_t>(), count * size);
    std::vector<uint32_t> out(count);
    for (size_t i = 0; i < count; ++i) {
      const size_t at = offset + i * size;
      out[i] = size == 2 ? uint32_t{static_cast<unsigned char>(bin.at(at))} |
                               uint32_t{static_cast<unsigned char>(bin.at(at + 1))} << 8
                         : Word(bin, at);
    }
    return out;
  }

  std::vector<float> Floats(int accessor) const {
    EXPECT_EQ(gltf["accessors"][accessor]["componentType"], 5126);
    std::vector<uint32_t> words = Elements(accessor);
    std::vector<float> out(words.size());
    std::memcpy(out.data(), words.data(), words.size() * 4);
    return out;
  }
};

// Declared min/max equal the component-wise extremes of the data exactly.
void ExpectBounds(const Glb& glb, int accessor) {
  const std::vector<float> data = glb.Floats(accessor);
  const json& a = glb.gltf["accessors"][accessor];
  for (int c = 0; c < 3; ++c) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (size_t i = c; i < data.size(); i += 3)
      lo = std::min(lo, data[i]), hi = std::max(hi, data[i]);
    EXPECT_EQ(a["min"][c].get<double>(), lo) << "accessor " << accessor;
    EXPECT_EQ(a["max"][c].get<double>(), hi) << "accessor " << accessor;
  }
}

// Frame `key` as a viewer computes it at key time `key`: base + sum of weight x target, in
// float32. Checks against the animation: exact where frame f and frame 0 are within a factor 2
// (same sign), else within one ulp of the larger magnitude. Returns the exact count.
size_t CheckRebuiltFrames(const Glb& glb, const AnimatedMesh& anim) {
  const uint32_t targets = anim.num_frames - 1;
  const std::vector<float> base = glb.Floats(1);
  const std::vector<float> weights = glb.Floats(static_cast<int>(anim.num_frames) + 2);
  std::vector<std::vector<float>> target(targets);
  for (uint32_t t = 0; t < targets; ++t) target[t] = glb.Floats(static_cast<int>(t) + 2);
  size_t exact = 0;
  for (uint32_t key = 0; key < anim.num_frames; ++key) {
    for (size_t i = 0; i < base.size(); ++i) {
      float p = base[i];
      for (uint32_t t = 0; t < targets; ++t) p += weights[key * targets + t] * target[t][i];
      const float want = anim.frame(key)[i], b = anim.frame(0)[i];
      const bool sterbenz = (want >= 0) == (b >= 0) && std::fabs(want) <= 2 * std::fabs(b) &&
                            std::fabs(b) <= 2 * std::fabs(want);
      if (sterbenz) {
        if (p != want) {
          ADD_FAILURE() << "frame " << key << " coordinate " << i << ": " << p << " != " << want;
          return exact;
        }
      } else {
        const float big = std::max(std::fabs(want), std::fabs(b));
        const float ulp = std::nextafter(big, std::numeric_limits<float>::infinity()) - big;
        if (!(std::fabs(p - want) <= ulp)) {
          ADD_FAILURE() << "frame " << key << " coordinate " << i << ": " << p << " vs " << want
                        << " (frame 0: " << b << ")";
          return exact;
        }
      }
      exact += p == want;
    }
  }
  return exact;
}

AnimatedMesh Cloth(uint32_t frames) {
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = 9;
  return MakeProceduralAnimation(ProceduralKind::kCloth, options).value();
}

TEST(GltfWriterTest, StructureAccessorsAndAnimation) {
  TempDir dir;
  const AnimatedMesh anim = Cloth(7);
  GltfWriteOptions options;
  options.fps = 24;
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("a.glb"), options).ok());
  const Glb glb = Glb::Parse(ReadBytes(dir.Sub("a.glb")));
  const json& g = glb.gltf;
  EXPECT_EQ(g["asset"]["version"], "2.0");
  ASSERT_EQ(g["meshes"].size(), 1u);
  ASSERT_EQ(g["meshes"][0]["primitives"].size(), 1u);
  const json& primitive = g["meshes"][0]["primitives"][0];
  EXPECT_EQ(primitive["mode"], 4);
  EXPECT_EQ(g["buffers"][0]["byteLength"].get<size_t>(), glb.bin.size());
  // Indices: UNSIGNED_SHORT below 65536 vertices, the triangles as given.
  EXPECT_EQ(g["accessors"][primitive["indices"].get<int>()]["componentType"], 5123);
  EXPECT_EQ(glb.Elements(primitive["indices"]), anim.triangles);
  // POSITION is frame 0, bit for bit.
  ASSERT_EQ(primitive["attributes"]["POSITION"], 1);
  const std::vector<float> base = glb.Floats(1);
  EXPECT_EQ(std::memcmp(base.data(), anim.frame(0), base.size() * 4), 0);
  ExpectBounds(glb, 1);
  ASSERT_EQ(primitive["targets"].size(), anim.num_frames - 1);
  for (uint32_t t = 0; t + 1 < anim.num_frames; ++t) {
    ASSERT_EQ(primitive["targets"][t]["POSITION"], t + 2);
    ExpectBounds(glb, static_cast<int>(t) + 2);
  }
  EXPECT_EQ(g["meshes"][0]["weights"], json(std::vector<int>(anim.num_frames - 1, 0)));
  // One LINEAR weights channel on the mesh's node; times f / fps; one-hot weights.
  ASSERT_EQ(g["animations"].size(), 1u);
  const json& animation = g["animations"][0];
  EXPECT_EQ(animation["channels"][0]["target"]["path"], "weights");
  EXPECT_EQ(g["nodes"][animation["channels"][0]["target"]["node"].get<int>()]["mesh"], 0);
  const json& sampler = animation["samplers"][animation["channels"][0]["sampler"].get<int>()];
  EXPECT_EQ(sampler["interpolation"], "LINEAR");
  const std::vector<float> times = glb.Floats(sampler["input"]);
  ASSERT_EQ(times.size(), anim.num_frames);
  for (uint32_t f = 0; f < anim.num_frames; ++f) EXPECT_EQ(times[f], static_cast<float>(f / 24.0));
  EXPECT_EQ(g["accessors"][sampler["input"].get<int>()]["min"][0].get<double>(), 0.0);
  EXPECT_EQ(g["accessors"][sampler["input"].get<int>()]["max"][0].get<double>(), times.back());
  const std::vector<float> weights = glb.Floats(sampler["output"]);
  ASSERT_EQ(weights.size(), size_t{anim.num_frames} * (anim.num_frames - 1));
  for (uint32_t key = 0; key < anim.num_frames; ++key) {
    for (uint32_t t = 0; t + 1 < anim.num_frames; ++t) {
      EXPECT_EQ(weights[key * (anim.num_frames - 1) + t], key == t + 1 ? 1.0f : 0.0f);
    }
  }
  EXPECT_GT(CheckRebuiltFrames(glb, anim), 0u);
}

// Frame times become the key times: as given when the first is >= 0 (the animation's own,
// or the options' for the producer overload), moved to start at 0 when it is negative; an
// explicit fps wins over them.
TEST(GltfWriterTest, FrameTimesAreTheKeyTimes) {
  TempDir dir;
  AnimatedMesh anim = Cloth(3);
  const auto key_times = [&](const std::string& name) {
    const Glb glb = Glb::Parse(ReadBytes(dir.Sub(name)));
    const json& sampler = glb.gltf["animations"][0]["samplers"][0];
    const json& accessor = glb.gltf["accessors"][sampler["input"].get<int>()];
    const std::vector<float> times = glb.Floats(sampler["input"]);
    EXPECT_EQ(accessor["min"][0].get<double>(), times.front());
    EXPECT_EQ(accessor["max"][0].get<double>(), times.back());
    return times;
  };
  anim.frame_times = {0.25, 0.5, 2.0};
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("own.glb")).ok());
  EXPECT_EQ(key_times("own.glb"), (std::vector<float>{0.25f, 0.5f, 2.0f}));
  anim.frame_times = {-1.0, 0.0, 0.5};
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("shifted.glb")).ok());
  EXPECT_EQ(key_times("shifted.glb"), (std::vector<float>{0.0f, 1.0f, 1.5f}));
  GltfWriteOptions options;
  options.fps = 10;
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("fps.glb"), options).ok());
  EXPECT_EQ(key_times("fps.glb"), (std::vector<float>{0.0f, 0.1f, 0.2f}));
  options = {};
  options.frame_times = {1.0, 3.0, 4.0};
  ASSERT_TRUE(WriteGltfAnimation(
                  anim.num_vertices, anim.num_frames, anim.triangles, {},
                  [&](uint32_t f, float* out) {
                    std::copy_n(anim.frame(f), anim.num_vertices * 3, out);
                    return OkStatus();
                  },
                  dir.Sub("produced.glb"), options)
                  .ok());
  EXPECT_EQ(key_times("produced.glb"), (std::vector<float>{1.0f, 3.0f, 4.0f}));
  anim.frame_times.clear();
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("default.glb")).ok());
  EXPECT_EQ(key_times("default.glb"),
            (std::vector<float>{0.0f, static_cast<float>(1 / 30.0), static_cast<float>(2 / 30.0)}));
}

// Coordinates of every magnitude and sign, frame 0 far from the others: the float32 rebuild
// bound of the header holds, and is exact in the Sterbenz range.
TEST(GltfWriterTest, RebuiltFramesWithinOneUlp) {
  AnimatedMesh anim;
  anim.num_vertices = 3000;
  anim.num_frames = 4;
  for (uint32_t v = 0; v + 2 < anim.num_vertices; v += 3) {
    anim.triangles.insert(anim.triangles.end(), {v, v + 1, v + 2});
  }
  uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
  };
  for (uint32_t i = 0; i < anim.num_vertices * 3 * anim.num_frames; ++i) {
    const double magnitude = std::pow(10.0, next() * 10 - 5);  // 1e-5 .. 1e5
    anim.positions.push_back(static_cast<float>((next() < 0.5 ? -1 : 1) * magnitude));
  }
  TempDir dir;
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("r.glb")).ok());
  const Glb glb = Glb::Parse(ReadBytes(dir.Sub("r.glb")));
  CheckRebuiltFrames(glb, anim);
  for (uint32_t t = 0; t < 3; ++t) ExpectBounds(glb, static_cast<int>(t) + 2);
}

TEST(GltfWriterTest, SingleFrameIsAStaticMesh) {
  TempDir dir;
  const AnimatedMesh anim = Cloth(1);
  ASSERT_TRUE(WriteGltfAnimation(anim, dir.Sub("s.glb")).ok());
  const Glb glb = Glb::Parse(ReadBytes(dir.Sub("s.glb")));
  EXPECT_FALSE(glb.gltf.contains("animations"));
  EXPECT_FALSE(glb.gltf["meshes"][0]["primitives"][0].contains("targets"));
  ExpectBounds(glb, 1);
}

TEST(GltfWriterTest, LargeMeshesUseUnsignedIntIndicesAndStreamFrames) {
  const uint32_t vertices = 70000, frames = 3;
  std::vector<uint32_t> triangles = {0, 1, vertices - 1};
  uint32_t produced = 0;
  const FrameProducer produce = [&](uint32_t f, float* positions) {
    EXPECT_EQ(f, produced++);
    for (uint32_t i = 0; i < vertices * 3; ++i) positions[i] = static_cast<float>(i % 7) + f;
    return OkStatus();
  };
  TempDir dir;
  ASSERT_TRUE(WriteGltfAnimation(vertices, frames, triangles, {}, produce, dir.Sub("l.glb")).ok());
  EXPECT_EQ(produced, frames);
  const Glb glb = Glb::Parse(ReadBytes(dir.Sub("l.glb")));
  EXPECT_EQ(glb.gltf["accessors"][0]["componentType"], 5125);
  EXPECT_EQ(glb.Elements(0), triangles);
  EXPECT_EQ(glb.gltf["accessors"][2]["min"], json({1.0, 1.0, 1.0}));
}

TEST(GltfWriterTest, RefusalsWriteNothing) {
  TempDir dir;
  const AnimatedMesh anim = Cloth(3);
  const std::string path = dir.Sub("x.glb");
  // Too many frames: refused before any frame is produced, naming the limit.
  const FrameProducer never = [](uint32_t, float*) {
    ADD_FAILURE() << "produced";
    return OkStatus();
  };
  Status s =
      WriteGltfAnimation(anim.num_vertices, kMaxGltfFrames + 1, anim.triangles, {}, never, path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("2048"), std::string::npos) << s.message();
  for (const double fps : {-1.0, std::nan(""), 1e300}) {
    GltfWriteOptions options;
    options.fps = fps;
    EXPECT_EQ(WriteGltfAnimation(anim, path, options).code(), StatusCode::kInvalidArgument) << fps;
  }
  // Frame times: one per frame, increasing, and still increasing in float32.
  for (const std::vector<double>& times :
       std::vector<std::vector<double>>{{0.0, 1.0}, {0.0, 2.0, 1.0}, {1.0, 1.0 + 1e-12, 2.0}}) {
    GltfWriteOptions options;
    options.frame_times = times;
    const Status refused = WriteGltfAnimation(anim, path, options);
    EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument) << refused.message();
  }
  // A failing producer, a NaN coordinate, a missing folder.
  const FrameProducer failing = [](uint32_t f, float* positions) {
    std::fill_n(positions, 3 * 100, 0.0f);
    return f == 2 ? Status(StatusCode::kCorruptData, "bad frame") : OkStatus();
  };
  EXPECT_EQ(WriteGltfAnimation(anim.num_vertices, 3, anim.triangles, {}, failing, path).code(),
            StatusCode::kCorruptData);
  AnimatedMesh nan = anim;
  nan.positions[nan.positions.size() - 1] = std::nanf("");
  EXPECT_EQ(WriteGltfAnimation(nan, path).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(WriteGltfAnimation(anim, dir.Sub("missing/x.glb")).code(), StatusCode::kIoError);
  EXPECT_TRUE(test::ListDir(dir.path()).empty());
  // An existing file is kept without overwrite, replaced with it.
  test::WriteFile(path, "old");
  s = WriteGltfAnimation(anim, path);
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("exists"), std::string::npos) << s.message();
  EXPECT_EQ(ReadBytes(path), "old");
  GltfWriteOptions overwrite;
  overwrite.overwrite = true;
  ASSERT_TRUE(WriteGltfAnimation(anim, path, overwrite).ok());
  EXPECT_EQ(ReadBytes(path).substr(0, 4), "glTF");
  EXPECT_EQ(test::ListDir(dir.path()), std::vector<std::string>{"x.glb"});
}

}  // namespace
}  // namespace ddc::mesh
