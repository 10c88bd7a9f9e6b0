// SPDX-License-Identifier: Apache-2.0
#include "tests/codec/hostile_streams.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "bitstream/byte_io.h"
#include "bitstream/container_reader.h"
#include "bitstream/container_writer.h"
#include "bitstream/metadata_encoder.h"
#include "codec/anchors_encoder.h"
#include "codec/chunk_table_decoder.h"
#include "codec/integer_columns_encoder.h"
#include "codec/integer_columns_shared.h"
#include "codec/pipeline_shared.h"
#include "codec/stream_parameters_shared.h"
#include "connectivity/connectivity_encoder.h"
#include "connectivity/connectivity_shared.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"
#include "pca/basis_encoder.h"
#include "pca/basis_shared.h"

namespace ddc::test {
namespace {

// These helpers run outside GoogleTest too (the generator): fail loudly.
void Require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("hostile stream setup: " + what);
}

std::vector<StreamChunk>::iterator FindIt(std::vector<StreamChunk>& chunks, codec::ChunkId id) {
  for (auto it = chunks.begin(); it != chunks.end(); ++it) {
    if (it->id == static_cast<uint32_t>(id)) return it;
  }
  return chunks.end();
}

HostileStream WithParameters(const std::string& name, const std::string& message,
                             void (*patch)(codec::StreamParameters*)) {
  StreamParts s = SmallStreamParts();
  codec::StreamParameters p = s.Parameters();
  patch(&p);
  s.SetParameters(p);
  return {name, s.Bytes(), message};
}

// The frame_times value: a form byte, then float64 little-endian values (FORMAT.md).
std::string FrameTimesValue(uint8_t form, const std::vector<double>& values) {
  std::string value(1, static_cast<char>(form));
  for (const double v : values) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) value.push_back(static_cast<char>(bits >> (8 * i)));
  }
  return value;
}

HostileStream WithFrameTimes(const std::string& name, const std::string& message,
                             const std::string& value) {
  StreamParts s = SmallStreamParts();  // 4 frames
  s.SetFrameTimesValue(value);
  return {name, s.Bytes(), message};
}

HostileStream WithFrameNames(const std::string& name, const std::string& message,
                             const std::vector<std::string>& names) {
  StreamParts s = SmallStreamParts();
  s.SetFrameNames(names);
  return {name, s.Bytes(), message};
}

// Parameters at their bounds' edge (mean step 2^99, δ step 2^97) with the mean, the basis,
// every δ and the one anchor at their largest integers: every field is valid, the values
// dequantize to finite numbers (2^127), but mean + C·Bᵀ is about 3 · 2^127 > FLT_MAX.
HostileStream OverflowingFrames() {
  StreamParts s = SmallStreamParts();
  codec::StreamParameters p = s.Parameters();
  p.mean_step = std::ldexp(1.0, codec::kMaxMeanStepExponent);
  p.delta_step = std::ldexp(1.0, codec::kMaxDeltaStepExponent);
  p.num_anchors = 1;  // vertex 0: the tube is one connected component
  s.SetParameters(p);
  const Eigen::Index vertices = s.header.num_vertices, columns = s.header.basis_size;
  bitstream::ByteWriter deltas;
  codec::EncodeIntegerColumns(
      Eigen::MatrixXi::Constant(vertices, columns, codec::kMaxQuantizedMagnitude),
      codec::ColumnContexts::kPreviousColumn, &deltas);
  s.Find(codec::ChunkId::kDeltas)->payload = deltas.Take();
  s.Find(codec::ChunkId::kAnchors)->payload = codec::EncodeAnchors(
      {0}, Eigen::MatrixXi::Constant(1, columns, codec::kMaxQuantizedMagnitude));
  const uint32_t F = s.header.num_frames, r = s.header.basis_size;
  pca::QuantizedBasis q;
  q.layout = {F, r, p.basis_bits, p.mean_step, p.mean_origin};
  q.mean.assign(3 * size_t{F}, pca::kMaxMeanMagnitude);
  q.basis.assign(size_t{r} * 3 * F, pca::BasisScale(p.basis_bits));
  bitstream::ByteWriter basis;
  Require(pca::EncodeBasis(q, {}, &basis).ok(), "basis");
  s.Find(codec::ChunkId::kBasis)->payload = basis.Take();
  return {"overflowing-frames", s.Bytes(), "decoded coordinate is infinite"};
}

}  // namespace

