// SPDX-License-Identifier: Apache-2.0
// The decoder pipeline: container, connectivity, basis, Laplacian, anchors and δ, then the
// normal equations (L̃ᵀL̃)C = L̃ᵀD̃ solved once for all r columns, then frames.
#include "ddcodec/decoder.h"

#include <xxhash.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "base/parallel.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/container_reader.h"
#include "bitstream/metadata_decoder.h"
#include "codec/anchored_solver_shared.h"
#include "codec/anchors_decoder.h"
#include "codec/average_frame_decoder.h"
#include "codec/chunk_ids_shared.h"
#include "codec/chunk_table_decoder.h"
#include "codec/dd_weight_decoder.h"
#include "codec/integer_columns_decoder.h"
#include "codec/order_mode_shared.h"
#include "codec/pipeline_shared.h"
#include "codec/stream_decoder.h"
#include "codec/stream_metadata_shared.h"
#include "codec/stream_parameters_shared.h"
#include "connectivity/connectivity_decoder.h"
#include "laplacian/mesh_topology.h"
#include "pca/basis_decoder.h"
#include "pca/basis_shared.h"

namespace ddc {
namespace codec {
namespace {

const char* ChunkName(ChunkId id) { return KnownChunkName(static_cast<uint32_t>(id)); }

Result<const bitstream::ChunkView*> RequireChunk(const bitstream::ContainerView& view, ChunkId id) {
  const bitstream::ChunkView* chunk = view.Find(static_cast<uint32_t>(id));
  if (chunk == nullptr) {
    return Status(StatusCode::kCorruptData,
                  std::string("stream has no ") + ChunkName(id) + " chunk");
  }
  return chunk;
}

// Prefixes a chunk's name to errors from its payload decoder.
Status InChunk(ChunkId id, const Status& status) {
  if (status.ok()) return status;
  return Status(status.code(), std::string(ChunkName(id)) + " chunk: " + status.message());
}
template <typename T>
Result<T> InChunk(ChunkId id, Result<T> result) {
  if (result.ok()) return result;
  return InChunk(id, result.status());
}

Status CheckHeader(const bitstream::ContainerHeader& header, const DecoderLimits& limits) {
  DDC_FAIL_IF(header.num_vertices == 0 || header.num_triangles == 0 || header.num_frames == 0 ||
                  header.basis_size == 0,
              kCorruptData, "header: zero vertices, triangles, frames or basis size");
  DDC_FAIL_IF(header.basis_size > 3 * uint64_t{header.num_frames}, kCorruptData,
              "header: basis larger than 3 x frames");
  const uint64_t output_bytes =
      uint64_t{header.num_frames} * header.num_vertices * 3 * sizeof(float);
  DDC_FAIL_IF(output_bytes > limits.max_output_bytes, kLimitExceeded,
              "header: " + std::to_string(output_bytes) + " bytes of positions exceed the limit");
  // Working matrices: trajectories' coefficients V x r and basis 3F x r, doubles.
  const uint64_t coefficient_bytes =
      (uint64_t{header.num_vertices} + 3 * uint64_t{header.num_frames}) * header.basis_size * 8;
  DDC_FAIL_IF(coefficient_bytes > 4 * limits.max_output_bytes + (uint64_t{1} << 30), kLimitExceeded,
              "header: basis and coefficients exceed the memory limit");
  return OkStatus();
}

// Reads the laplacian chunk's integers (weights or the average frame) into `symbols`.
Status DecodeLaplacianSymbols(const bitstream::ContainerView& view, DecodedSymbols* symbols) {
  const LaplacianKind kind = symbols->parameters.laplacian;
  const laplacian::MeshTopology& topology = *symbols->topology;
  if (!KindSendsWeights(kind) && !KindSendsAverageFrame(kind)) {
    DDC_FAIL_IF(view.Find(static_cast<uint32_t>(ChunkId::kLaplacian)) != nullptr, kCorruptData,
                "laplacian chunk present for a kind that sends none");
    return OkStatus();
  }
  DDC_ASSIGN_OR_RETURN(const bitstream::ChunkView* chunk, RequireChunk(view, ChunkId::kLaplacian));
  bitstream::ByteReader in(chunk->data, chunk->size);
  if (KindSendsAverageFrame(kind)) {
    DDC_ASSIGN_OR_RETURN(symbols->average_frame,
                         InChunk(ChunkId::kLaplacian, DecodeAverageFrame(topology, &in)));
  } else {
    const IncidentEdges graph = IncidentEdgesOf(topology);
    const int32_t bits = symbols->parameters.weight_bits;
    DDC_ASSIGN_OR_RETURN(
        symbols->weights,
        InChunk(ChunkId::kLaplacian,
                DecodeWeights(graph,
                              kind == LaplacianKind::kDd ? WeightLayout::kSymmetricPerEdge
                                                         : WeightLayout::kAsymmetricPerSlot,
                              bits, &in)));
  }
  DDC_FAIL_IF(!in.AtEnd(), kCorruptData, "laplacian chunk: trailing bytes");
  return OkStatus();
}

Result<DecodedSymbols> DecodeSymbolsImpl(const uint8_t* data, size_t size,
                                         const DecoderLimits& limits) {
  DDC_FAIL_IF(data == nullptr && size > 0, kInvalidArgument, "null data with nonzero size");
  DDC_ASSIGN_OR_RETURN(const bitstream::ContainerView view, ReadCodecContainer(data, size, limits));
  DecodedSymbols model;
  model.header = view.header;
  const bitstream::ContainerHeader& header = view.header;
  DDC_FAIL_IF(
      header.format_version < 2, kUnsupportedVersion,
      "format version " + std::to_string(header.format_version) + " streams carry no animation");
  DDC_RETURN_IF_ERROR(CheckHeader(header, limits));
  const uint32_t V = header.num_vertices;
  const uint32_t F = header.num_frames;
  const uint32_t r = header.basis_size;

  DDC_ASSIGN_OR_RETURN(const bitstream::ChunkView* parameter_chunk,
                       RequireChunk(view, ChunkId::kParameters));
  DDC_ASSIGN_OR_RETURN(const LaplacianKind kind, LaplacianKindFromHeaderFlags(header.flags));
  DDC_ASSIGN_OR_RETURN(model.parameters,
                       InChunk(ChunkId::kParameters,
                               ParseStreamParameters(parameter_chunk->data, parameter_chunk->size,
                                                     kind, V, header.format_version)));
  const StreamParameters& parameters = model.parameters;

  DDC_ASSIGN_OR_RETURN(const bitstream::ChunkView* connectivity_chunk,
                       RequireChunk(view, ChunkId::kConnectivity));
  connectivity::ConnectivityLimits connectivity_limits;
  connectivity_limits.max_vertices = limits.max_vertices;
  connectivity_limits.max_faces = limits.max_triangles;
  DDC_ASSIGN_OR_RETURN(
      connectivity::DecodedConnectivity connectivity,
      InChunk(ChunkId::kConnectivity,
              connectivity::DecodeConnectivity(connectivity_chunk->data, connectivity_chunk->size,
                                               connectivity_limits)));
  DDC_FAIL_IF(connectivity.num_vertices != V ||
                  connectivity.triangles.size() != 3 * size_t{header.num_triangles},
              kCorruptData, "connectivity chunk disagrees with the header's counts");
  DDC_ASSIGN_OR_RETURN(const OrderMode order, OrderModeFromHeaderFlags(header.flags));
  DDC_FAIL_IF(FromConnectivityOrderMode(connectivity.order) != order, kCorruptData,
              "connectivity chunk disagrees with the header's order flags");
  model.triangles = std::move(connectivity.triangles);
  // No encoder writes such a vertex; its solve would take minutes and gigabytes.
  const BusyVertex busy = FindVertexWithTooManyNeighbours(V, model.triangles);
  DDC_FAIL_IF(busy.neighbours > 0, kCorruptData,
              "connectivity chunk: vertex " + std::to_string(busy.vertex) + " has " +
                  std::to_string(busy.neighbours) + " neighbours, more than the " +
                  std::to_string(kMaxVertexNeighbours) + " a stream may hold");

  DDC_ASSIGN_OR_RETURN(const bitstream::ChunkView* basis_chunk,
                       RequireChunk(view, ChunkId::kBasis));
  pca::BasisLayout layout;
  layout.num_frames = F;
  layout.rank = r;
  layout.basis_bits = parameters.basis_bits;
  layout.mean_step = parameters.mean_step;
  layout.mean_origin = parameters.mean_origin;
  bitstream::ByteReader basis_in(basis_chunk->data, basis_chunk->size);
  DDC_ASSIGN_OR_RETURN(model.basis, InChunk(ChunkId::kBasis, pca::DecodeBasis(&basis_in, layout)));
  DDC_FAIL_IF(!basis_in.AtEnd(), kCorruptData, "basis chunk: trailing bytes");

  DDC_ASSIGN_OR_RETURN(model.topology, laplacian::MeshTopology::Build(V, model.triangles));
  const laplacian::MeshTopology& topology = *model.topology;
  DDC_RETURN_IF_ERROR(DecodeLaplacianSymbols(view, &model));

  DDC_ASSIGN_OR_RETURN(const bitstream::ChunkView* anchor_chunk,
                       RequireChunk(view, ChunkId::kAnchors));
  DDC_ASSIGN_OR_RETURN(model.anchors, InChunk(ChunkId::kAnchors,
                                              DecodeAnchors(anchor_chunk->data, anchor_chunk->size,
                                                            parameters.num_anchors, V, r)));
  std::vector<uint8_t> anchored_component(topology.num_components(), 0);
  for (uint32_t a : model.anchors.indices) anchored_component[topology.component(a)] = 1;
  for (uint32_t c = 0; c < topology.num_components(); ++c) {
    DDC_FAIL_IF(!anchored_component[c], kCorruptData,
                "anchors chunk: connected component " + std::to_string(c) + " has no anchor");
  }

  DDC_ASSIGN_OR_RETURN(const bitstream::ChunkView* delta_chunk,
                       RequireChunk(view, ChunkId::kDeltas));
  bitstream::ByteReader delta_in(delta_chunk->data, delta_chunk->size);
  DDC_ASSIGN_OR_RETURN(
      model.deltas,
      InChunk(ChunkId::kDeltas,
              DecodeIntegerColumns(&delta_in, V, r, ColumnContexts::kPreviousColumn)));
  DDC_FAIL_IF(!delta_in.AtEnd(), kCorruptData, "deltas chunk: trailing bytes");

  if (const bitstream::ChunkView* metadata_chunk =
          view.Find(static_cast<uint32_t>(ChunkId::kMetadata))) {
    DDC_ASSIGN_OR_RETURN(
        const bitstream::Metadata metadata,
        InChunk(ChunkId::kMetadata,
                bitstream::DecodeMetadata(metadata_chunk->data, metadata_chunk->size)));
    DDC_ASSIGN_OR_RETURN(model.frame_names, FrameNamesFromMetadata(metadata, F));
    DDC_ASSIGN_OR_RETURN(model.frame_times, FrameTimesFromMetadata(metadata, F));
  }
  const bitstream::ChunkView* attributes_chunk =
      view.Find(static_cast<uint32_t>(ChunkId::kAttributes));
  if (attributes_chunk != nullptr && header.format_version >= 6) {
    DDC_ASSIGN_OR_RETURN(model.attributes,
                         InChunk(ChunkId::kAttributes,
                                 DecodeAttributes(attributes_chunk->data, attributes_chunk->size, V,
                                                  model.triangles)));
  }
  return model;
}

// kInvalidArgument unless [first_frame, first_frame + frame_count) is a non-empty range of
// the stream's num_frames frames.
Status CheckFrameRange(uint32_t first_frame, uint32_t frame_count, uint32_t num_frames) {
  DDC_FAIL_IF(
      first_frame >= num_frames || frame_count == 0 || frame_count > num_frames - first_frame,
      kInvalidArgument,
      "frame range [" + std::to_string(first_frame) + ", +" + std::to_string(frame_count) +
          ") is outside the stream's " + std::to_string(num_frames) + " frames");
  return OkStatus();
}

// Work (multiply-adds) from which the synthesis and the solve use more than one thread.
constexpr double kMinMultiplyAddsForThreads = 5e6;

// Frames [first_frame, first_frame + frame_count) of the model into `out` (frame-major
// floats): the mean plus the row block of C·Bᵀ for each frame (trajectory layout of
// pca/trajectory_layout.h: coordinate k of frame f is column k·F + f).
// The work is cut into fixed tiles of frames x vertices, computed on `threads` workers: each
// output float comes from exactly one tile, whose product does not depend on the thread that
// computes it, so the frames are bit-identical for every thread count.
Status SynthesizeFrames(const DecodedModel& model, uint32_t num_frames, uint32_t first_frame,
                        uint32_t frame_count, unsigned threads, float* out) {
  const Eigen::Index V = model.coefficients.rows();
  const Eigen::Index r = model.coefficients.cols();
  // A few frames at a time, all three coordinates in one product, so that C's rows of a tile
  // (the big operand) are read once per frame block, and the working block stays small next
  // to the output (and in cache). Row-major, so that a vertex's x, y, z of one frame are
  // adjacent.
  constexpr uint32_t kFramesPerBlock = 16;
  constexpr Eigen::Index kVerticesPerTile = 4096;
  const size_t frame_blocks = (frame_count + kFramesPerBlock - 1) / kFramesPerBlock;
  const size_t vertex_tiles = static_cast<size_t>((V + kVerticesPerTile - 1) / kVerticesPerTile);
  std::vector<Eigen::MatrixXd> basis_rows(frame_blocks);
  for (size_t b = 0; b < frame_blocks; ++b) {
    const uint32_t start = static_cast<uint32_t>(b) * kFramesPerBlock;
    const uint32_t count = std::min(kFramesPerBlock, frame_count - start);
    basis_rows[b].resize(r, 3 * static_cast<Eigen::Index>(count));
    for (uint32_t f = 0; f < count; ++f) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index column =
            static_cast<Eigen::Index>(k) * num_frames + first_frame + start + f;
        basis_rows[b].col(3 * static_cast<Eigen::Index>(f) + k) =
            model.basis.row(column).transpose();
      }
    }
  }
  // Below a few milliseconds of work a thread costs more than it saves (small meshes).
  const double multiply_adds = 3.0 * frame_count * static_cast<double>(V) * static_cast<double>(r);
  const unsigned workers = multiply_adds >= kMinMultiplyAddsForThreads ? threads : 1;
  return ParallelFor(frame_blocks * vertex_tiles, workers, [&](size_t item, unsigned) {
    const size_t b = item / vertex_tiles;
    const Eigen::Index v0 = static_cast<Eigen::Index>(item % vertex_tiles) * kVerticesPerTile;
    const Eigen::Index n = std::min(kVerticesPerTile, V - v0);
    const uint32_t start = static_cast<uint32_t>(b) * kFramesPerBlock;
    const uint32_t count = std::min(kFramesPerBlock, frame_count - start);
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block =
        model.coefficients.middleRows(v0, n) * basis_rows[b];
    for (uint32_t f = 0; f < count; ++f) {
      double mean[3];
      for (int k = 0; k < 3; ++k)
        mean[k] = model.mean[static_cast<Eigen::Index>(k) * num_frames + first_frame + start + f];
      float* dst = out + (size_t{start} + f) * static_cast<size_t>(V) * 3 + 3 * v0;
      for (Eigen::Index v = 0; v < n; ++v) {
        const double* row = block.row(v).data() + 3 * static_cast<Eigen::Index>(f);
        for (int k = 0; k < 3; ++k) dst[3 * v + k] = static_cast<float>(mean[k] + row[k]);
      }
    }
    return OkStatus();
  });
}

// Synthesized frames are float32: a stream whose parameters are within their bounds can still
// describe coordinates beyond FLT_MAX (a huge basis coefficient times a huge mean). That is a
// corrupt stream, found here rather than by whoever reads the output.
Status CheckFramesFinite(const float* positions, uint32_t first_frame, uint32_t frame_count,
                         size_t num_vertices) {
  const size_t n = size_t{frame_count} * num_vertices * 3;
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(positions[i])) continue;
    return Status(StatusCode::kCorruptData,
                  "frame " + std::to_string(first_frame + i / (num_vertices * 3)) + ", vertex " +
                      std::to_string(i / 3 % num_vertices) + ": decoded coordinate is " +
                      (std::isnan(positions[i]) ? "NaN" : "infinite") +
                      " (the stream's model exceeds the float32 range)");
  }
  return OkStatus();
}

}  // namespace

