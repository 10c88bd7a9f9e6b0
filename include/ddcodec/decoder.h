// SPDX-License-Identifier: Apache-2.0
// Decoding of .ddm streams produced by ddc::Encode().
#ifndef DDCODEC_DECODER_H_
#define DDCODEC_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/export.h"
#include "ddcodec/laplacian_kind.h"
#include "ddcodec/order_mode.h"
#include "ddcodec/status.h"

namespace ddc {

// Upper bounds checked against the stream header before anything is allocated (cf. zstd's
// windowTooLarge). Raise them for huge assets.
struct DecoderLimits {
  uint32_t max_vertices = 1u << 24;
  uint32_t max_triangles = 1u << 25;
  uint32_t max_frames = 1u << 20;
  uint32_t max_basis_size = 4096;
  // Decoded positions, F x V x 3 floats, may not exceed this many bytes.
  uint64_t max_output_bytes = uint64_t{4} << 30;
};

// How to decode (not what may be decoded: that is DecoderLimits).
struct DecoderOptions {
  // Worker threads for the sparse solve and the synthesis of frames; 0 =
  // std::thread::hardware_concurrency(). The decoded frames are bit-identical for every count.
  unsigned threads = 0;
};

// What the header of a stream says, without decoding the payload.
struct StreamInfo {
  uint32_t format_version = 0;
  uint32_t num_vertices = 0;
  uint32_t num_triangles = 0;
  uint32_t num_frames = 0;
  uint32_t basis_size = 0;
  LaplacianKind laplacian = LaplacianKind::kDd;
  OrderMode order = OrderMode::kAll;  // what of the encoder input's order the stream keeps
  bool vertex_order_kept = true;      // KeepsVertexOrder(order): decoded vertex i is input vertex i
};

// Reads only the stream header; does not validate the payload.
// Errors: kTruncated (fewer bytes than a header), kCorruptData (bad magic or header
// checksum), kUnsupportedVersion (stream from a newer format version).
// Safe on untrusted input. Thread-safe.
DDC_EXPORT Result<StreamInfo> PeekStreamInfo(const uint8_t* data, size_t size);

// The encoder's options and other key/value metadata stored in the stream, in stream order,
// without the frame names and times (ReadStreamFrameNames, ReadStreamFrameTimes and Decode
// return those); empty when the
// stream has no metadata chunk.
// Errors: kInvalidArgument (data null with size > 0); the container's errors as InspectStream
// (ddcodec/inspect.h) reports them; kCorruptData for a metadata chunk that does not decode;
// kLimitExceeded when it declares more bytes than the metadata limit.
// Safe on untrusted input. Thread-safe.
DDC_EXPORT Result<std::vector<std::pair<std::string, std::string>>> ReadStreamMetadata(
    const uint8_t* data, size_t size, const DecoderLimits& limits = {});

// The frame names stored in the stream (one per frame), or empty when it stores none: the
// names Decode returns, without decoding the payload.
// Errors: as ReadStreamMetadata, and kCorruptData for names Decode refuses (a count other than
// the header's frames, a name the folder writer would refuse).
// Safe on untrusted input. Thread-safe.
DDC_EXPORT Result<std::vector<std::string>> ReadStreamFrameNames(const uint8_t* data, size_t size,
                                                                 const DecoderLimits& limits = {});

// The frame times stored in the stream (seconds, one per frame, finite and increasing), or
// empty when it stores none: the AnimatedMesh::frame_times Decode returns, without decoding
// the payload. They are the encoder input's times, exactly or (docs/FORMAT.md, "Frame
// times") to a millionth of the mean frame interval plus float32 rounding.
// Errors: as ReadStreamMetadata, and kCorruptData for times Decode refuses.
// Safe on untrusted input. Thread-safe.
DDC_EXPORT Result<std::vector<double>> ReadStreamFrameTimes(const uint8_t* data, size_t size,
                                                            const DecoderLimits& limits = {});

// Decodes exactly one complete stream; trailing bytes are kCorruptData.
// Returns positions frame-major (F x V x 3 floats) in encoder input units, triangles with 3
// vertex indices per face, and the frame names, times and mesh attributes stored by the encoder.
// With polygons (MeshAttributes::polygon_sizes) the triangles come as the polygons' fans, each
// polygon's triangles together, polygons in the order of the connectivity's triangles (with
// OrderMode::kAll: the input's polygons exactly, in their order and corner order; otherwise
// each polygon a cyclic rotation of an input polygon).
// Frames [first_frame, first_frame + frame_count) only are materialized when frame_count is
// not ~0u (kInvalidArgument when the range exceeds the stream); the rest are never
// computed.
// Errors: kTruncated, kCorruptData (also for content that checksums cannot catch: a repeated
// chunk, a known chunk with the wrong required flag, parameters outside docs/FORMAT.md's bounds,
// a decoded coordinate that is not a finite float, zero frames, frame names the folder writer
// would refuse, frame times that are not finite and increasing, attributes that break
// docs/FORMAT.md's rules), kUnsupportedVersion,
// kLimitExceeded (header exceeds `limits`), kNumericalFailure (the normal equations could not be
// factored), kResourceExhausted. Safe on untrusted input: malformed data yields an error, never a
// crash, abort or exception. Thread-safe: calls share no state.
DDC_EXPORT Result<AnimatedMesh> Decode(const uint8_t* data, size_t size,
                                       const DecoderLimits& limits = {},
                                       const DecoderOptions& options = {});
DDC_EXPORT Result<AnimatedMesh> DecodeFrames(const uint8_t* data, size_t size, uint32_t first_frame,
                                             uint32_t frame_count, const DecoderLimits& limits = {},
                                             const DecoderOptions& options = {});

// A stream decoded up to its model (triangles, mean, basis and the solved coefficients):
// the expensive part, the sparse solve, is done once by Open; frames are then synthesized on
// demand (frame f = mean + row block f of C·Bᵀ, O(V·r) each) without ever holding the whole
// animation. For players, for decoding to files frame by frame (dddec), or for random access.
// Memory: V·r + 3F·r doubles plus the triangles.
// Copies are cheap and share the immutable model; every method is const and thread-safe.
class DDC_EXPORT FrameDecoder {
 public:
  // Parses, validates and solves one complete stream. Errors and guarantees as Decode.
  // options.threads is kept for DecodeFrames and Frames too.
  static Result<FrameDecoder> Open(const uint8_t* data, size_t size,
                                   const DecoderLimits& limits = {},
                                   const DecoderOptions& options = {});

