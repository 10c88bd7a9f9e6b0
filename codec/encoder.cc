// SPDX-License-Identifier: Apache-2.0
// The encoder pipeline (thesis §4.2.2, §5.4, §6.3): connectivity, trajectory PCA, Laplacian,
// anchors, quantized δ-trajectories, all in one .ddm container.
#include "ddcodec/encoder.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/animation_storage.h"
#include "base/frame_names.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/container_writer.h"
#include "bitstream/metadata_encoder.h"
#include "codec/anchor_selection_encoder.h"
#include "codec/anchored_solver_shared.h"
#include "codec/anchors_encoder.h"
#include "codec/attributes_encoder.h"
#include "codec/average_frame_encoder.h"
#include "codec/chunk_ids_shared.h"
#include "codec/dd_weight_encoder.h"
#include "codec/delta_quantizer_encoder.h"
#include "codec/integer_columns_encoder.h"
#include "codec/order_mode_shared.h"
#include "codec/pipeline_shared.h"
#include "codec/reference_extent_encoder.h"
#include "codec/stream_decoder.h"
#include "codec/stream_metadata_encoder.h"
#include "codec/stream_parameters_shared.h"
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

// Per-vertex temporal mean of the trajectories (V x 3F) -> V x 3.
Eigen::MatrixXd AverageFrame(const pca::TrajectoryRows& trajectories) {
  const uint32_t num_frames = trajectories.num_frames();
  Eigen::MatrixXd average(trajectories.rows(), 3);
  pca::ForEachRowBlock(
      trajectories, 0, trajectories.rows(), [&](Eigen::Index first, const Eigen::MatrixXd& block) {
        for (int k = 0; k < 3; ++k) {
          average.block(first, k, block.rows(), 1) =
              block.middleCols(static_cast<Eigen::Index>(k) * num_frames, num_frames)
                  .rowwise()
                  .mean();
        }
      });
  return average;
}

void AddSection(EncodeStats* stats, StreamSection id, uint64_t bytes, double vertex_frames) {
  stats->sections.push_back({id, bytes, 8.0 * static_cast<double>(bytes) / vertex_frames});
}

struct LaplacianChoice {
  Eigen::SparseMatrix<double> L;
  std::vector<uint8_t> payload;          // kLaplacian chunk, empty for kinds that send nothing
  std::optional<StreamSection> section;  // none for kinds that send nothing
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
      DDC_RETURN_IF_ERROR(EncodeWeights(IncidentEdgesOf(topology), WeightLayout::kSymmetricPerEdge,
                                        weight_bits, q, &out));
      choice.payload = out.Take();
      choice.section = StreamSection::kWeights;
      DDC_ASSIGN_OR_RETURN(choice.L, SymmetricLaplacianFromWeights(topology, q, weight_bits));
      return choice;
    }
    case LaplacianKind::kDdAsymmetric: {
      DDC_ASSIGN_OR_RETURN(laplacian::DdAsymmetricFit fit,
                           laplacian::FitAsymmetricDd(topology, coefficients, fit_options));
      const std::vector<int32_t> q = QuantizeWeights(fit.slot_weights, weight_bits);
      bitstream::ByteWriter out;
      DDC_RETURN_IF_ERROR(EncodeWeights(IncidentEdgesOf(topology), WeightLayout::kAsymmetricPerSlot,
                                        weight_bits, q, &out));
      choice.payload = out.Take();
      choice.section = StreamSection::kWeights;
      DDC_ASSIGN_OR_RETURN(choice.L, AsymmetricLaplacianFromWeights(topology, q, weight_bits));
      return choice;
    }
    case LaplacianKind::kMeanValueAverage:
    case LaplacianKind::kCotanAverage: {
      bitstream::ByteWriter out;
      const Eigen::MatrixXd decoded = EncodeAverageFrame(
          topology, average_frame, static_cast<int32_t>(options.average_frame_bits), &out);
      choice.payload = out.Take();
      choice.section = StreamSection::kAverageFrame;
      DDC_ASSIGN_OR_RETURN(choice.L, GeometricLaplacian(options.laplacian, topology, decoded));
      return choice;
    }
    case LaplacianKind::kTutte:
    case LaplacianKind::kKirchhoff: {
      DDC_ASSIGN_OR_RETURN(choice.L,
                           GeometricLaplacian(options.laplacian, topology, average_frame));
      return choice;
    }
    case LaplacianKind::kCotan:
    case LaplacianKind::kCotanArea:
    case LaplacianKind::kSymCotan:
    case LaplacianKind::kMeanValue:
      break;  // ValidateEncoderOptions rejects them first
  }
  return Status(StatusCode::kInvalidArgument, std::string("Laplacian kind ") +
                                                  LaplacianKindName(options.laplacian) +
                                                  " is not a stream kind");
}