Result<DecodedSymbols> DecodeSymbols(const uint8_t* data, size_t size,
                                     const DecoderLimits& limits) {
  return DecodeSymbolsImpl(data, size, limits);
}

uint64_t SymbolLayerHash(const DecodedSymbols& symbols) {
  XXH64_state_t* state = XXH64_createState();
  XXH64_reset(state, 0);
  const auto add = [state](const void* p, size_t n) { XXH64_update(state, p, n); };
  add(symbols.triangles.data(), symbols.triangles.size() * sizeof(uint32_t));
  add(symbols.basis.mean.data(), symbols.basis.mean.size() * sizeof(int32_t));
  add(symbols.basis.basis.data(), symbols.basis.basis.size() * sizeof(int32_t));
  add(symbols.weights.data(), symbols.weights.size() * sizeof(int32_t));
  if (symbols.average_frame) {
    add(symbols.average_frame->coordinates.data(),
        symbols.average_frame->coordinates.size() * sizeof(std::array<int32_t, 3>));
  }
  add(symbols.anchors.indices.data(), symbols.anchors.indices.size() * sizeof(uint32_t));
  add(symbols.anchors.quantized_coefficients.data(),
      static_cast<size_t>(symbols.anchors.quantized_coefficients.size()) * sizeof(int32_t));
  add(symbols.deltas.data(), static_cast<size_t>(symbols.deltas.size()) * sizeof(int32_t));
  if (symbols.attributes) {  // streams without the chunk hash as they did before version 6
    const MeshAttributes& a = symbols.attributes->attributes;
    const auto add_vector = [&add](const auto& v) { add(v.data(), v.size() * sizeof(v[0])); };
    add_vector(symbols.attributes->triangles);
    add_vector(a.polygon_sizes);
    add_vector(a.texcoords);
    add_vector(a.texcoord_indices);
    add(&a.color_channels, sizeof a.color_channels);
    add_vector(a.colors);
    add_vector(a.face_groups);
    add_vector(a.face_materials);
    for (const auto* names : {&a.group_names, &a.material_names}) {
      for (const std::string& name : *names) add(name.c_str(), name.size() + 1);
    }
    add(a.material_library.c_str(), a.material_library.size() + 1);
  }
  const uint64_t hash = XXH64_digest(state);
  XXH64_freeState(state);
  return hash;
}

