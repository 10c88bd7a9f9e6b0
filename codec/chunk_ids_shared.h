// SPDX-License-Identifier: Apache-2.0
// The codec's registry of container chunk ids (docs/FORMAT.md, "Codec chunks"). The
// container layer treats ids as opaque numbers; their meaning lives here.
// Append only, never renumber.
#ifndef DDC_CODEC_CHUNK_IDS_SHARED_H_
#define DDC_CODEC_CHUNK_IDS_SHARED_H_

#include <cstdint>

namespace ddc::codec {

enum class ChunkId : uint32_t {
  kParameters = 1,    // required: Laplacian kind, quantization parameters
  kConnectivity = 2,  // required: triangles (connectivity/)
  kBasis = 3,         // required: mean trajectory and principal trajectories (pca/)
  kLaplacian = 4,     // required for kinds that send data: DD weights or the average frame
  kAnchors = 5,       // required: anchor indices and their quantized coefficients
  kDeltas = 6,        // required: quantized δ-trajectories
  kMetadata = 7,      // skippable: frame names, encoder version and options
  kAttributes = 8,    // skippable (version 6 on): polygons, texture coordinates, colours, labels
};

}  // namespace ddc::codec

#endif  // DDC_CODEC_CHUNK_IDS_SHARED_H_
