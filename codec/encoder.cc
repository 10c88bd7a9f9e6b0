// SPDX-License-Identifier: Apache-2.0
// The encoder pipeline (thesis §4.2.2, §5.4, §6.3): connectivity, trajectory PCA, Laplacian,
// anchors, quantized δ-trajectories, all in one .ddm container.
#include "ddcodec/encoder.h"

#include <chrono>
#include <cmath>
#include <new>
#include <string>

#include "base/status_macros.h"
#include "bitstream/container_writer.h"
#include "bitstream/metadata_encoder.h"
#include "codec/anchor_selection_encoder.h"
#include "codec/anchored_solver_shared.h"
#include "codec/anchors_encoder.h"
#include "codec/average_frame_encoder.h"
#include "codec/chunk_ids_shared.h"
#include "codec/dd_weight_encoder.h"
#include "codec/delta_quantizer_encoder.h"
#include "codec/integer_columns_encoder.h"
#include "codec/pipeline_shared.h"
#include "codec/stream_parameters_shared.h"
#include "codec/stream_decoder.h"
#include "codec/stream_metadata_shared.h"
#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_encoder.h"
#include "laplacian/dd_fit.h"
#include "laplacian/mesh_topology.h"
#include "pca/basis_encoder.h"
#include "pca/basis_shared.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"
#include "pca/trajectory_rows.h"