namespace {

// Writes the seconds since the previous lap into a ReconstructTimings field (when asked for).
class ReconstructClock {
 public:
  explicit ReconstructClock(ReconstructTimings* timings) : timings_(timings), lap_(Clock::now()) {}
  void Record(double ReconstructTimings::*field) {
    const Clock::time_point now = Clock::now();
    if (timings_ != nullptr) timings_->*field = std::chrono::duration<double>(now - lap_).count();
    lap_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  ReconstructTimings* timings_;
  Clock::time_point lap_;
};

}  // namespace

Result<Eigen::SparseMatrix<double>> DecodedLaplacian(const DecodedSymbols& symbols) {
  const laplacian::MeshTopology& topology = *symbols.topology;
  const StreamParameters& parameters = symbols.parameters;
  switch (parameters.laplacian) {
    case LaplacianKind::kDd:
      return SymmetricLaplacianFromWeights(topology, symbols.weights, parameters.weight_bits);
    case LaplacianKind::kDdAsymmetric:
      return AsymmetricLaplacianFromWeights(topology, symbols.weights, parameters.weight_bits);
    case LaplacianKind::kMeanValueAverage:
    case LaplacianKind::kCotanAverage: {
      const Eigen::MatrixXd average =
          DequantizeAverageFrame(symbols.average_frame->spec, symbols.average_frame->coordinates);
      return GeometricLaplacian(parameters.laplacian, topology, average);
    }
    case LaplacianKind::kTutte:
    case LaplacianKind::kKirchhoff:
      return GeometricLaplacian(parameters.laplacian, topology, Eigen::MatrixXd());
    case LaplacianKind::kCotan:
    case LaplacianKind::kCotanArea:
    case LaplacianKind::kSymCotan:
    case LaplacianKind::kMeanValue:
      break;
  }
  return Status(StatusCode::kInternal, "a stream parameter holds a kind no stream has");
}

Result<AnchoredSolver> FactorNormalEquations(const DecodedSymbols& symbols,
                                             ReconstructTimings* timings) {
  ReconstructClock clock(timings);
  const StreamParameters& parameters = symbols.parameters;
  DDC_ASSIGN_OR_RETURN(Eigen::SparseMatrix<double> L, DecodedLaplacian(symbols));
  clock.Record(&ReconstructTimings::operator_s);
  DDC_ASSIGN_OR_RETURN(
      AnchoredSolver solver,
      AnchoredSolver::Factor(std::move(L), symbols.anchors.indices, parameters.anchor_weight));
  clock.Record(&ReconstructTimings::factor_s);
  return solver;
}

Result<DecodedModel> Reconstruct(const DecodedSymbols& symbols, ReconstructTimings* timings,
                                 unsigned threads) {
  DDC_ASSIGN_OR_RETURN(const AnchoredSolver solver, FactorNormalEquations(symbols, timings));
  // A column's solve reads the whole factor: about 50 entries of L per vertex on meshes.
  const double solve_work = 50.0 * static_cast<double>(symbols.deltas.rows()) *
                            static_cast<double>(symbols.deltas.cols());
  const unsigned solve_threads = solve_work >= kMinMultiplyAddsForThreads ? threads : 1;
  ReconstructClock clock(timings);
  const StreamParameters& parameters = symbols.parameters;
  const double step = parameters.delta_step;
  DecodedModel model;
  DDC_ASSIGN_OR_RETURN(
      model.coefficients,
      solver.Solve(symbols.deltas, symbols.anchors.quantized_coefficients, step, solve_threads));
  clock.Record(&ReconstructTimings::solve_s);
  model.mean = pca::DequantizeMean(symbols.basis);
  model.basis = pca::DequantizeBasis(symbols.basis);
  clock.Record(&ReconstructTimings::basis_s);
  return model;
}

}  // namespace codec

