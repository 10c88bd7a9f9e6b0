// SPDX-License-Identifier: Apache-2.0
// Baseline: Draco on every frame separately, as a user of draco_encoder would compress an
// animation (one .drc per frame). Uses the library behind Debian's draco_encoder/draco_decoder
// with the tool's settings (speed = 10 - compression level for encoding and decoding,
// position quantization = qp bits), so each frame's bytes are what `draco_encoder -qp QP
// -cl CL` writes for it (that tool also merges coincident vertices when it reads an OBJ; the
// mesh is handed over here exactly as read, so no vertex is merged).
//
// Draco renumbers vertices (Edgebreaker traversal order). To compare with the input, the mesh
// is also encoded once as a probe (never counted) whose single attribute holds the input vertex
// index instead of the position (the trick of connectivity/draco_bridge_encoder.cc); the
// numbering depends on the connectivity only, and every frame's decoded face list is checked
// to equal the probe's, which proves the same numbering, so the probe's indices map decoded
// points back to input vertices. A per-frame check that no coordinate is off by more than half
// of Draco's quantization step guards the mapping further.
//   draco_frames DIR --qp 11 [--cl 10]
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/core/encoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/baselines/bench_common.h"

namespace {

using ddc::AnimatedMesh;

// The mesh with one POSITION attribute: float32 x, y, z (what is encoded), or, for the probe,
// one int32 per point holding the input vertex index. The probe must have the same single
// attribute: with a second attribute Draco's decoder numbers points by another rule.
std::unique_ptr<draco::Mesh> BuildMesh(const AnimatedMesh& animation, bool probe) {
  auto mesh = std::make_unique<draco::Mesh>();
  const uint32_t num_points = animation.num_vertices;
  const size_t num_faces = animation.num_triangles();
  mesh->set_num_points(num_points);
  mesh->SetNumFaces(num_faces);
  for (size_t f = 0; f < num_faces; ++f) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(animation.triangles[3 * f + k]);
    mesh->SetFace(draco::FaceIndex(static_cast<uint32_t>(f)), face);
  }
  draco::GeometryAttribute position;
  if (probe) {
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 1, draco::DT_INT32, false,
                  sizeof(int32_t), 0);
  } else {
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
                  3 * sizeof(float), 0);
  }
  const int id = mesh->AddAttribute(position, /*identity_mapping=*/true, num_points);
  if (probe) {
    for (uint32_t v = 0; v < num_points; ++v) {
      const int32_t value = static_cast<int32_t>(v);
      mesh->attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v), &value);
    }
  }
  return mesh;
}

void SetPositions(const AnimatedMesh& animation, uint32_t f, draco::Mesh* mesh) {
  draco::PointAttribute* att = mesh->attribute(0);
  const float* p = animation.frame(f);
  for (uint32_t v = 0; v < animation.num_vertices; ++v) {
    att->SetAttributeValue(draco::AttributeValueIndex(v), p + 3 * size_t{v});
  }
}

std::vector<uint32_t> FacesOf(const draco::Mesh& mesh) {
  std::vector<uint32_t> faces(size_t{mesh.num_faces()} * 3);
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) faces[3 * size_t{f} + k] = face[k].value();
  }
  return faces;
}