// The target of the PCA's KG rule, for the vertices triangles reference: unreferenced ones (a
// stray point far away) would otherwise hold most of the energy KG is relative to, and the rule
// would keep too few basis vectors for the mesh itself. KG over a subset of rows is KG ·
// sqrt(total / subset) (pca::CentredEnergiesOf). triangles index the trajectories' rows.
double PcaKgTargetOfReferencedRows(const pca::TrajectoryRows& trajectories,
                                   const std::vector<uint32_t>& triangles,
                                   const ReferenceExtent& extent, double target_kg) {
  if (extent.unreferenced_vertices == 0) return target_kg;
  std::vector<uint8_t> referenced(static_cast<size_t>(trajectories.rows()), 0);
  for (const uint32_t v : triangles) referenced[v] = 1;
  const pca::CentredEnergies energies = pca::CentredEnergiesOf(trajectories, referenced);
  if (!(energies.kept > 0) || !(energies.total > 0)) return target_kg;
  return target_kg * std::sqrt(energies.kept / energies.total);
}

// Meshes whose decode would take minutes (a vertex with more than kMaxVertexNeighbours
// neighbours, pipeline_shared.h) are refused before any work, with the vertex named. Faces
// around one vertex are not limited: 10^6 copies of one triangle are fine.
Status CheckVertexNeighbourhoods(uint32_t num_vertices, const std::vector<uint32_t>& triangles) {
  const BusyVertex busy = FindVertexWithTooManyNeighbours(num_vertices, triangles);
  DDC_FAIL_IF(busy.neighbours > 0, kInvalidArgument,
              "vertex " + std::to_string(busy.vertex) + " (0-based) has " +
                  std::to_string(busy.neighbours) + " neighbours, more than the " +
                  std::to_string(kMaxVertexNeighbours) +
                  " the Laplacian solve can take (its cost grows with the cube of that "
                  "number); a polygon of n corners, fan-triangulated, gives its first corner "
                  "n - 1 neighbours: split such polygons");
  return OkStatus();
}

// What the stages from the Laplacian on need of the input: the coded connectivity and basis,
// the coefficients, the triangles (for the topology), the average frame and a few numbers. Once it
// is built, the input's positions are no longer read (Encode(AnimatedMesh&&) releases them).
struct Model {
  EncodeStats stats;  // sections and timings so far
  std::vector<std::string> frame_names;
  std::vector<double> frame_times;
  uint32_t num_vertices = 0;
  uint32_t num_frames = 0;
  std::vector<uint8_t> connectivity_payload;
  std::vector<uint8_t> attributes_payload;  // empty: no attributes chunk
  std::vector<uint8_t> basis_payload;
  uint64_t mean_bytes = 0;
  double mean_step = 0.0;
  std::array<int64_t, 3> mean_origin{};
  Eigen::VectorXd mean_hat;         // 3F, dequantized: what the decoder adds
  Eigen::MatrixXd basis_hat;        // 3F x r, dequantized: what the decoder multiplies with
  Eigen::MatrixXd coefficients;     // V x r, least-squares projection on basis_hat
  pca::KgSums pca_kg_sums;          // of the model mean_hat + C basis_hatᵀ against the input
  std::vector<uint32_t> triangles;  // in the decoder's vertex order
  Eigen::MatrixXd average_frame;    // V x 3
};