Result<StreamInfo> PeekStreamInfo(const uint8_t* data, size_t size) {
  DDC_FAIL_IF(data == nullptr && size > 0, kInvalidArgument, "null data with nonzero size");
  DDC_ASSIGN_OR_RETURN(const bitstream::ContainerHeader header,
                       bitstream::ReadContainerHeader(data, size));
  StreamInfo info;
  info.format_version = header.format_version;
  info.num_vertices = header.num_vertices;
  info.num_triangles = header.num_triangles;
  info.num_frames = header.num_frames;
  info.basis_size = header.basis_size;
  DDC_ASSIGN_OR_RETURN(info.order, codec::OrderModeFromHeaderFlags(header.flags));
  info.vertex_order_kept = KeepsVertexOrder(info.order);
  DDC_ASSIGN_OR_RETURN(info.laplacian, codec::LaplacianKindFromHeaderFlags(header.flags));
  return info;
}

namespace {

// The decoded metadata chunk (empty without one) and the header's frame count.
struct StreamMetadataChunk {
  bitstream::Metadata metadata;
  uint32_t num_frames = 0;
};

Result<StreamMetadataChunk> ReadMetadataChunk(const uint8_t* data, size_t size,
                                              const DecoderLimits& limits) {
  DDC_FAIL_IF(data == nullptr && size > 0, kInvalidArgument, "null data with nonzero size");
  DDC_ASSIGN_OR_RETURN(const bitstream::ContainerView view,
                       codec::ReadCodecContainer(data, size, limits));
  StreamMetadataChunk result;
  result.num_frames = view.header.num_frames;
  const bitstream::ChunkView* chunk = view.Find(static_cast<uint32_t>(codec::ChunkId::kMetadata));
  if (chunk == nullptr) return result;
  DDC_ASSIGN_OR_RETURN(result.metadata,
                       codec::InChunk(codec::ChunkId::kMetadata,
                                      bitstream::DecodeMetadata(chunk->data, chunk->size)));
  return result;
}

}  // namespace

