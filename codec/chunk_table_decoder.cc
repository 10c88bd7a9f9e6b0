// SPDX-License-Identifier: Apache-2.0
#include "codec/chunk_table_decoder.h"

#include <string>

#include "base/status_macros.h"
#include "bitstream/container_shared.h"
#include "codec/chunk_ids_shared.h"

namespace ddc::codec {
namespace {

// The registry with its report names and the flag FORMAT.md gives each id.
struct KnownChunk {
  ChunkId id;
  const char* name;
  bool required;
};
constexpr KnownChunk kKnownChunks[] = {
    {ChunkId::kParameters, "parameters", true}, {ChunkId::kConnectivity, "connectivity", true},
    {ChunkId::kBasis, "basis", true},           {ChunkId::kLaplacian, "laplacian", true},
    {ChunkId::kAnchors, "anchors", true},       {ChunkId::kDeltas, "deltas", true},
    {ChunkId::kMetadata, "metadata", false},    {ChunkId::kAttributes, "attributes", false},
};

const KnownChunk* FindKnown(uint32_t id) {
  for (const KnownChunk& k : kKnownChunks) {
    if (static_cast<uint32_t>(k.id) == id) return &k;
  }
  return nullptr;
}

std::string Describe(const bitstream::ChunkView& chunk) {
  return "chunk #" + std::to_string(chunk.index) + " (id " + std::to_string(chunk.id) + ", " +
         KnownChunkName(chunk.id) + ")";
}

}  // namespace

const std::vector<uint32_t>& KnownChunkIds() {
  static const std::vector<uint32_t> ids = [] {
    std::vector<uint32_t> out;
    for (const KnownChunk& k : kKnownChunks) out.push_back(static_cast<uint32_t>(k.id));
    return out;
  }();
  return ids;
}

const char* KnownChunkName(uint32_t id) {
  const KnownChunk* known = FindKnown(id);
  return known != nullptr ? known->name : "unknown";
}

bitstream::ContainerLimits ToContainerLimits(const DecoderLimits& limits) {
  bitstream::ContainerLimits c;
  c.max_vertices = limits.max_vertices;
  c.max_triangles = limits.max_triangles;
  c.max_frames = limits.max_frames;
  c.max_basis_size = limits.max_basis_size;
  return c;
}

Status CheckChunkTable(const bitstream::ContainerView& view) {
  // view.chunks holds known ids only, at most 8 distinct: the quadratic scan stops at the
  // first repeat, so it never runs past 9 chunks.
  for (size_t i = 0; i < view.chunks.size(); ++i) {
    const bitstream::ChunkView& chunk = view.chunks[i];
    for (size_t j = 0; j < i; ++j) {
      DDC_FAIL_IF(view.chunks[j].id == chunk.id, kCorruptData,
                  Describe(chunk) + " repeats chunk #" + std::to_string(view.chunks[j].index) +
                      ": each chunk id appears at most once");
    }
    const KnownChunk* known = FindKnown(chunk.id);
    DDC_FAIL_IF(known == nullptr, kInternal, Describe(chunk) + " listed as known");
    DDC_FAIL_IF(chunk.required() != known->required, kCorruptData,
                Describe(chunk) + ": required flag " + (chunk.required() ? "set" : "clear") +
                    ", the format gives this chunk " +
                    (known->required ? "required" : "skippable"));
  }
  return OkStatus();
}

Result<bitstream::ContainerView> ReadCodecContainer(const uint8_t* data, size_t size,
                                                    const DecoderLimits& limits) {
  DDC_ASSIGN_OR_RETURN(
      bitstream::ContainerView view,
      bitstream::ReadContainer(data, size, ToContainerLimits(limits), KnownChunkIds()));
  DDC_RETURN_IF_ERROR(CheckChunkTable(view));
  return view;
}

}  // namespace ddc::codec
