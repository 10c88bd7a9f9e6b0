// SPDX-License-Identifier: Apache-2.0
// Hostile streams of issue 16 §3, crafted from a real small stream: one field patched, every
// checksum rebuilt with ContainerWriter, so that what rejects them is the decoder's own
// validity rules, not the container's checksums. Shared by tests/codec/hostile_header_test.cc
// and tests/apps/make_hostile_streams.cc (which writes them for the command-line tests).
#ifndef DDC_TESTS_CODEC_HOSTILE_STREAMS_H_
#define DDC_TESTS_CODEC_HOSTILE_STREAMS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "bitstream/container_shared.h"
#include "codec/chunk_ids_shared.h"
#include "codec/stream_parameters_shared.h"

namespace ddc::test {

struct StreamChunk {
  uint32_t id;
  uint32_t flags;
  std::vector<uint8_t> payload;
};

// A stream taken apart into its header and chunks (end chunk excluded), to patch and rebuild.
struct StreamParts {
  bitstream::ContainerHeader header;
  std::vector<StreamChunk> chunks;

  std::vector<uint8_t> Bytes() const;    // with valid checksums and end chunk
  StreamChunk* Find(codec::ChunkId id);  // null when absent
  codec::StreamParameters Parameters() const;
  void SetParameters(const codec::StreamParameters& parameters);
  void SetFrameNames(const std::vector<std::string>& names);  // replaces the metadata chunk
  void SetFrameTimesValue(const std::string& value);          // replaces the metadata chunk
};

// A stream taken apart, every chunk copied (throws std::runtime_error on an invalid container).
StreamParts PartsOf(const std::vector<uint8_t>& bytes);

// The parts of a real stream: a tube of 23 vertices, `frames` frames (default 4), r = 2,
// Tutte Laplacian (no laplacian chunk), vertex order kept.
StreamParts SmallStreamParts(uint32_t frames = 4);

struct HostileStream {
  std::string name;  // file name stem for the command-line tests
  std::vector<uint8_t> bytes;
  std::string message;  // a piece of the decoder's error message
};

// Streams every decoder entry point must reject with kCorruptData (message containing
// `message`): a repeated chunk, a known chunk with the wrong required flag, absurd parameters,
// frames that overflow float32, zero frames, frame names the writer refuses, a vertex with
// more neighbours than a stream may hold.
std::vector<HostileStream> CorruptHostileStreams();

// A stream of a few hundred bytes declaring 2^20 frames of 23 vertices (100 MB of positions,
// all zero): valid, within the library's default limits, over the tools' default --max-frames.
std::vector<uint8_t> ManyFrameStream(uint32_t frames = 1u << 20);

// Metadata keys and values with a NUL, an ESC / OSC sequence, C1 controls and bytes that are
// not UTF-8 (frame names stay valid): for ddinfo's JSON and text output.
std::vector<uint8_t> HostileMetadataStream();

}  // namespace ddc::test

#endif  // DDC_TESTS_CODEC_HOSTILE_STREAMS_H_
