// SPDX-License-Identifier: Apache-2.0
// How much of the input's vertex and face order a stream keeps: one enum for the encoder's
// options, the stream's header (ddcodec/decoder.h) and the command-line tools.
#ifndef DDCODEC_ORDER_MODE_H_
#define DDCODEC_ORDER_MODE_H_

#include <cstdint>
#include <string>

#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

enum class OrderMode : uint8_t {
  // The decoded mesh is the input exactly: vertex order, face order and the corner order of
  // every face.
  kAll = 0,
  // The input's vertex order; the faces in the connectivity coder's order, each face a cyclic
  // rotation of an input face (orientation kept). The same oriented triangles as the input.
  kVertices = 1,
  // Vertices and faces in the connectivity coder's order; the library does not expose the
  // correspondence with the input.
  kNone = 2,
};

// "all", "vertices", "none"; "unknown" for a value outside the enum (never null).
DDC_EXPORT const char* OrderModeName(OrderMode mode);

// Inverse of OrderModeName. kInvalidArgument listing the three names otherwise.
DDC_EXPORT Result<OrderMode> ParseOrderMode(const std::string& name);

// True for kAll and kVertices: decoded vertex i is input vertex i.
inline bool KeepsVertexOrder(OrderMode mode) {
  return mode == OrderMode::kAll || mode == OrderMode::kVertices;
}

}  // namespace ddc

#endif  // DDCODEC_ORDER_MODE_H_