StreamParts PartsOf(const std::vector<uint8_t>& bytes) {
  Result<bitstream::ContainerView> view =
      bitstream::ReadContainer(bytes.data(), bytes.size(), {}, codec::KnownChunkIds());
  Require(view.ok(), "container");
  StreamParts s;
  s.header = view.value().header;
  for (const bitstream::ChunkView& c : view.value().chunks) {
    s.chunks.push_back({c.id, c.flags, std::vector<uint8_t>(c.data, c.data + c.size)});
  }
  return s;
}

namespace {

// A vertex with more neighbours than a stream may hold (codec::kMaxVertexNeighbours), whose
// solve would take minutes: a strip of V vertices is encoded (V - 2 triangles, every degree
// at most 4), then its connectivity chunk is replaced by a fan around vertex 0 with as many
// triangles, so every other chunk still fits.
HostileStream BusyVertexStream() {
  const uint32_t V = codec::kMaxVertexNeighbours + 3;  // vertex 0 gets V - 1 neighbours
  AnimatedMesh strip;
  strip.num_vertices = V;
  strip.num_frames = 2;
  for (uint32_t f = 0; f < 2; ++f) {
    for (uint32_t v = 0; v < V; ++v) {
      const float x = static_cast<float>(v / 2), y = static_cast<float>(v % 2) * (1.0f + 0.1f * f);
      strip.positions.insert(strip.positions.end(),
                             {x, y, 0.01f * static_cast<float>(f * (v % 3))});
    }
  }
  std::vector<uint32_t> fan;
  for (uint32_t i = 0; i + 2 < V; ++i) {
    strip.triangles.insert(strip.triangles.end(), {i, i + 1, i + 2});
    fan.insert(fan.end(), {0, i + 1, i + 2});
  }
  EncoderOptions encoder;
  encoder.laplacian = LaplacianKind::kTutte;
  encoder.basis_size = 1;
  encoder.keep_order = OrderMode::kAll;  // the connectivity chunk below is of that mode
  encoder.threads = 1;
  Result<EncodedStream> encoded = Encode(strip, encoder);
  Require(encoded.ok(), "encode strip: " + encoded.status().ToString());
  StreamParts s = PartsOf(encoded.value().bytes);
  connectivity::ConnectivityOptions options;
  options.keep_order = connectivity::OrderMode::kAll;
  Result<connectivity::ConnectivityEncoding> connectivity =
      connectivity::EncodeConnectivity(V, fan, options);
  Require(connectivity.ok(), "fan connectivity: " + connectivity.status().ToString());
  s.Find(codec::ChunkId::kConnectivity)->payload = connectivity.value().payload;
  return {"busy-vertex", s.Bytes(), "neighbours, more than the 4096 a stream may hold"};
}

}  // namespace

std::vector<uint8_t> StreamParts::Bytes() const {
  bitstream::ContainerWriter writer(header);
  for (const StreamChunk& c : chunks)
    Require(writer.AddChunk(c.id, c.flags, c.payload).ok(), "chunk");
  return writer.Finish();
}

StreamChunk* StreamParts::Find(codec::ChunkId id) {
  const auto it = FindIt(chunks, id);
  return it == chunks.end() ? nullptr : &*it;
}

codec::StreamParameters StreamParts::Parameters() const {
  for (const StreamChunk& c : chunks) {
    if (c.id != static_cast<uint32_t>(codec::ChunkId::kParameters)) continue;
    Result<codec::StreamParameters> p =
        codec::ParseStreamParameters(c.payload.data(), c.payload.size(), LaplacianKind::kTutte,
                                     header.num_vertices, header.format_version);
    Require(p.ok(), "parameters: " + p.status().ToString());
    return p.value();
  }
  Require(false, "no parameters chunk");
  return {};
}