Result<std::vector<std::pair<std::string, std::string>>> ReadStreamMetadata(
    const uint8_t* data, size_t size, const DecoderLimits& limits) {
  DDC_ASSIGN_OR_RETURN(StreamMetadataChunk chunk, ReadMetadataChunk(data, size, limits));
  std::vector<std::pair<std::string, std::string>> entries;
  for (auto& entry : chunk.metadata) {
    if (entry.first != codec::kFrameNamesKey && entry.first != codec::kFrameTimesKey) {
      entries.push_back(std::move(entry));
    }
  }
  return entries;
}

Result<std::vector<std::string>> ReadStreamFrameNames(const uint8_t* data, size_t size,
                                                      const DecoderLimits& limits) {
  DDC_ASSIGN_OR_RETURN(const StreamMetadataChunk chunk, ReadMetadataChunk(data, size, limits));
  return codec::FrameNamesFromMetadata(chunk.metadata, chunk.num_frames);
}

Result<std::vector<double>> ReadStreamFrameTimes(const uint8_t* data, size_t size,
                                                 const DecoderLimits& limits) {
  DDC_ASSIGN_OR_RETURN(const StreamMetadataChunk chunk, ReadMetadataChunk(data, size, limits));
  return codec::FrameTimesFromMetadata(chunk.metadata, chunk.num_frames);
}

