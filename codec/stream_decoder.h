// SPDX-License-Identifier: Apache-2.0
// The decoder in its two layers (internal; the public entry points are in ddcodec/decoder.h):
//  1. DecodeSymbols: container, chunk parsing and entropy decoding. Everything it returns is
//     integers (and the stream's own f64 parameters), bit-exact on every platform.
//  2. Reconstruct: the floating-point part, the Laplacian, the normal equations and the
//     frames. Decoders agree here within floating-point tolerance.
#ifndef DDC_CODEC_STREAM_DECODER_H_
#define DDC_CODEC_STREAM_DECODER_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bitstream/container_shared.h"
#include "codec/anchored_solver_shared.h"
#include "codec/anchors_decoder.h"
#include "codec/attributes_decoder.h"
#include "codec/average_frame_shared.h"
#include "codec/stream_parameters_shared.h"
#include "ddcodec/decoder.h"
#include "laplacian/mesh_topology.h"
#include "pca/basis_shared.h"

namespace ddc::codec {

struct DecodedSymbols {
  bitstream::ContainerHeader header;
  StreamParameters parameters;
  std::vector<uint32_t> triangles;
  std::optional<laplacian::MeshTopology> topology;  // of `triangles`; always set on success
  pca::QuantizedBasis basis;
  std::vector<int32_t> weights;                      // dd: per edge; dd-asym: per ring slot
  std::optional<AverageFrameGridded> average_frame;  // mv-average, cotan-average
  DecodedAnchors anchors;
  Eigen::MatrixXi deltas;  // V x r
  std::vector<std::string> frame_names;
  std::vector<double> frame_times;  // seconds; empty when the stream stores none
  // The attributes chunk (version 6 on), with the output triangles; absent without one.
  std::optional<DecodedAttributes> attributes;
};

// Errors: as Decode() in ddcodec/decoder.h, except kNumericalFailure. Safe on untrusted input.
Result<DecodedSymbols> DecodeSymbols(const uint8_t* data, size_t size, const DecoderLimits& limits);

// XXH64 over every entropy-decoded integer, in a fixed order (golden files pin it).
uint64_t SymbolLayerHash(const DecodedSymbols& symbols);

struct DecodedModel {
  Eigen::VectorXd mean;          // 3F
  Eigen::MatrixXd basis;         // 3F x r
  Eigen::MatrixXd coefficients;  // V x r
};

// Where Reconstruct's time goes (seconds; for benchmarks).
struct ReconstructTimings {
  double operator_s = 0.0;  // the Laplacian from the weights or the average frame
  double factor_s = 0.0;    // N = L̃ᵀL̃ and its sparse Cholesky factorization
  double solve_s = 0.0;     // the r right-hand sides
  double basis_s = 0.0;     // dequantizing the mean and the basis
};
// Errors: kNumericalFailure when the normal equations cannot be factored.
// threads: workers of the solve (0 = all cores); the model does not depend on the count.
Result<DecodedModel> Reconstruct(const DecodedSymbols& symbols,
                                 ReconstructTimings* timings = nullptr, unsigned threads = 1);
// The stream's Laplacian L (V x V) from its weights, average frame or kind. Errors as
// Reconstruct's.
Result<Eigen::SparseMatrix<double>> DecodedLaplacian(const DecodedSymbols& symbols);
// Reconstruct's first half: the Laplacian from the symbols and the factored normal equations
// (timings: operator_s, factor_s). Errors as Reconstruct's.
Result<AnchoredSolver> FactorNormalEquations(const DecodedSymbols& symbols,
                                             ReconstructTimings* timings = nullptr);

}  // namespace ddc::codec

#endif  // DDC_CODEC_STREAM_DECODER_H_