void StreamParts::SetParameters(const codec::StreamParameters& parameters) {
  Find(codec::ChunkId::kParameters)->payload = codec::SerializeStreamParameters(parameters);
}

void StreamParts::SetFrameNames(const std::vector<std::string>& names) {
  std::string joined;
  for (size_t f = 0; f < names.size(); ++f) joined += (f > 0 ? "\n" : "") + names[f];
  Find(codec::ChunkId::kMetadata)->payload = bitstream::EncodeMetadata({{"frame_names", joined}});
}

void StreamParts::SetFrameTimesValue(const std::string& value) {
  Find(codec::ChunkId::kMetadata)->payload = bitstream::EncodeMetadata({{"frame_times", value}});
}

namespace {

// SmallStreamParts's tube, changed by `decorate` (when given) before it is encoded.
StreamParts TubeStreamParts(uint32_t frames, void (*decorate)(AnimatedMesh*)) {
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = 3;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, options);
  Require(animation.ok(), "animation");
  if (decorate != nullptr) decorate(&animation.value());
  EncoderOptions encoder;
  encoder.laplacian = LaplacianKind::kTutte;
  encoder.basis_size = 2;
  encoder.threads = 1;
  Result<EncodedStream> encoded = Encode(animation.value(), encoder);
  Require(encoded.ok(), "encode: " + encoded.status().ToString());
  return PartsOf(encoded.value().bytes);
}

}  // namespace

StreamParts SmallStreamParts(uint32_t frames) { return TubeStreamParts(frames, nullptr); }