Result<Model> BuildModel(const AnimationView& input, const EncoderOptions& options) {
  DDC_RETURN_IF_ERROR(ValidateAnimation(input));
  Model model;
  if (input.frame_names != nullptr) model.frame_names = *input.frame_names;
  if (input.frame_times != nullptr) model.frame_times = *input.frame_times;
  // Names the decoder would refuse (they become file names): refused here, not in the self-check.
  DDC_RETURN_IF_ERROR(base::CheckFrameNames(model.frame_names));
  DDC_RETURN_IF_ERROR(ValidateEncoderOptions(options));
  // The one copy of the input the encoder makes: the triangles (the connectivity coder and the
  // model keep vectors of them), never the positions, which are read in place.
  std::vector<uint32_t> input_triangles(input.triangles, input.triangles + 3 * input.num_triangles);
  DDC_RETURN_IF_ERROR(CheckVertexNeighbourhoods(input.num_vertices, input_triangles));
  StageTimer timer(&model.stats);
  model.num_vertices = input.num_vertices;
  model.num_frames = input.num_frames;
  const ReferenceExtent extent = FirstFrameReferenceExtent(input);
  model.stats.reference_diagonal = extent.diagonal;
  model.stats.unreferenced_vertices = extent.unreferenced_vertices;

  // 1. Connectivity, and the mesh exactly as the decoder will rebuild it.
  connectivity::ConnectivityOptions connectivity_options;
  connectivity_options.keep_order = ToConnectivityOrderMode(options.keep_order);
  DDC_ASSIGN_OR_RETURN(
      connectivity::ConnectivityEncoding connectivity,
      connectivity::EncodeConnectivity(input.num_vertices, input_triangles, connectivity_options));
  DDC_ASSIGN_OR_RETURN(connectivity::DecodedConnectivity view,
                       connectivity::DecodeConnectivity(connectivity.payload.data(),
                                                        connectivity.payload.size(), {}));
  // The mesh in the order the decoder will see it: the input itself with kAll, otherwise the
  // connectivity coder's faces (everything computed from faces, weights and edge enumeration
  // included, must see them in the decoder's order), over the input's vertex numbering with
  // kVertices (positions need no permutation). Trajectories are gathered from the float input
  // in row blocks, never widened whole (V x 3F doubles would be twice the input again).
  if (input.attributes != nullptr && !input.attributes->empty()) {
    DecodedOrder order;
    order.decoded_triangles = &view.triangles;
    order.face_order = &connectivity.face_order;
    order.vertex_order = &connectivity.vertex_order;
    DDC_ASSIGN_OR_RETURN(AttributeEncoding attributes,
                         EncodeAttributes(*input.attributes, input.num_vertices, input_triangles,
                                          order, options.texcoord_bits, options.color_bits));
    model.attributes_payload = std::move(attributes.payload);
    model.stats.polygons_triangulated = attributes.polygons_triangulated;
  }
  model.triangles =
      options.keep_order == OrderMode::kAll ? std::move(input_triangles) : view.triangles;
  const std::vector<uint32_t>& triangles = model.triangles;
  DDC_ASSIGN_OR_RETURN(const pca::TrajectoryRows trajectories,
                       pca::TrajectoryRows::OfAnimation(input, connectivity.vertex_order));
  model.connectivity_payload = std::move(connectivity.payload);
  timer.Lap("connectivity");

  // 2. PCA; the coefficients are taken against the *dequantized* basis, which is what the
  // decoder multiplies them with.
  pca::PcaOptions pca_options;
  pca_options.rank = options.basis_size > 0
                         ? pca::RankChoice::Explicit(static_cast<int>(options.basis_size))
                         : pca::RankChoice::TargetKg(PcaKgTargetOfReferencedRows(
                               trajectories, triangles, extent, options.target_pca_kg));
  pca_options.threads = options.threads;
  pca_options.compute_coefficients = false;  // projected below, on the dequantized basis
  DDC_ASSIGN_OR_RETURN(const pca::PcaResult pca_result, pca::ComputePca(trajectories, pca_options));
  const auto basis_size = static_cast<uint32_t>(pca_result.rank());
  DDC_FAIL_IF(basis_size == 0, kInvalidArgument,
              "the animation has no motion to encode (PCA rank 0)");
  // The mean is coded around its own centroid (pca/basis_shared.h), so only its motion, not its
  // distance from the origin, must fit the integers at this step.
  model.mean_step = pca::MeanStepForMotion(pca_result.mean,
                                           pca::MeanStepOfDiagonal(model.stats.reference_diagonal));
  DDC_ASSIGN_OR_RETURN(const pca::QuantizedBasis quantized_basis,
                       pca::QuantizeBasis(pca_result.mean, pca_result.basis,
                                          static_cast<int>(options.basis_bits), model.mean_step));
  bitstream::ByteWriter basis_out;
  DDC_ASSIGN_OR_RETURN(const pca::BasisCodingStats basis_stats,
                       pca::EncodeBasis(quantized_basis, {}, &basis_out));
  model.basis_payload = basis_out.Take();
  model.mean_origin = quantized_basis.layout.mean_origin;
  model.mean_bytes = basis_stats.mean_bytes;
  model.mean_hat = pca::DequantizeMean(quantized_basis);
  model.basis_hat = pca::DequantizeBasis(quantized_basis);
  DDC_ASSIGN_OR_RETURN(model.coefficients,
                       pca::ProjectOnBasis(trajectories, model.mean_hat, model.basis_hat));
  model.stats.basis_size = basis_size;
  // The PCA's mean is the trajectories' centroid the KG measures spread around.
  model.pca_kg_sums = pca::KgSumsOfModel(trajectories, pca_result.mean, model.mean_hat,
                                         model.basis_hat, model.coefficients);
  model.stats.pca_kg = pca::KgFromSums(model.pca_kg_sums);
  model.average_frame = AverageFrame(trajectories);
  timer.Lap("pca");
  return model;
}