std::unique_ptr<draco::Mesh> Decode(const draco::EncoderBuffer& buffer) {
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) return nullptr;
  return std::move(decoded).value();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Draco per frame: encode, decode and compare an animation folder"};
  std::string dir;
  int qp = 11;
  int cl = 10;
  app.add_option("dir", dir, "animation folder")->required();
  app.add_option("--qp", qp, "position quantization bits (draco_encoder -qp)")
      ->check(CLI::Range(1, 30));
  app.add_option("--cl", cl, "compression level 0..10 (draco_encoder -cl)")
      ->check(CLI::Range(0, 10));
  CLI11_PARSE(app, argc, argv);

  AnimatedMesh original;
  if (!ddc::bench::ReadInput(dir, &original)) return 1;
  ddc::bench::RunReport report;
  report.method = "draco";
  report.params = "qp=" + std::to_string(qp) + " cl=" + std::to_string(cl);
  report.rss_input_kb = ddc::bench::PeakRssKb();
  const int speed = 10 - cl;
  draco::Encoder encoder;
  encoder.SetSpeedOptions(speed, speed);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);

  // The probe: decoded point -> input vertex.
  const uint32_t num_vertices = original.num_vertices;
  const auto probe_mesh = BuildMesh(original, /*probe=*/true);
  draco::EncoderBuffer probe_buffer;
  const draco::Status probe_status = encoder.EncodeMeshToBuffer(*probe_mesh, &probe_buffer);
  if (!probe_status.ok()) {
    std::fprintf(stderr, "draco probe encode: %s\n", probe_status.error_msg());
    return 1;
  }
  const auto probe_decoded = Decode(probe_buffer);
  if (probe_decoded == nullptr) {
    std::fprintf(stderr, "draco probe decode failed\n");
    return 1;
  }
  const std::vector<uint32_t> probe_faces = FacesOf(*probe_decoded);
  const draco::PointAttribute* ids =
      probe_decoded->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (ids == nullptr || ids->num_components() != 1) {
    std::fprintf(stderr, "draco lost the probe attribute\n");
    return 1;
  }
  const uint32_t num_points = probe_decoded->num_points();
  std::vector<uint32_t> point_to_input(num_points);
  std::vector<uint8_t> covered(num_vertices, 0);
  for (uint32_t p = 0; p < num_points; ++p) {
    int32_t id = -1;
    ids->GetMappedValue(draco::PointIndex(p), &id);
    if (id < 0 || static_cast<uint32_t>(id) >= num_vertices) {
      std::fprintf(stderr, "draco probe: point %u has index %d\n", p, id);
      return 1;
    }
    point_to_input[p] = static_cast<uint32_t>(id);
    covered[static_cast<uint32_t>(id)] = 1;
  }
  const auto missing = static_cast<double>(std::count(covered.begin(), covered.end(), 0));

  // Every frame: encode, decode, renumber.
  auto mesh = BuildMesh(original, /*probe=*/false);
  AnimatedMesh decoded = original;  // triangles and sizes; positions overwritten below
  double worst_error_ratio = 0;     // max |error| per coordinate / (Draco's step / 2)
  double frame0_bytes = 0;
  for (uint32_t f = 0; f < original.num_frames; ++f) {
    SetPositions(original, f, mesh.get());
    draco::EncoderBuffer buffer;
    auto start = ddc::bench::Clock::now();
    const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer);
    report.encode_s += ddc::bench::SecondsSince(start);
    if (!status.ok()) {
      std::fprintf(stderr, "draco encode frame %u: %s\n", f, status.error_msg());
      return 1;
    }
    report.bytes += buffer.size();
    if (f == 0) frame0_bytes = static_cast<double>(buffer.size());
    start = ddc::bench::Clock::now();
    const auto frame = Decode(buffer);
    if (frame == nullptr) {
      std::fprintf(stderr, "draco decode frame %u failed\n", f);
      return 1;
    }
    const draco::PointAttribute* pos = frame->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    float* out = decoded.frame(f);
    for (uint32_t p = 0; p < frame->num_points() && p < num_points; ++p) {
      pos->GetMappedValue(draco::PointIndex(p), out + 3 * size_t{point_to_input[p]});
    }
    report.decode_s += ddc::bench::SecondsSince(start);
    if (frame->num_points() != num_points || FacesOf(*frame) != probe_faces) {
      const std::vector<uint32_t> faces = FacesOf(*frame);
      size_t first = 0;
      while (first < faces.size() && first < probe_faces.size() &&
             faces[first] == probe_faces[first])
        ++first;
      std::fprintf(stderr,
                   "draco numbered frame %u differently from the probe (points %u vs %u, faces %zu "
                   "vs %zu, first difference at %zu)\n",
                   f, frame->num_points(), num_points, faces.size() / 3, probe_faces.size() / 3,
                   first);
      return 1;
    }
    // Draco's quantization: one cube of side `range` (the largest extent), 2^qp - 1 steps.
    const float* in = original.frame(f);
    float lo[3] = {in[0], in[1], in[2]};
    float hi[3] = {in[0], in[1], in[2]};
    for (size_t i = 0; i < size_t{num_vertices} * 3; ++i) {
      lo[i % 3] = std::min(lo[i % 3], in[i]);
      hi[i % 3] = std::max(hi[i % 3], in[i]);
    }
    const double range = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double half_step = 0.5 * range / (std::ldexp(1.0, qp) - 1.0);
    // Draco dequantizes in float: allow a few ulps of the coordinates' magnitude on top.
    const double magnitude = std::max({std::fabs(lo[0]), std::fabs(lo[1]), std::fabs(lo[2]),
                                       std::fabs(hi[0]), std::fabs(hi[1]), std::fabs(hi[2])});
    const double allowed = 1.001 * half_step + 4.0 * FLT_EPSILON * magnitude;
    for (uint32_t v = 0; v < num_vertices; ++v) {
      if (!covered[v]) continue;
      for (int k = 0; k < 3; ++k) {
        const double e = std::fabs(double{out[3 * size_t{v} + k]} - in[3 * size_t{v} + k]);
        if (half_step > 0) worst_error_ratio = std::max(worst_error_ratio, e / half_step);
        if (e > allowed) {
          std::fprintf(stderr,
                       "draco frame %u vertex %u: error %g > half step %g: renumbering wrong?\n", f,
                       v, e, half_step);
          return 1;
        }
      }
    }
  }
  report.rss_encode_kb = report.rss_peak_kb = ddc::bench::PeakRssKb();
  // Vertices Draco does not return (referenced by no face it keeps) stay at the origin: the
  // metrics see them as lost. Reported so a dataset where this happens is noticed.
  for (uint32_t v = 0; v < num_vertices; ++v) {
    if (covered[v]) continue;
    for (uint32_t f = 0; f < original.num_frames; ++f) {
      std::fill(decoded.frame(f) + 3 * size_t{v}, decoded.frame(f) + 3 * size_t{v} + 3, 0.0f);
    }
  }
  report.extra = {{"missing_vertices", missing},
                  {"decoded_points", num_points},
                  {"frame0_bytes", frame0_bytes},
                  {"max_error_over_half_step", worst_error_ratio}};
  return ddc::bench::CompareAndPrint(original, decoded, report);
}