namespace {

// The order flags of the header and of the connectivity chunk (kVertices in SmallStreamParts)
// disagreeing or in a combination no encoder writes.
void AddOrderFlagStreams(std::vector<HostileStream>* out) {
  {
    StreamParts s = SmallStreamParts();
    s.header.flags &= ~codec::kHeaderFlagCoderFaceOrder;  // the header now says kAll
    out->push_back({"order-all-over-vertex-order", s.Bytes(), "header's order flags"});
  }
  {
    StreamParts s = SmallStreamParts();
    s.header.flags &= ~codec::kHeaderFlagVertexOrderKept;  // faces flag alone
    out->push_back({"order-faces-flag-alone", s.Bytes(), "without the vertex order"});
  }
  {
    StreamParts s = SmallStreamParts();
    std::vector<uint8_t>& payload = s.Find(codec::ChunkId::kConnectivity)->payload;
    Require(payload[0] & connectivity::kFlagDracoFaceOrder, "a vertex-order stream");
    payload[0] &= static_cast<uint8_t>(~connectivity::kFlagOrderPreserved);
    out->push_back({"connectivity-draco-order-flag-alone", s.Bytes(),
                    "Draco face order flag without the vertex order"});
  }
}

// The small tube with one kind of attribute, encoded; its attributes chunk's payload to patch.
StreamParts AttributeStreamParts(void (*decorate)(AnimatedMesh*)) {
  StreamParts parts = TubeStreamParts(4, decorate);
  Require(parts.Find(codec::ChunkId::kAttributes) != nullptr, "attributes chunk");
  return parts;
}

void AddColors(AnimatedMesh* m) {
  m->attributes.color_channels = 3;
  m->attributes.colors.assign(size_t{m->num_vertices} * 3, 0.5f);
}
void AddTexcoords(AnimatedMesh* m) {
  for (uint32_t v = 0; v < m->num_vertices; ++v) {
    m->attributes.texcoords.push_back(static_cast<float>(v) / static_cast<float>(m->num_vertices));
    m->attributes.texcoords.push_back(0.25f);
  }
  m->attributes.texcoord_indices = m->triangles;
}
void AddGroups(AnimatedMesh* m) {
  m->attributes.group_names = {"a", "b"};
  for (size_t t = 0; t < m->num_triangles(); ++t) m->attributes.face_groups.push_back(t % 2);
}

HostileStream WithAttributePayload(const std::string& name, const std::string& message,
                                   void (*decorate)(AnimatedMesh*),
                                   void (*patch)(std::vector<uint8_t>*)) {
  StreamParts s = AttributeStreamParts(decorate);
  patch(&s.Find(codec::ChunkId::kAttributes)->payload);
  return {name, s.Bytes(), message};
}

// Attributes chunks (format version 6) breaking docs/FORMAT.md's rules. Payload layouts:
// colours [4][channels][bits][coded], texture coordinates [2][N][bits][4 x f64][coded],
// groups [8][G][names][coded].
void AddAttributeStreams(std::vector<HostileStream>* out) {
  out->push_back(WithAttributePayload("attributes-unknown-content", "unknown or empty", &AddColors,
                                      [](std::vector<uint8_t>* p) { (*p)[0] |= 0x40; }));
  out->push_back(WithAttributePayload("attributes-colour-channels", "colour channels", &AddColors,
                                      [](std::vector<uint8_t>* p) { (*p)[1] = 5; }));
  out->push_back(WithAttributePayload("attributes-colour-bits", "colour bits", &AddColors,
                                      [](std::vector<uint8_t>* p) { (*p)[2] = 17; }));
  out->push_back(WithAttributePayload("attributes-trailing-byte", "range-coded", &AddColors,
                                      [](std::vector<uint8_t>* p) { p->push_back(0); }));
  out->push_back(WithAttributePayload("attributes-texcoord-count", "texture coordinate count",
                                      &AddTexcoords, [](std::vector<uint8_t>* p) { (*p)[1] = 0; }));
  out->push_back(WithAttributePayload("attributes-texcoord-bits", "texture coordinate bits",
                                      &AddTexcoords,
                                      [](std::vector<uint8_t>* p) { (*p)[2] = 25; }));
  out->push_back(WithAttributePayload("attributes-texcoord-step", "origin or step", &AddTexcoords,
                                      [](std::vector<uint8_t>* p) {
                                        // step_u (after N, bits, two origins) = -1.0
                                        const double minus_one = -1.0;
                                        std::memcpy(p->data() + 3 + 16, &minus_one, 8);
                                      }));
  out->push_back(WithAttributePayload("attributes-group-name", "control byte", &AddGroups,
                                      [](std::vector<uint8_t>* p) { (*p)[3] = '\n'; }));
  // Polygons announced where the encoder sent none: the coded block no longer parses as the
  // rules say (or flags make no fan), whichever the decoder meets first.
  out->push_back(WithAttributePayload("attributes-polygon-bit", "attributes chunk", &AddGroups,
                                      [](std::vector<uint8_t>* p) { (*p)[0] |= 1; }));
}

}  // namespace