// The decoder's view of the stream and its KG, without the input: C is the least-squares
// projection of the trajectories on range(B̂), so their residual R is orthogonal to it and,
// for the decoder's C̃,
//   |T - 1·m̂ᵀ - C̃·B̂ᵀ|² = |R|² + |(C - C̃)·B̂ᵀ|² = pca error + Σ_i Δ_i (B̂ᵀB̂) Δ_iᵀ.
// C̃ is solved a few columns at a time and subtracted from C in place, so the check holds the
// decoder's factor but no second V x r matrix. Until the normal equations are factored a
// failure leaves the model as it was (*consumed stays false), for a retry.
Result<double> VerifyStream(const std::vector<uint8_t>& bytes, unsigned threads, Model* model,
                            bool* consumed) {
  const auto symbols = DecodeSymbols(bytes.data(), bytes.size(), DecoderLimits());
  DDC_FAIL_IF(!symbols.ok(), kInternal,
              "the encoded stream does not decode: " + symbols.status().ToString());
  const DecodedSymbols& decoded = symbols.value();
  DDC_FAIL_IF(pca::DequantizeMean(decoded.basis) != model->mean_hat ||
                  pca::DequantizeBasis(decoded.basis) != model->basis_hat,
              kInternal, "the decoder rebuilt another mean or basis than the encoder coded");
  const Result<AnchoredSolver> solver = FactorNormalEquations(decoded);
  if (!solver.ok() && solver.status().code() != StatusCode::kNumericalFailure)
    return solver.status();
  if (!solver.ok()) {
    return Status(StatusCode::kNumericalFailure,
                  std::string("the decoder could not solve this stream's normal equations (") +
                      solver.status().message() +
                      "); try more anchors, a larger dd_ridge or another Laplacian");
  }
  *consumed = true;
  Eigen::MatrixXd& difference = model->coefficients;  // becomes C - C̃
  DDC_RETURN_IF_ERROR(solver.value().SolveBlocks(
      decoded.deltas, decoded.anchors.quantized_coefficients, decoded.parameters.delta_step,
      threads, [&](Eigen::Index c0, const Eigen::MatrixXd& block) {
        difference.middleCols(c0, block.cols()) -= block;
      }));
  const Eigen::MatrixXd basis_gram = model->basis_hat.transpose() * model->basis_hat;
  pca::KgSums sums = model->pca_kg_sums;
  for (Eigen::Index b = 0; b < difference.rows(); b += pca::kTrajectoryBlockRows) {
    const Eigen::Index count = std::min(pca::kTrajectoryBlockRows, difference.rows() - b);
    const auto rows = difference.middleRows(b, count);
    sums.error += ((rows * basis_gram).array() * rows.array()).sum();
  }
  return pca::KgFromSums(sums);
}