struct FrameDecoder::Model {
  uint32_t num_frames = 0;
  unsigned threads = 0;
  std::vector<uint32_t> triangles;
  std::vector<std::string> frame_names;
  std::vector<double> frame_times;
  MeshAttributes attributes;
  codec::DecodedModel model;
};

Result<FrameDecoder> FrameDecoder::Open(const uint8_t* data, size_t size,
                                        const DecoderLimits& limits,
                                        const DecoderOptions& options) {
  try {
    auto model = std::make_shared<Model>();
    model->threads = options.threads;
    {
      // The symbols (deltas, topology, weights) die here, before any frame is synthesized.
      DDC_ASSIGN_OR_RETURN(codec::DecodedSymbols symbols, codec::DecodeSymbols(data, size, limits));
      Result<codec::DecodedModel> reconstructed =
          codec::Reconstruct(symbols, nullptr, options.threads);
      // Every value Reconstruct sees came from the stream, already range-checked: an argument
      // the solver still refuses (a non-finite matrix entry) is the stream's fault.
      if (reconstructed.status().code() == StatusCode::kInvalidArgument) {
        return Status(StatusCode::kCorruptData,
                      "reconstruction: " + reconstructed.status().message());
      }
      DDC_ASSIGN_OR_RETURN(model->model, std::move(reconstructed));
      model->num_frames = symbols.header.num_frames;
      if (symbols.attributes) {
        model->triangles = std::move(symbols.attributes->triangles);
        model->attributes = std::move(symbols.attributes->attributes);
      } else {
        model->triangles = std::move(symbols.triangles);
      }
      model->frame_names = std::move(symbols.frame_names);
      model->frame_times = std::move(symbols.frame_times);
    }
    return FrameDecoder(std::move(model));
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory while decoding");
  }
}