std::vector<HostileStream> CorruptHostileStreams() {
  std::vector<HostileStream> out;
  {
    StreamParts s = SmallStreamParts();
    const auto basis = FindIt(s.chunks, codec::ChunkId::kBasis);
    s.chunks.insert(basis + 1, *basis);  // what a careless concatenation would do
    out.push_back({"duplicate-basis", s.Bytes(), "repeats chunk"});
  }
  {
    StreamParts s = SmallStreamParts();
    s.Find(codec::ChunkId::kDeltas)->flags = 0;
    out.push_back({"deltas-not-required", s.Bytes(), "required flag clear"});
  }
  {
    StreamParts s = SmallStreamParts();
    s.Find(codec::ChunkId::kMetadata)->flags = bitstream::kChunkRequired;
    out.push_back({"metadata-required", s.Bytes(), "required flag set"});
  }
  out.push_back(WithParameters("mean-step-1e35", "mean step",
                               [](codec::StreamParameters* p) { p->mean_step = 1e35; }));
  out.push_back(WithParameters("delta-step-1e200", "delta step",
                               [](codec::StreamParameters* p) { p->delta_step = 1e200; }));
  out.push_back(WithParameters("delta-step-1e-300", "delta step",
                               [](codec::StreamParameters* p) { p->delta_step = 1e-300; }));
  out.push_back(WithParameters("anchor-weight-1e200", "anchor weight",
                               [](codec::StreamParameters* p) { p->anchor_weight = 1e200; }));
  out.push_back(OverflowingFrames());
  {
    StreamParts s = SmallStreamParts();
    s.header.num_frames = 0;
    out.push_back({"zero-frames", s.Bytes(), "zero"});
  }
  out.push_back(WithFrameNames("name-dotdot", "starts with '.'", {"a", "b", "c", "../x"}));
  out.push_back(WithFrameNames("name-hidden", "starts with '.'", {".a", "b", "c", "d"}));
  out.push_back(WithFrameNames("name-slash", "holds '/'", {"a", "b", "c/d", "e"}));
  out.push_back(WithFrameNames("name-empty", "empty name", {"a", "", "c", "d"}));
  out.push_back(WithFrameNames("name-escape", "\\x1b]0;", {"a", "b", "c", "d\x1b]0;owned\x07"}));
  out.push_back(WithFrameNames("name-order", "natural order", {"a", "c", "b", "d"}));
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.push_back(WithFrameTimes("times-empty", "empty value", ""));
  out.push_back(WithFrameTimes("times-form", "unknown form 2", FrameTimesValue(2, {0, 1})));
  out.push_back(
      WithFrameTimes("times-partial", "whole float64s", FrameTimesValue(1, {0, 1, 2, 3}) + "x"));
  out.push_back(
      WithFrameTimes("times-count", "3 times for 4 frames", FrameTimesValue(1, {0, 1, 2})));
  out.push_back(WithFrameTimes("times-uniform-count", "expected start and step",
                               FrameTimesValue(0, {0, 1, 2})));
  out.push_back(
      WithFrameTimes("times-order", "times must increase", FrameTimesValue(1, {0, 2, 1, 3})));
  out.push_back(WithFrameTimes("times-nan", "not finite", FrameTimesValue(1, {0, nan, 2, 3})));
  out.push_back(WithFrameTimes("times-step", "times must increase", FrameTimesValue(0, {1, 0})));
  out.push_back(WithFrameTimes("times-overflow", "not finite", FrameTimesValue(0, {0, inf})));
  // A step below the start's precision: start + f * step does not increase.
  out.push_back(
      WithFrameTimes("times-tiny-step", "times must increase", FrameTimesValue(0, {1e6, 1e-12})));
  out.push_back(BusyVertexStream());
  AddOrderFlagStreams(&out);
  AddAttributeStreams(&out);
  return out;
}

std::vector<uint8_t> ManyFrameStream(uint32_t frames) {
  StreamParts s = SmallStreamParts();
  const codec::StreamParameters p = s.Parameters();
  s.header.num_frames = frames;
  pca::QuantizedBasis q;
  q.layout = {frames, s.header.basis_size, p.basis_bits, p.mean_step, p.mean_origin};
  q.mean.assign(3 * size_t{frames}, 0);
  q.basis.assign(size_t{s.header.basis_size} * 3 * frames, 0);
  bitstream::ByteWriter basis;
  Require(pca::EncodeBasis(q, {}, &basis).ok(), "basis");
  s.Find(codec::ChunkId::kBasis)->payload = basis.Take();
  s.chunks.erase(FindIt(s.chunks, codec::ChunkId::kMetadata));  // it names 4 frames
  return s.Bytes();
}

std::vector<uint8_t> HostileMetadataStream() {
  StreamParts s = SmallStreamParts();
  const std::string nul("key\0with NUL", 12);
  s.Find(codec::ChunkId::kMetadata)->payload = bitstream::EncodeMetadata({
      {"encoder", "ddcodec \x1b]0;owned\x07\x1b[2J"},
      {nul, std::string("value\0after NUL", 15)},
      {"latin1", "caf\xe9 \xff\xfe"},
      {"c1",
       "csi \xc2\x9b"
       "31m"},
      {"utf8", "na\xc3\xafve \xe2\x82\xac"},
      {"frame_names", "f0\nf1\nf2\nf3"},
  });
  return s.Bytes();
}

}  // namespace ddc::test