// The stages from the Laplacian to the container, at options.weight_bits (resolved: never 0
// for kinds that send weights): fit, anchors, δ, chunks. Everything it builds, the topology
// included, is gone when it returns, before the self-check allocates the decoder's factor.
Result<EncodedStream> WriteStream(const Model& model, const EncoderOptions& options) {
  DDC_FAIL_IF(KindSendsWeights(options.laplacian) && options.weight_bits == 0, kInternal,
              "automatic weight bits must be resolved before FinishStream");
  EncodedStream result;
  EncodeStats& stats = result.stats;
  stats = model.stats;
  StageTimer timer(&stats);
  DDC_ASSIGN_OR_RETURN(const laplacian::MeshTopology topology,
                       laplacian::MeshTopology::Build(model.num_vertices, model.triangles));
  const Eigen::MatrixXd& coefficients = model.coefficients;
  const uint32_t num_vertices = model.num_vertices;
  const double vertex_frames = static_cast<double>(num_vertices) * model.num_frames;

  // 3. Laplacian.
  DDC_ASSIGN_OR_RETURN(
      LaplacianChoice laplacian_choice,
      ChooseLaplacian(options, topology, coefficients, model.average_frame, &stats));
  timer.Lap("laplacian");

  // 4. Anchors: one per component first, then farthest points on the average frame.
  const uint32_t requested_anchors =
      options.anchor_count > 0 ? options.anchor_count : std::max(1u, num_vertices / 50);
  const std::vector<uint32_t> anchors = SelectAnchors(model.average_frame, topology.components(),
                                                      topology.num_components(), requested_anchors);
  stats.anchor_count = static_cast<uint32_t>(anchors.size());
  stats.weight_bits = KindSendsWeights(options.laplacian) ? options.weight_bits : 0;
  stats.num_components = topology.num_components();

  // 5. δ-trajectories D = L·C with the decoder's L, one uniform step for every column: the
  // basis is orthonormal, so a step in coefficient space is the same step in trajectory
  // space for every column, and equal steps balance the distortion among them.
  const double step =
      options.delta_step > 0
          ? options.delta_step
          : model.stats.reference_diagonal * std::ldexp(1.0, -static_cast<int>(options.delta_bits));
  DDC_FAIL_IF(!(step > 0) || !std::isfinite(step), kInvalidArgument,
              "the first frame has no extent: give an absolute delta_step");
  stats.delta_step = step;
  Eigen::MatrixXd deltas = laplacian_choice.L * coefficients;
  Eigen::MatrixXd anchor_values(static_cast<Eigen::Index>(anchors.size()), coefficients.cols());
  for (size_t a = 0; a < anchors.size(); ++a)
    anchor_values.row(static_cast<Eigen::Index>(a)) = coefficients.row(anchors[a]);
  UniformDeltaQuantizer quantizer;
  DDC_ASSIGN_OR_RETURN(QuantizedDeltas quantized,
                       quantizer.Quantize({laplacian_choice.L, anchors, kAnchorWeight, step, deltas,
                                           anchor_values}));
  // δ is done with; free it before the self-check decodes the stream.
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
  parameters.mean_step = model.mean_step;
  parameters.mean_origin = model.mean_origin;
  parameters.weight_bits =
      KindSendsWeights(options.laplacian) ? static_cast<uint8_t>(options.weight_bits) : 0;
  parameters.delta_step = step;
  parameters.anchor_weight = kAnchorWeight;
  parameters.num_anchors = static_cast<uint32_t>(anchors.size());
  if (const Status bounds = CheckParameterBounds(parameters); !bounds.ok()) {
    // Only an absurd extent or an absolute --delta-step gets here; the decoder would refuse it.
    return Status(StatusCode::kInvalidArgument,
                  "cannot encode with these steps: " + bounds.message());
  }
  const std::vector<uint8_t> parameter_payload = SerializeStreamParameters(parameters);
  const std::vector<uint8_t> metadata_payload = bitstream::EncodeMetadata(
      StreamMetadata(model.frame_names, model.frame_times, options, stats));

  bitstream::ContainerHeader header;
  header.flags = HeaderFlags(options.laplacian, options.keep_order);
  header.num_vertices = num_vertices;
  header.num_triangles = static_cast<uint32_t>(model.triangles.size() / 3);
  header.num_frames = model.num_frames;
  header.basis_size = stats.basis_size;
  bitstream::ContainerWriter writer(header);
  const uint32_t required = bitstream::kChunkRequired;
  DDC_RETURN_IF_ERROR(
      writer.AddChunk(static_cast<uint32_t>(ChunkId::kParameters), required, parameter_payload));
  DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kConnectivity), required,
                                      model.connectivity_payload));
  DDC_RETURN_IF_ERROR(
      writer.AddChunk(static_cast<uint32_t>(ChunkId::kBasis), required, model.basis_payload));
  if (!laplacian_choice.payload.empty()) {
    DDC_RETURN_IF_ERROR(writer.AddChunk(static_cast<uint32_t>(ChunkId::kLaplacian), required,
                                        laplacian_choice.payload));
  }
  DDC_RETURN_IF_ERROR(
      writer.AddChunk(static_cast<uint32_t>(ChunkId::kAnchors), required, anchor_payload));
  DDC_RETURN_IF_ERROR(
      writer.AddChunk(static_cast<uint32_t>(ChunkId::kDeltas), required, delta_payload));
  DDC_RETURN_IF_ERROR(
      writer.AddChunk(static_cast<uint32_t>(ChunkId::kMetadata), 0, metadata_payload));
  if (!model.attributes_payload.empty()) {
    DDC_RETURN_IF_ERROR(
        writer.AddChunk(static_cast<uint32_t>(ChunkId::kAttributes), 0, model.attributes_payload));
  }
  result.bytes = writer.Finish();
  timer.Lap("entropy_coding");

  AddSection(&stats, StreamSection::kConnectivity, model.connectivity_payload.size(),
             vertex_frames);
  AddSection(&stats, StreamSection::kMean, model.mean_bytes, vertex_frames);
  AddSection(&stats, StreamSection::kBasis, model.basis_payload.size() - model.mean_bytes,
             vertex_frames);
  if (laplacian_choice.section) {
    AddSection(&stats, *laplacian_choice.section, laplacian_choice.payload.size(), vertex_frames);
  }
  AddSection(&stats, StreamSection::kAnchors, anchor_payload.size(), vertex_frames);
  AddSection(&stats, StreamSection::kDeltas, delta_payload.size(), vertex_frames);
  AddSection(&stats, StreamSection::kMetadata, metadata_payload.size(), vertex_frames);
  if (!model.attributes_payload.empty()) {
    AddSection(&stats, StreamSection::kAttributes, model.attributes_payload.size(), vertex_frames);
  }
  uint64_t payload_bytes = 0;
  for (const auto& s : stats.sections) payload_bytes += s.bytes;
  AddSection(&stats, StreamSection::kContainer, result.bytes.size() - payload_bytes, vertex_frames);
  stats.total_bytes = result.bytes.size();
  stats.total_bpfv = 8.0 * static_cast<double>(result.bytes.size()) / vertex_frames;
  return result;
}

