// SPDX-License-Identifier: Apache-2.0
// Encoding of a triangle mesh's connectivity into the payload of the .ddm connectivity chunk:
// Draco's Edgebreaker for the topology, plus what Draco cannot give back (the vertex order,
// the face order and corner rotation, faces Draco drops, vertices it splits or drops), so that
// DecodeConnectivity() returns exactly the input. Normative format: docs/FORMAT.md,
// "Connectivity".
#ifndef DDC_CONNECTIVITY_CONNECTIVITY_ENCODER_H_
#define DDC_CONNECTIVITY_CONNECTIVITY_ENCODER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "connectivity/connectivity_shared.h"
#include "ddcodec/status.h"

namespace ddc::connectivity {

struct ConnectivityOptions {
  // kAll: the decoder returns the input exactly (vertex order, face order, corner order).
  // kVertices: the payload omits the face stream; the decoder returns the input's vertex
  // numbering and the faces in Draco's order and corner rotation (each face a cyclic rotation of
  // an input face), then the faces Draco cannot take, in input order, with their corners as
  // given. The encoder reports the face relabelling (face_order).
  // kNone: the payload omits both order streams; the decoder returns the same mesh relabelled
  // in Draco's order (vertices: Draco's point order with split points merged, then the
  // vertices no Draco face uses, in input order; faces as in kVertices), and the encoder
  // reports the relabelling so the codec can reorder positions to match.
  OrderMode keep_order = OrderMode::kAll;
};

// Bytes of the payload by part; they add up to payload.size().
struct ConnectivityByteCounts {
  size_t draco = 0;               // the embedded Draco buffer (connectivity + ~29-byte attribute)
  size_t vertex_permutation = 0;  // vertex order stream (0 in kNone)
  size_t face_permutation = 0;    // face order and corner rotation stream (0 unless kAll)
  size_t side_info = 0;           // header, split-vertex map in kNone, side faces
};

struct ConnectivityEncoding {
  std::vector<uint8_t> payload;  // the chunk payload; its end is given by the container
  // The decoder's numbering, where it is not the input's:
  //   vertex_order[new_index] = input vertex index   (kNone only; num_vertices entries, a
  //                                                   permutation)
  //   face_order[new_face]    = input face index     (kVertices and kNone; num_faces entries,
  //                                                   a permutation)
  std::vector<uint32_t> vertex_order;
  std::vector<uint32_t> face_order;
  ConnectivityByteCounts bytes;
};

// Encodes num_vertices vertices and triangles (3 indices per face, 0-based, each <
// num_vertices; orientation = corner order). Any triangle list is accepted: repeated indices
// in a face, duplicate faces, unreferenced vertices, non-manifold edges and vertices,
// inconsistent orientation, many components, no faces at all. The result decodes (by
// DecodeConnectivity) to exactly the input with OrderMode::kAll, else to the relabelling
// described at ConnectivityOptions::keep_order. The encoder decodes its own payload and
// compares before returning.
// Errors: kInvalidArgument (an unknown order mode, triangles.size() not a multiple of 3, an index
// out of range, more than 2^30 vertices or 2^28 faces), kResourceExhausted (allocation failed),
// kInternal (Draco failed in an unexpected way or the self-check failed: a bug). Deterministic
// (same input and options, same bytes). Thread-safe; no shared state.
Result<ConnectivityEncoding> EncodeConnectivity(uint32_t num_vertices,
                                                const std::vector<uint32_t>& triangles,
                                                const ConnectivityOptions& opts = {});

}  // namespace ddc::connectivity

#endif  // DDC_CONNECTIVITY_CONNECTIVITY_ENCODER_H_
