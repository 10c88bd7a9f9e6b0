// SPDX-License-Identifier: Apache-2.0
// Decoding of the connectivity chunk payload written by EncodeConnectivity().
// Normative format: docs/FORMAT.md, "Connectivity".
#ifndef DDC_CONNECTIVITY_CONNECTIVITY_DECODER_H_
#define DDC_CONNECTIVITY_CONNECTIVITY_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "connectivity/connectivity_shared.h"
#include "ddcodec/status.h"

namespace ddc::connectivity {

// Upper bounds checked against the payload header before anything is allocated.
struct ConnectivityLimits {
  uint32_t max_vertices = 1u << 24;
  uint32_t max_faces = 1u << 25;
};

struct DecodedConnectivity {
  uint32_t num_vertices = 0;
  std::vector<uint32_t> triangles;  // 3 indices per face, each < num_vertices
  // What of the encoder input's order the payload kept: kAll gives the input exactly, the
  // others the relabelling described at ConnectivityOptions::keep_order
  // (connectivity_encoder.h).
  OrderMode order = OrderMode::kAll;
};

// Decodes exactly one payload occupying data[0, size): trailing bytes are an error.
// Errors: kTruncated (the payload ends before the sizes in its header say), kCorruptData
// (reserved flag bits or an invalid combination of them, inconsistent counts, an embedded Draco
// buffer or a coded stream that does not decode to what the header announces), kLimitExceeded (more
// vertices or faces than `limits`), kResourceExhausted (allocation failed). Safe on untrusted
// input: never reads outside the span and allocates only in proportion to counts checked against
// `limits`; the embedded Draco buffer is handed to Draco's decoder only after its header agrees
// with ours (see connectivity/README.md for what that guarantees). Thread-safe; no shared state.
Result<DecodedConnectivity> DecodeConnectivity(const uint8_t* data, size_t size,
                                               const ConnectivityLimits& limits = {});

}  // namespace ddc::connectivity

#endif  // DDC_CONNECTIVITY_CONNECTIVITY_DECODER_H_