  uint32_t num_vertices() const;
  uint32_t num_frames() const;
  const std::vector<uint32_t>& triangles() const;
  // Names stored by the encoder (one per frame), or empty.
  const std::vector<std::string>& frame_names() const;
  // Times stored by the encoder (seconds, one per frame), or empty.
  const std::vector<double>& frame_times() const;
  // The mesh's attributes (polygons, texture coordinates, colours, face labels) as the stream
  // stores them, for triangles(); empty when it stores none (ddcodec/mesh_attributes.h).
  const MeshAttributes& attributes() const;

  // Writes frames [first_frame, first_frame + frame_count) to `positions`, frame-major,
  // frame_count x V x 3 floats (the AnimatedMesh::positions layout).
  // Errors: kInvalidArgument for an empty or out-of-range frame range or a null `positions`;
  // kCorruptData when a coordinate is not a finite float (the stream's model overflows it;
  // `positions` then holds garbage).
  Status DecodeFrames(uint32_t first_frame, uint32_t frame_count, float* positions) const;

  // The same frames as an AnimatedMesh, with the triangles, the attributes and the frames'
  // names and times.
  // Errors: as above, and kResourceExhausted.
  Result<AnimatedMesh> Frames(uint32_t first_frame, uint32_t frame_count) const;

 private:
  struct Model;
  explicit FrameDecoder(std::shared_ptr<const Model> model) : model_(std::move(model)) {}
  std::shared_ptr<const Model> model_;
};

}  // namespace ddc

#endif  // DDCODEC_DECODER_H_
