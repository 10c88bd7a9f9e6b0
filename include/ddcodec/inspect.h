// SPDX-License-Identifier: Apache-2.0
// Where the bytes of a .ddm stream are: its chunks, their sizes and offsets, without
// decoding any payload. For tools (ddinfo) and rate-distortion reports.
#ifndef DDCODEC_INSPECT_H_
#define DDCODEC_INSPECT_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/decoder.h"
#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

// One chunk of the container (docs/FORMAT.md, "Container" and "Codec chunks").
struct StreamChunk {
  uint32_t id = 0;
  // "parameters", "connectivity", "basis" (mean and principal trajectories), "laplacian"
  // (DD weights or average frame), "anchors", "deltas", "metadata".
  std::string name;
  bool required = false;       // the chunk's `required` flag
  uint64_t offset = 0;         // of the chunk's first framing byte, from the stream start
  uint64_t payload_bytes = 0;  // payload only
  uint64_t total_bytes = 0;    // payload plus the 24 framing bytes (id .. checksum)
};

struct StreamLayout {
  StreamInfo info;                  // as PeekStreamInfo returns it
  uint64_t total_bytes = 0;         // the whole stream
  uint64_t header_bytes = 0;        // the container header
  uint64_t end_chunk_bytes = 0;     // the terminal chunk, framing included
  std::vector<StreamChunk> chunks;  // the chunks this library knows, in stream order
  // Bytes of skippable chunks this library does not know (skipped, not listed in `chunks`)
  // = total - header - end chunk - sum of chunks[].total_bytes.
  uint64_t unknown_chunk_bytes = 0;
  std::vector<uint32_t> unknown_chunk_ids;
};

// Parses the container of one complete stream and verifies its framing and every checksum
// (header, each chunk, the end chunk's whole-stream hash); chunk payloads are not decoded, so
// a stream that inspects cleanly may still fail to Decode.
// Errors: as ReadStreamMetadata: kTruncated (every strict prefix of a stream), kCorruptData
// (bad magic, checksum mismatch, trailing bytes, a repeated known chunk id, a known chunk whose
// required flag is not the format's), kUnsupportedVersion (newer format version
// or an unknown required chunk), kLimitExceeded (header counts above `limits`),
// kInvalidArgument (data null with size > 0).
// Safe on untrusted input. Thread-safe.
DDC_EXPORT Result<StreamLayout> InspectStream(const uint8_t* data, size_t size,
                                              const DecoderLimits& limits = {});

}  // namespace ddc

#endif  // DDCODEC_INSPECT_H_
