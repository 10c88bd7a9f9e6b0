// SPDX-License-Identifier: Apache-2.0
// Baseline: CODDYAC-style coding (Váša & Skala, "CODDYAC: Connectivity Driven Dynamic Mesh
// Compression", 3DTV 2007) built from ddcodec's own parts, so that it differs from ddcodec
// only in how the PCA coefficients are coded:
//   connectivity  connectivity::EncodeConnectivity (keep order), as ddcodec
//   PCA           pca::ComputePca, r explicit; mean and basis by pca::EncodeBasis, as ddcodec
//   coefficients  C (V x r, against the dequantized basis) quantized with one uniform step
//                 h = bbox diagonal of frame 0 x 2^-coef_bits (ddcodec's delta_bits
//                 convention), then predicted vertex by vertex in a traversal of the
//                 connectivity: a vertex reached across an edge (a, b) of a coded triangle
//                 (a, b, c) is predicted by the parallelogram a + b - c (in integers, on all
//                 r columns); the first vertices of a component by the mean of the coded
//                 vertices of their face, or the previously coded vertex. Residuals are coded
//                 column by column with ddcodec's adaptive integer coder
//                 (codec::EncodeIntegerColumns).
// The reconstruction is T' = 1 mean^T + (h Cq) B^T. The program also decodes what it wrote
// (connectivity, basis, residuals; traversal from the decoded connectivity) and compares.
//   coddyac DIR --basis-size 55 [--basis-bits 16] [--coef-bits 11]
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "bench/baselines/bench_common.h"
#include "bitstream/byte_io.h"
#include "codec/integer_columns_decoder.h"
#include "codec/integer_columns_encoder.h"
#include "codec/integer_columns_shared.h"
#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_encoder.h"
#include "laplacian/mesh_topology.h"
#include "pca/basis_decoder.h"
#include "pca/basis_encoder.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"

namespace {

using ddc::laplacian::MeshTopology;
constexpr uint32_t kNone = MeshTopology::kNone;
constexpr uint64_t kHeaderBytes =
    56;  // V, F, r, bits, steps, mean origin: what a container would hold

// One vertex in coding order and its predictor: parallelogram ref[0] + ref[1] - ref[2], or
// the floor of the mean of ref[0 .. count) (count 0: zero).
struct Step {
  uint32_t vertex = 0;
  bool parallelogram = false;
  uint8_t count = 0;
  uint32_t ref[3] = {0, 0, 0};
};

// The traversal, from the connectivity alone (encoder and decoder run it identically):
// faces in input order seed a breadth-first walk over edge-adjacent faces; a vertex is coded
// when first reached; vertices in no face come last.
std::vector<Step> Traverse(const MeshTopology& topology) {
  const uint32_t V = topology.num_vertices();
  const uint32_t num_faces = topology.num_faces();
  const std::vector<uint32_t>& faces = topology.faces();
  const std::vector<uint32_t>& face_edges = topology.face_edges();
  // Faces of each edge (CSR).
  std::vector<uint32_t> offsets(topology.num_edges() + 1, 0);
  for (uint32_t e : face_edges) ++offsets[e + 1];
  for (size_t e = 0; e + 1 < offsets.size(); ++e) offsets[e + 1] += offsets[e];
  std::vector<uint32_t> edge_faces(face_edges.size());
  std::vector<uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (uint32_t i = 0; i < face_edges.size(); ++i) edge_faces[fill[face_edges[i]]++] = i / 3;

  std::vector<Step> steps;
  steps.reserve(V);
  std::vector<uint8_t> vertex_done(V, 0), face_done(num_faces, 0);
  uint32_t last = kNone;
  auto emit_mean = [&](uint32_t v, const uint32_t* refs, int count) {
    Step s;
    s.vertex = v;
    if (count == 0 && last != kNone) {
      s.count = 1;
      s.ref[0] = last;
    } else {
      s.count = static_cast<uint8_t>(count);
      for (int i = 0; i < count; ++i) s.ref[i] = refs[i];
    }
    steps.push_back(s);
    vertex_done[v] = 1;
    last = v;
  };
  std::deque<uint32_t> queue;
  for (uint32_t f0 = 0; f0 < num_faces; ++f0) {
    if (face_done[f0]) continue;
    face_done[f0] = 1;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = faces[3 * size_t{f0} + k];
      if (vertex_done[v]) continue;
      uint32_t refs[3];
      int count = 0;
      for (int j = 0; j < 3; ++j) {
        const uint32_t u = faces[3 * size_t{f0} + j];
        if (vertex_done[u]) refs[count++] = u;
      }
      emit_mean(v, refs, count);
    }
    queue.push_back(f0);
    while (!queue.empty()) {
      const uint32_t f = queue.front();
      queue.pop_front();
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = faces[3 * size_t{f} + k];
        const uint32_t b = faces[3 * size_t{f} + (k + 1) % 3];
        const uint32_t c = faces[3 * size_t{f} + (k + 2) % 3];
        const uint32_t e = face_edges[3 * size_t{f} + k];
        for (uint32_t i = offsets[e]; i < offsets[e + 1]; ++i) {
          const uint32_t g = edge_faces[i];
          if (face_done[g]) continue;
          face_done[g] = 1;
          queue.push_back(g);
          uint32_t w = kNone;
          for (int j = 0; j < 3; ++j) {
            const uint32_t u = faces[3 * size_t{g} + j];
            if (u != a && u != b) w = u;
          }
          if (w == kNone || vertex_done[w]) continue;
          Step s;
          s.vertex = w;
          s.parallelogram = true;
          s.count = 3;
          s.ref[0] = a;
          s.ref[1] = b;
          s.ref[2] = c;
          steps.push_back(s);
          vertex_done[w] = 1;
          last = w;
        }
      }
    }
  }
  for (uint32_t v = 0; v < V; ++v) {
    if (!vertex_done[v]) emit_mean(v, nullptr, 0);
  }
  return steps;
}