namespace ddc {
namespace codec {
namespace {

using Clock = std::chrono::steady_clock;

class StageTimer {
 public:
  explicit StageTimer(EncodeStats* stats) : stats_(stats), start_(Clock::now()) {}
  void Lap(const char* name) {
    const auto now = Clock::now();
    stats_->timings.push_back({name, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }

 private:
  EncodeStats* stats_;
  Clock::time_point start_;
};

// Diagonal of the axis-aligned bounding box of frame 0, the unit of relative steps.
double FirstFrameDiagonal(const AnimatedMesh& animation) {
  Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>> frame(
      animation.frame(0), animation.num_vertices, 3);
  return (frame.colwise().maxCoeff() - frame.colwise().minCoeff()).cast<double>().norm();
}

// Per-vertex temporal mean of the trajectories (V x 3F) -> V x 3.
Eigen::MatrixXd AverageFrame(const pca::TrajectoryRows& trajectories) {
  const uint32_t num_frames = trajectories.num_frames();
  Eigen::MatrixXd average(trajectories.rows(), 3);
  pca::ForEachRowBlock(trajectories, 0, trajectories.rows(),
                       [&](Eigen::Index first, const Eigen::MatrixXd& block) {
                         for (int k = 0; k < 3; ++k) {
                           average.block(first, k, block.rows(), 1) =
                               block.middleCols(Eigen::Index{k} * num_frames, num_frames).rowwise().mean();
                         }
                       });
  return average;
}

void AddSection(EncodeStats* stats, const char* name, uint64_t bytes, double vertex_frames) {
  stats->sections.push_back({name, bytes, 8.0 * static_cast<double>(bytes) / vertex_frames});
}

struct LaplacianChoice {
  Eigen::SparseMatrix<double> L;
  std::vector<uint8_t> payload;  // kLaplacian chunk, empty for kinds that send nothing
  const char* section = nullptr;
};

Result<LaplacianChoice> ChooseLaplacian(const EncoderOptions& options,
                                        const laplacian::MeshTopology& topology,
                                        const Eigen::MatrixXd& coefficients,
                                        const Eigen::MatrixXd& average_frame, EncodeStats* stats) {
  LaplacianChoice choice;
  const auto weight_bits = static_cast<int32_t>(options.weight_bits);
  laplacian::DdFitOptions fit_options;
  fit_options.ridge = options.dd_ridge;
  switch (options.laplacian) {
    case LaplacianKind::kDd: {
      DDC_ASSIGN_OR_RETURN(laplacian::DdFit fit,
                           laplacian::FitSymmetricDd(topology, coefficients, fit_options));
      stats->dd_ridge_used = fit.ridge_used;
      const std::vector<int32_t> q = QuantizeWeights(fit.edge_weights, weight_bits);
      bitstream::ByteWriter out;
      DDC_RETURN_IF_ERROR(
          EncodeWeights(IncidentEdgesOf(topology), WeightLayout::kSymmetricPerEdge, weight_bits, q, &out));
      choice.payload = out.Take();
      choice.section = "weights";
      DDC_ASSIGN_OR_RETURN(choice.L, SymmetricLaplacianFromWeights(topology, q, weight_bits));
      return choice;
    }
    case LaplacianKind::kDdAsymmetric: {
      DDC_ASSIGN_OR_RETURN(laplacian::DdAsymmetricFit fit,
                           laplacian::FitAsymmetricDd(topology, coefficients, fit_options));
      const std::vector<int32_t> q = QuantizeWeights(fit.slot_weights, weight_bits);
      bitstream::ByteWriter out;
      DDC_RETURN_IF_ERROR(
          EncodeWeights(IncidentEdgesOf(topology), WeightLayout::kAsymmetricPerSlot, weight_bits, q, &out));
      choice.payload = out.Take();
      choice.section = "weights";
      DDC_ASSIGN_OR_RETURN(choice.L, AsymmetricLaplacianFromWeights(topology, q, weight_bits));
      return choice;
    }
    case LaplacianKind::kMeanValueAverage:
    case LaplacianKind::kCotanAverage: {
      bitstream::ByteWriter out;
      const Eigen::MatrixXd decoded = EncodeAverageFrame(
          topology, average_frame, static_cast<int32_t>(options.average_frame_bits), &out);
      choice.payload = out.Take();
      choice.section = "average_frame";
      DDC_ASSIGN_OR_RETURN(choice.L, GeometricLaplacian(options.laplacian, topology, decoded));
      return choice;
    }
    case LaplacianKind::kTutte:
    case LaplacianKind::kKirchhoff: {
      DDC_ASSIGN_OR_RETURN(choice.L, GeometricLaplacian(options.laplacian, topology, average_frame));
      return choice;
    }
  }
  return Status(StatusCode::kInvalidArgument, "unknown Laplacian kind");
}

Result<EncodedStream> EncodeImpl(const AnimatedMesh& input, const EncoderOptions& options) {
  DDC_RETURN_IF_ERROR(ValidateAnimation(input));
  DDC_RETURN_IF_ERROR(ValidateEncoderOptions(options));
  DDC_FAIL_IF(KindSendsWeights(options.laplacian) && options.weight_bits == 0, kInternal,
              "automatic weight bits must be resolved before EncodeImpl");
  EncodedStream result;
  EncodeStats& stats = result.stats;
  StageTimer timer(&stats);
  const uint32_t num_frames = input.num_frames;
  const double vertex_frames = static_cast<double>(input.num_vertices) * num_frames;

  // 1. Connectivity, and the mesh exactly as the decoder will rebuild it.
  connectivity::ConnectivityOptions connectivity_options;
  connectivity_options.keep_order = options.keep_vertex_order;
  DDC_ASSIGN_OR_RETURN(connectivity::ConnectivityEncoding connectivity,
                       connectivity::EncodeConnectivity(input.num_vertices, input.triangles,
                                                        connectivity_options));
  DDC_ASSIGN_OR_RETURN(connectivity::DecodedConnectivity view,
                       connectivity::DecodeConnectivity(connectivity.payload.data(),
                                                        connectivity.payload.size(), {}));
  // The mesh in the order the decoder will see it: the input itself when the order is kept,
  // otherwise the connectivity coder's order. Trajectories are gathered from the float input
  // in row blocks, never widened whole (V x 3F doubles would be twice the input again).
  const uint32_t num_vertices = input.num_vertices;
  const std::vector<uint32_t>& triangles = options.keep_vertex_order ? input.triangles : view.triangles;
  DDC_ASSIGN_OR_RETURN(const pca::TrajectoryRows trajectories,
                       pca::TrajectoryRows::OfAnimation(
                           input, options.keep_vertex_order ? std::vector<uint32_t>() : connectivity.vertex_order));
  timer.Lap("connectivity");

  // 2. PCA; the coefficients are taken against the *dequantized* basis, which is what the
  // decoder multiplies them with.
  pca::PcaOptions pca_options;
  pca_options.rank = options.basis_size > 0
                         ? pca::RankChoice::Explicit(static_cast<int>(options.basis_size))
                         : pca::RankChoice::TargetKg(options.target_pca_kg);
  pca_options.num_threads = static_cast<int>(options.threads);
  pca_options.compute_coefficients = false;  // projected below, on the dequantized basis
  DDC_ASSIGN_OR_RETURN(const pca::PcaResult pca_result, pca::ComputePca(trajectories, pca_options));
  const auto basis_size = static_cast<uint32_t>(pca_result.rank());
  DDC_FAIL_IF(basis_size == 0, kInvalidArgument, "the animation has no motion to encode (PCA rank 0)");
  const double mean_step = pca::DefaultMeanStep(trajectories);
  DDC_ASSIGN_OR_RETURN(const pca::QuantizedBasis quantized_basis,
                       pca::QuantizeBasis(pca_result.mean, pca_result.basis,
                                          static_cast<int>(options.basis_bits), mean_step));
  bitstream::ByteWriter basis_out;
  DDC_ASSIGN_OR_RETURN(const pca::BasisCodingStats basis_stats,
                       pca::EncodeBasis(quantized_basis, {}, &basis_out));
  const std::vector<uint8_t> basis_payload = basis_out.Take();
  const Eigen::VectorXd mean_hat = pca::DequantizeMean(quantized_basis);
  const Eigen::MatrixXd basis_hat = pca::DequantizeBasis(quantized_basis);
  DDC_ASSIGN_OR_RETURN(Eigen::MatrixXd coefficients, pca::ProjectOnBasis(trajectories, mean_hat, basis_hat));
  stats.basis_size = basis_size;
  stats.pca_kg = pca::KgErrorOfModel(trajectories, mean_hat, basis_hat, coefficients);
  timer.Lap("pca");

  // 3. Laplacian.
  DDC_ASSIGN_OR_RETURN(const laplacian::MeshTopology topology,
                       laplacian::MeshTopology::Build(num_vertices, triangles));
  const Eigen::MatrixXd average_frame = AverageFrame(trajectories);
  DDC_ASSIGN_OR_RETURN(LaplacianChoice laplacian_choice,
                       ChooseLaplacian(options, topology, coefficients, average_frame, &stats));
  timer.Lap("laplacian");

  // 4. Anchors: one per component first, then farthest points on the average frame.
  const uint32_t requested_anchors =
      options.anchor_count > 0 ? options.anchor_count : std::max(1u, num_vertices / 50);
  const std::vector<uint32_t> anchors = SelectAnchors(
      average_frame, topology.components(), topology.num_components(), requested_anchors);
  stats.anchor_count = static_cast<uint32_t>(anchors.size());
  stats.weight_bits = KindSendsWeights(options.laplacian) ? options.weight_bits : 0;
  stats.num_components = topology.num_components();

  // 5. δ-trajectories D = L·C with the decoder's L, one uniform step for every column: the
  // basis is orthonormal, so a step in coefficient space is the same step in trajectory
  // space for every column, and equal steps balance the distortion among them.
  const double step = options.delta_step > 0
                          ? options.delta_step
                          : FirstFrameDiagonal(input) * std::ldexp(1.0, -static_cast<int>(options.delta_bits));
  DDC_FAIL_IF(!(step > 0) || !std::isfinite(step), kInvalidArgument,
              "the first frame has no extent: give an absolute delta_step");
  stats.delta_step = step;
  Eigen::MatrixXd deltas = laplacian_choice.L * coefficients;
  Eigen::MatrixXd anchor_values(static_cast<Eigen::Index>(anchors.size()), coefficients.cols());
  for (size_t a = 0; a < anchors.size(); ++a) anchor_values.row(static_cast<Eigen::Index>(a)) = coefficients.row(anchors[a]);
  UniformDeltaQuantizer quantizer;
  DDC_ASSIGN_OR_RETURN(QuantizedDeltas quantized,
                       quantizer.Quantize({laplacian_choice.L, anchors, kAnchorWeight, step, deltas, anchor_values}));
  // The V x r matrices are done with; free them before the self-check decodes the stream.
  coefficients.resize(0, 0);
  deltas.resize(0, 0);
  timer.Lap("quantize");

  // 6. Chunks.
  bitstream::ByteWriter delta_out;
  EncodeIntegerColumns(quantized.deltas, ColumnContexts::kPreviousColumn, &delta_out);
  const std::vector<uint8_t> delta_payload = delta_out.Take();
  const std::vector<uint8_t> anchor_payload = EncodeAnchors(anchors, quantized.anchor_values);
  quantized = QuantizedDeltas();
  StreamParameters parameters;
  parameters.laplacian = options.laplacian;
  parameters.basis_bits = static_cast<uint8_t>(options.basis_bits);
  parameters.mean_step = mean_step;
  parameters.weight_bits = KindSendsWeights(options.laplacian) ? static_cast<uint8_t>(options.weight_bits) : 0;
  parameters.delta_step = step;
  parameters.anchor_weight = kAnchorWeight;
  parameters.num_anchors = static_cast<uint32_t>(anchors.size());
  const std::vector<uint8_t> parameter_payload = SerializeStreamParameters(parameters);
  const std::vector<uint8_t> metadata_payload =
      bitstream::EncodeMetadata(StreamMetadata(input.frame_names, options, stats));

  bitstream::ContainerHeader header;
  header.flags = HeaderFlags(options.laplacian, options.keep_vertex_order);
  header.num_vertices = num_vertices;
  header.num_triangles = static_cast<uint32_t>(triangles.size() / 3);
  header.num_frames = num_frames;
  header.basis_size = basis_size;
  bitstream::ContainerWriter writer(header);
  const uint32_t required = bitstream::kChunkRequired;
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kParameters), required, parameter_payload));
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kConnectivity), required, connectivity.payload));
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kBasis), required, basis_payload));
  if (!laplacian_choice.payload.empty()) {
    DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kLaplacian), required, laplacian_choice.payload));
  }
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kAnchors), required, anchor_payload));
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kDeltas), required, delta_payload));
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kMetadata), 0, metadata_payload));
  result.bytes = writer.Finish();
  timer.Lap("entropy_coding");

  AddSection(&stats, "connectivity", connectivity.payload.size(), vertex_frames);
  AddSection(&stats, "mean", basis_stats.mean_bytes, vertex_frames);
  AddSection(&stats, "basis", basis_payload.size() - basis_stats.mean_bytes, vertex_frames);
  if (laplacian_choice.section != nullptr) {
    AddSection(&stats, laplacian_choice.section, laplacian_choice.payload.size(), vertex_frames);
  }
  AddSection(&stats, "anchors", anchor_payload.size(), vertex_frames);
  AddSection(&stats, "deltas", delta_payload.size(), vertex_frames);
  AddSection(&stats, "metadata", metadata_payload.size(), vertex_frames);
  uint64_t payload_bytes = 0;
  for (const auto& s : stats.sections) payload_bytes += s.bytes;
  AddSection(&stats, "container", result.bytes.size() - payload_bytes, vertex_frames);
  // The decoder's view of the stream: proves it decodes, and measures what it reconstructs.
  const auto symbols = DecodeSymbols(result.bytes.data(), result.bytes.size(), DecoderLimits());
  DDC_FAIL_IF(!symbols.ok(), kInternal, "the encoded stream does not decode: " + symbols.status().ToString());
  const Result<DecodedModel> model = Reconstruct(symbols.value());
  if (!model.ok()) {
    return Status(StatusCode::kNumericalFailure,
                  std::string("the decoder could not solve this stream's normal equations (") +
                      model.status().message() + "); try more anchors, a larger dd_ridge or another Laplacian");
  }
  stats.kg = pca::KgErrorOfModel(trajectories, model.value().mean, model.value().basis,
                                 model.value().coefficients);
  timer.Lap("verification");
  stats.total_bytes = result.bytes.size();
  stats.total_bpfv = 8.0 * static_cast<double>(result.bytes.size()) / vertex_frames;
  return result;
}

}  // namespace
}  // namespace codec

Result<EncodedStream> Encode(const AnimatedMesh& animation, const EncoderOptions& options) {
  try {
    if (options.weight_bits != 0 || !codec::KindSendsWeights(options.laplacian)) {
      return codec::EncodeImpl(animation, options);
    }
    // Automatic weight bits: the economical precision, and the fine one only when the
    // quantized operator of the first turned out singular (the self-check's failure).
    EncoderOptions resolved = options;
    resolved.weight_bits = kAutoWeightBits;
    Result<EncodedStream> stream = codec::EncodeImpl(animation, resolved);
    if (stream.ok() || stream.status().code() != StatusCode::kNumericalFailure) return stream;
    resolved.weight_bits = kFallbackWeightBits;
    return codec::EncodeImpl(animation, resolved);
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::kResourceExhausted, "out of memory while encoding");
  }
}

}  // namespace ddc
