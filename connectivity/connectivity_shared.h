// SPDX-License-Identifier: Apache-2.0
// Wire constants of the connectivity chunk payload, shared by its encoder and decoder.
// Normative description: docs/FORMAT.md, "Connectivity".
#ifndef DDC_CONNECTIVITY_CONNECTIVITY_SHARED_H_
#define DDC_CONNECTIVITY_CONNECTIVITY_SHARED_H_

#include <cstdint>

namespace ddc::connectivity {

// What of the input's order a payload keeps (ConnectivityOptions::keep_order).
enum class OrderMode : uint8_t {
  kAll,       // vertex order, face order and corner rotation: the input exactly
  kVertices,  // the vertex order; faces in Draco's order and corner rotation
  kNone,      // nothing: vertices and faces in Draco's order
};

// Payload flags (first byte). Other bits are reserved: writers set them to 0, readers reject
// payloads that set them, and kFlagDracoFaceOrder without kFlagOrderPreserved.
inline constexpr uint8_t kFlagOrderPreserved = 1u << 0;  // the vertex walk is present (else the
                                                         // copy map), and the face stream unless
                                                         // kFlagDracoFaceOrder
inline constexpr uint8_t kFlagHasDraco = 1u << 1;        // an embedded Draco buffer is present
inline constexpr uint8_t kFlagDracoFaceOrder = 1u << 2;  // no face stream: Draco's face order
inline constexpr uint8_t kKnownFlags = kFlagOrderPreserved | kFlagHasDraco | kFlagDracoFaceOrder;

// Hard bounds of the format, whatever the caller's limits: Draco indexes corners with int32.
inline constexpr uint32_t kMaxFormatVertices = 1u << 30;
inline constexpr uint32_t kMaxFormatFaces = 1u << 28;

}  // namespace ddc::connectivity

#endif  // DDC_CONNECTIVITY_CONNECTIVITY_SHARED_H_