uint32_t FrameDecoder::num_vertices() const {
  return static_cast<uint32_t>(model_->model.coefficients.rows());
}
uint32_t FrameDecoder::num_frames() const { return model_->num_frames; }
const std::vector<uint32_t>& FrameDecoder::triangles() const { return model_->triangles; }
const std::vector<std::string>& FrameDecoder::frame_names() const { return model_->frame_names; }
const std::vector<double>& FrameDecoder::frame_times() const { return model_->frame_times; }
const MeshAttributes& FrameDecoder::attributes() const { return model_->attributes; }

Status FrameDecoder::DecodeFrames(uint32_t first_frame, uint32_t frame_count,
                                  float* positions) const {
  const uint32_t F = model_->num_frames;
  DDC_RETURN_IF_ERROR(codec::CheckFrameRange(first_frame, frame_count, F));
  DDC_FAIL_IF(positions == nullptr, kInvalidArgument, "null output positions");
  try {
    DDC_RETURN_IF_ERROR(codec::SynthesizeFrames(model_->model, F, first_frame, frame_count,
                                                model_->threads, positions));
    DDC_RETURN_IF_ERROR(
        codec::CheckFramesFinite(positions, first_frame, frame_count, num_vertices()));
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory while synthesizing frames");
  }
  return OkStatus();
}