// WriteStream, then the decoder's view of the stream: proves it decodes, and measures what it
// reconstructs. Consumes model->coefficients (VerifyStream; *consumed tells whether it began to).
Result<EncodedStream> FinishStream(Model* model, const EncoderOptions& options, bool* consumed) {
  DDC_ASSIGN_OR_RETURN(EncodedStream result, WriteStream(*model, options));
  StageTimer timer(&result.stats);
  DDC_ASSIGN_OR_RETURN(result.stats.kg,
                       VerifyStream(result.bytes, options.threads, model, consumed));
  timer.Lap("verification");
  return result;
}

// FinishStream at the requested weight bits, or for automatic ones (0) at the economical
// precision, and again at the fine one only when the quantized operator of the first turned
// out singular (the self-check's failure). The retry starts from the Laplacian: the model,
// PCA included, does not depend on the weights.
Result<EncodedStream> FinishWithWeightBits(Model* model, const EncoderOptions& options) {
  bool consumed = false;
  if (options.weight_bits != 0 || !KindSendsWeights(options.laplacian))
    return FinishStream(model, options, &consumed);
  EncoderOptions resolved = options;
  resolved.weight_bits = kAutoWeightBits;
  Result<EncodedStream> stream = FinishStream(model, resolved, &consumed);
  if (stream.ok() || stream.status().code() != StatusCode::kNumericalFailure || consumed)
    return stream;
  resolved.weight_bits = kFallbackWeightBits;
  return FinishStream(model, resolved, &consumed);
}

}  // namespace
}  // namespace codec

Result<EncodedStream> Encode(const AnimationView& animation, const EncoderOptions& options) {
  try {
    DDC_ASSIGN_OR_RETURN(codec::Model model, codec::BuildModel(animation, options));
    return codec::FinishWithWeightBits(&model, options);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory while encoding");
  }
}

Result<EncodedStream> Encode(const AnimatedMesh& animation, const EncoderOptions& options) {
  DDC_RETURN_IF_ERROR(base::CheckAnimationStorage(animation));
  return Encode(ViewOf(animation), options);
}

Result<EncodedStream> Encode(AnimatedMesh&& animation, const EncoderOptions& options) {
  try {
    AnimatedMesh input = std::exchange(animation, AnimatedMesh());
    DDC_RETURN_IF_ERROR(base::CheckAnimationStorage(input));
    DDC_ASSIGN_OR_RETURN(codec::Model model, codec::BuildModel(ViewOf(input), options));
    std::vector<float>().swap(input.positions);  // the model holds all the later stages read
    return codec::FinishWithWeightBits(&model, options);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory while encoding");
  }
}

}  // namespace ddc