int64_t FloorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

int64_t Predict(const Step& s, const Eigen::MatrixXi& values, Eigen::Index col) {
  if (s.parallelogram) {
    return int64_t{values(s.ref[0], col)} + values(s.ref[1], col) - values(s.ref[2], col);
  }
  if (s.count == 0) return 0;
  int64_t sum = 0;
  for (int i = 0; i < s.count; ++i) sum += values(s.ref[i], col);
  return FloorDiv(sum, s.count);
}

double FirstFrameDiagonal(const ddc::AnimatedMesh& animation) {
  Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>> frame(
      animation.frame(0), animation.num_vertices, 3);
  return (frame.colwise().maxCoeff() - frame.colwise().minCoeff()).cast<double>().norm();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"CODDYAC-style baseline: PCA + parallelogram-predicted coefficients"};
  std::string dir;
  uint32_t basis_size = 55;
  int basis_bits = 16;
  int coef_bits = 11;
  app.add_option("dir", dir, "animation folder")->required();
  app.add_option("--basis-size", basis_size, "r")->check(CLI::Range(1, 4096));
  app.add_option("--basis-bits", basis_bits)
      ->check(CLI::Range(ddc::pca::kMinBasisBits, ddc::pca::kMaxBasisBits));
  app.add_option("--coef-bits", coef_bits, "step = bbox diagonal * 2^-bits")
      ->check(CLI::Range(1, 30));
  CLI11_PARSE(app, argc, argv);

  ddc::AnimatedMesh original;
  if (!ddc::bench::ReadInput(dir, &original)) return 1;
  ddc::bench::RunReport report;
  report.method = "coddyac";
  report.params = "r=" + std::to_string(basis_size) + " basis_bits=" + std::to_string(basis_bits) +
                  " coef_bits=" + std::to_string(coef_bits);
  report.rss_input_kb = ddc::bench::PeakRssKb();
  const uint32_t F = original.num_frames;

  // ---- Encode.
  auto start = ddc::bench::Clock::now();
  auto connectivity =
      ddc::connectivity::EncodeConnectivity(original.num_vertices, original.triangles);
  if (!connectivity.ok()) return ddc::bench::Fail("connectivity", connectivity.status());
  auto trajectories = ddc::pca::BuildTrajectoryMatrix(original);
  if (!trajectories.ok()) return ddc::bench::Fail("trajectories", trajectories.status());
  const Eigen::MatrixXd& T = trajectories.value();
  ddc::pca::PcaOptions pca_options;
  pca_options.rank = ddc::pca::RankChoice::Explicit(
      static_cast<int>(std::min<Eigen::Index>(basis_size, std::min(T.rows(), T.cols()))));
  pca_options.compute_coefficients = false;  // projected below, on the dequantized basis
  auto pca = ddc::pca::ComputePca(T, pca_options);
  if (!pca.ok()) return ddc::bench::Fail("pca", pca.status());
  const double mean_step = ddc::pca::DefaultMeanStep(T, F);
  auto quantized_basis =
      ddc::pca::QuantizeBasis(pca.value().mean, pca.value().basis, basis_bits, mean_step);
  if (!quantized_basis.ok()) return ddc::bench::Fail("quantize basis", quantized_basis.status());
  ddc::bitstream::ByteWriter basis_out;
  auto basis_stats = ddc::pca::EncodeBasis(quantized_basis.value(), {}, &basis_out);
  if (!basis_stats.ok()) return ddc::bench::Fail("encode basis", basis_stats.status());
  const std::vector<uint8_t> basis_payload = basis_out.Take();
  auto coefficients = ddc::pca::ProjectOnBasis(T, ddc::pca::DequantizeMean(quantized_basis.value()),
                                               ddc::pca::DequantizeBasis(quantized_basis.value()));
  if (!coefficients.ok()) return ddc::bench::Fail("project", coefficients.status());
  const Eigen::MatrixXd& C = coefficients.value();
  const double step = FirstFrameDiagonal(original) * std::ldexp(1.0, -coef_bits);
  const double limit = ddc::codec::kMaxQuantizedMagnitude / 4;  // residuals stay in range
  Eigen::MatrixXi Cq(C.rows(), C.cols());
  for (Eigen::Index i = 0; i < C.size(); ++i) {
    const double q = std::round(C.data()[i] / step);
    if (!(std::fabs(q) <= limit)) {
      std::fprintf(stderr, "coefficient %g too large for step %g\n", C.data()[i], step);
      return 1;
    }
    Cq.data()[i] = static_cast<int>(q);
  }
  auto topology = ddc::laplacian::MeshTopology::Build(original.num_vertices, original.triangles);
  if (!topology.ok()) return ddc::bench::Fail("topology", topology.status());
  const std::vector<Step> steps = Traverse(topology.value());
  Eigen::MatrixXi residuals(Cq.rows(), Cq.cols());
  for (Eigen::Index col = 0; col < Cq.cols(); ++col) {
    for (size_t i = 0; i < steps.size(); ++i) {
      residuals(static_cast<Eigen::Index>(i), col) =
          static_cast<int>(Cq(steps[i].vertex, col) - Predict(steps[i], Cq, col));
    }
  }
  if (residuals.cwiseAbs().maxCoeff() > ddc::codec::kMaxQuantizedMagnitude) {
    std::fprintf(stderr, "residual out of range\n");
    return 1;
  }
  ddc::bitstream::ByteWriter residual_out;
  ddc::codec::EncodeIntegerColumns(residuals, ddc::codec::ColumnContexts::kPreviousColumn,
                                   &residual_out);
  const std::vector<uint8_t> residual_payload = residual_out.Take();
  report.encode_s = ddc::bench::SecondsSince(start);
  report.rss_encode_kb = ddc::bench::PeakRssKb();
  const std::vector<uint8_t>& connectivity_payload = connectivity.value().payload;
  report.bytes =
      kHeaderBytes + connectivity_payload.size() + basis_payload.size() + residual_payload.size();

  // ---- Decode.
  start = ddc::bench::Clock::now();
  auto decoded_connectivity = ddc::connectivity::DecodeConnectivity(connectivity_payload.data(),
                                                                    connectivity_payload.size());
  if (!decoded_connectivity.ok())
    return ddc::bench::Fail("decode connectivity", decoded_connectivity.status());
  ddc::bitstream::ByteReader basis_in(basis_payload.data(), basis_payload.size());
  const ddc::pca::BasisLayout layout = quantized_basis.value().layout;  // what the header carries
  auto decoded_basis = ddc::pca::DecodeBasis(&basis_in, layout);
  if (!decoded_basis.ok()) return ddc::bench::Fail("decode basis", decoded_basis.status());
  auto decoded_topology = ddc::laplacian::MeshTopology::Build(
      decoded_connectivity.value().num_vertices, decoded_connectivity.value().triangles);
  if (!decoded_topology.ok())
    return ddc::bench::Fail("decoded topology", decoded_topology.status());
  const std::vector<Step> decoded_steps = Traverse(decoded_topology.value());
  ddc::bitstream::ByteReader residual_in(residual_payload.data(), residual_payload.size());
  auto decoded_residuals = ddc::codec::DecodeIntegerColumns(
      &residual_in, Cq.rows(), Cq.cols(), ddc::codec::ColumnContexts::kPreviousColumn);
  if (!decoded_residuals.ok())
    return ddc::bench::Fail("decode residuals", decoded_residuals.status());
  Eigen::MatrixXi Cq_decoded(Cq.rows(), Cq.cols());
  for (Eigen::Index col = 0; col < Cq.cols(); ++col) {
    for (size_t i = 0; i < decoded_steps.size(); ++i) {
      const Step& s = decoded_steps[i];
      Cq_decoded(s.vertex, col) =
          static_cast<int>(decoded_residuals.value()(static_cast<Eigen::Index>(i), col) +
                           Predict(s, Cq_decoded, col));
    }
  }
  const Eigen::MatrixXd reconstruction = ddc::pca::ReconstructTrajectories(
      ddc::pca::DequantizeMean(decoded_basis.value()),
      ddc::pca::DequantizeBasis(decoded_basis.value()), Cq_decoded.cast<double>() * step);
  auto positions = ddc::pca::TrajectoriesToPositions(reconstruction, F);
  if (!positions.ok()) return ddc::bench::Fail("positions", positions.status());
  ddc::AnimatedMesh decoded;
  decoded.num_vertices = decoded_connectivity.value().num_vertices;
  decoded.num_frames = F;
  decoded.triangles = decoded_connectivity.value().triangles;
  decoded.positions = std::move(positions).value();
  report.decode_s = ddc::bench::SecondsSince(start);
  report.rss_peak_kb = ddc::bench::PeakRssKb();
  if (Cq_decoded != Cq) {
    std::fprintf(stderr, "coefficients did not round-trip\n");
    return 1;
  }

  size_t parallelograms = 0;
  for (const Step& s : steps) parallelograms += s.parallelogram;
  const double vertex_frames = static_cast<double>(original.num_vertices) * F;
  const double to_bpfv = 8.0 / vertex_frames;
  report.extra = {{"basis_size", static_cast<double>(Cq.cols())},
                  {"step", step},
                  {"connectivity_bpfv", connectivity_payload.size() * to_bpfv},
                  {"mean_bpfv", basis_stats.value().mean_bytes * to_bpfv},
                  {"basis_bpfv", basis_stats.value().basis_bytes * to_bpfv},
                  {"coefficients_bpfv", residual_payload.size() * to_bpfv},
                  {"parallelogram_fraction", static_cast<double>(parallelograms) / steps.size()}};
  return ddc::bench::CompareAndPrint(original, decoded, report);
}