Result<AnimatedMesh> FrameDecoder::Frames(uint32_t first_frame, uint32_t frame_count) const {
  const uint32_t F = model_->num_frames;
  DDC_RETURN_IF_ERROR(codec::CheckFrameRange(first_frame, frame_count, F));
  try {
    AnimatedMesh out;
    out.num_vertices = num_vertices();
    out.num_frames = frame_count;
    out.positions.resize(size_t{frame_count} * out.num_vertices * 3);
    DDC_RETURN_IF_ERROR(DecodeFrames(first_frame, frame_count, out.positions.data()));
    out.triangles = model_->triangles;
    out.attributes = model_->attributes;
    if (!model_->frame_names.empty()) {
      out.frame_names.assign(model_->frame_names.begin() + first_frame,
                             model_->frame_names.begin() + first_frame + frame_count);
    }
    if (!model_->frame_times.empty()) {
      out.frame_times.assign(model_->frame_times.begin() + first_frame,
                             model_->frame_times.begin() + first_frame + frame_count);
    }
    return out;
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory while decoding");
  }
}

Result<AnimatedMesh> Decode(const uint8_t* data, size_t size, const DecoderLimits& limits,
                            const DecoderOptions& options) {
  return DecodeFrames(data, size, 0, ~0u, limits, options);
}

Result<AnimatedMesh> DecodeFrames(const uint8_t* data, size_t size, uint32_t first_frame,
                                  uint32_t frame_count, const DecoderLimits& limits,
                                  const DecoderOptions& options) {
  // A bad range fails before the solve.
  DDC_ASSIGN_OR_RETURN(const StreamInfo info, PeekStreamInfo(data, size));
  const uint32_t F = info.num_frames;
  // A stream without frames is corrupt, not a bad request: say so before checking the range.
  DDC_FAIL_IF(F == 0, kCorruptData, "header: zero frames");
  if (frame_count == ~0u) {
    DDC_FAIL_IF(first_frame > F, kInvalidArgument, "first frame beyond the stream's frames");
    frame_count = F - first_frame;
  }
  DDC_RETURN_IF_ERROR(codec::CheckFrameRange(first_frame, frame_count, F));
  DDC_ASSIGN_OR_RETURN(const FrameDecoder decoder, FrameDecoder::Open(data, size, limits, options));
  return decoder.Frames(first_frame, frame_count);
}

}  // namespace ddc
