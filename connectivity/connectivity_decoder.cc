// SPDX-License-Identifier: Apache-2.0
#include "connectivity/connectivity_decoder.h"

#include <algorithm>
#include <new>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/byte_io.h"
#include "bitstream/range_decoder.h"
#include "connectivity/connectivity_shared.h"
#include "connectivity/draco_bridge_decoder.h"
#include "connectivity/order_coding_shared.h"

namespace ddc::connectivity {
namespace {

using bitstream::AdaptiveBitModel;
using bitstream::AdaptiveFrequencyModel;
using bitstream::ByteReader;
using bitstream::ByteSpan;
using bitstream::RangeDecoder;

Status Corrupt(const std::string& what) {
  return Status(StatusCode::kCorruptData, "connectivity payload: " + what);
}

// Inverse of EncodeUniform (connectivity_encoder.cc): a value in [0, count).
uint32_t DecodeUniform(RangeDecoder& dec, uint32_t count) {
  if (count <= 1) return 0;
  if (count <= bitstream::kMaxFrequencyTotal) {
    const uint32_t t = dec.FrequencyTarget(count);
    dec.ConsumeFrequency(t, 1);
    return t;
  }
  const uint32_t high_count = ((count - 1) >> 16) + 1;
  const uint32_t high = DecodeUniform(dec, high_count);
  const uint32_t low_count = high + 1 < high_count ? 0x10000u : ((count - 1) & 0xFFFFu) + 1;
  return (high << 16) | DecodeUniform(dec, low_count);
}

// The fewest bits any value of DecodeUniform(count) consumes: floor(log2 count) when one
// frequency table holds it, else that of its high part (the last high value may leave a
// low part of a single value).
uint64_t MinUniformBits(uint32_t count) {
  if (count > bitstream::kMaxFrequencyTotal) return MinUniformBits(((count - 1) >> 16) + 1);
  uint64_t bits = 0;
  while ((uint64_t{2} << bits) <= count) ++bits;
  return bits;
}

// Inverse of EncodeBucketed for a bucket already decoded: false if the bucket cannot hold a
// value below `bound`.
bool DecodeBucketOffset(RangeDecoder& dec, uint32_t bucket, uint32_t bound, uint32_t* value) {
  if (bucket >= kNumBuckets) return false;
  const uint32_t base = BucketBase(bucket);
  if (base >= bound) return false;
  *value = base + DecodeUniform(dec, std::min(BucketSpan(bucket), bound - base));
  return true;
}

// The next kind symbol, or the kind implied when only one is possible (kNone: none is).
uint32_t DecodeKind(RangeDecoder& dec, PlacementModels& models, int context, uint32_t frontier_size,
                    uint32_t outside_size, bool unreferenced_possible) {
  if (frontier_size == 0 && outside_size == 0) {
    return unreferenced_possible ? kKindUnreferenced : kNone;
  }
  if (frontier_size == 0 && !unreferenced_possible) return kKindKey;
  return models.kind[context].Decode(dec);
}

// Inverse of EncodePlacement after the kind: the item's frontier rank or its key position.
// Returns false on an impossible symbol. *key_position receives the key position for key-coded
// items and kNone for frontier items; *item the frontier item.
template <typename Walk>
bool DecodePlacement(RangeDecoder& dec, PlacementModels& models, uint32_t kind, Walk& walk,
                     uint32_t* item, uint32_t* key_position, int* next_context) {
  if (kind >= kKindRank) {
    const uint32_t n = walk.frontier().size();
    uint32_t rank;
    if (!DecodeBucketOffset(dec, kind - kKindRank, n, &rank)) return false;
    *item = walk.frontier().ItemAtRank(rank);
    *key_position = kNone;
    *next_context = KindContextAfterRank(rank);
    return true;
  }
  if (kind != kKindKey) return false;
  const uint32_t n = walk.outside().size();
  if (n == 0) return false;
  uint32_t folded;
  if (!DecodeBucketOffset(dec, models.key_bucket.Decode(dec), n, &folded)) return false;
  const uint32_t rank = UnfoldAround(folded, std::min(walk.last_key_rank(), n - 1), n);
  walk.set_last_key_rank(rank);
  *key_position = walk.outside().Select(rank);
  *item = kNone;
  *next_context = kKindContextOther;
  return true;
}

struct Header {
  OrderMode order = OrderMode::kAll;
  bool has_draco = false;
  uint32_t num_vertices = 0;
  uint32_t num_faces = 0;
  uint32_t num_points = 0;
  uint32_t num_draco_faces = 0;
  uint32_t num_copies = 0;
  ByteSpan draco, vertex, face, side;
  uint32_t num_side_faces() const { return num_faces - num_draco_faces; }
  uint32_t num_unreferenced() const { return num_vertices - (num_points - num_copies); }
};

Result<uint32_t> ReadCount(ByteReader& in, const char* what) {
  DDC_ASSIGN_OR_RETURN(const uint64_t value, in.ReadVarint());
  if (value > 0xFFFFFFFFu) return Corrupt(std::string(what) + " does not fit 32 bits");
  return static_cast<uint32_t>(value);
}

Result<Header> ReadHeader(const uint8_t* data, size_t size, const ConnectivityLimits& limits) {
  ByteReader in(data, size);
  Header h;
  DDC_ASSIGN_OR_RETURN(const uint8_t flags, in.ReadU8());
  if (flags & ~kKnownFlags) return Corrupt("reserved flag bits set");
  const bool walk = (flags & kFlagOrderPreserved) != 0;
  const bool draco_face_order = (flags & kFlagDracoFaceOrder) != 0;
  if (draco_face_order && !walk) return Corrupt("Draco face order flag without the vertex order");
  h.order = !walk ? OrderMode::kNone : draco_face_order ? OrderMode::kVertices : OrderMode::kAll;
  h.has_draco = (flags & kFlagHasDraco) != 0;
  DDC_ASSIGN_OR_RETURN(h.num_vertices, ReadCount(in, "vertex count"));
  DDC_ASSIGN_OR_RETURN(h.num_faces, ReadCount(in, "face count"));
  if (h.num_vertices > kMaxFormatVertices || h.num_faces > kMaxFormatFaces) {
    return Corrupt("counts beyond the format's bounds");
  }
  if (h.num_vertices > limits.max_vertices || h.num_faces > limits.max_faces) {
    return Status(StatusCode::kLimitExceeded,
                  "connectivity payload: " + std::to_string(h.num_vertices) + " vertices, " +
                      std::to_string(h.num_faces) + " faces exceed the decoder limits");
  }
  if (h.num_vertices == 0 && h.num_faces > 0) return Corrupt("faces without vertices");
  uint32_t draco_size = 0;
  if (h.has_draco) {
    DDC_ASSIGN_OR_RETURN(h.num_points, ReadCount(in, "Draco point count"));
    DDC_ASSIGN_OR_RETURN(h.num_draco_faces, ReadCount(in, "Draco face count"));
    DDC_ASSIGN_OR_RETURN(h.num_copies, ReadCount(in, "split point count"));
    DDC_ASSIGN_OR_RETURN(draco_size, ReadCount(in, "Draco buffer size"));
    if (h.num_draco_faces == 0 || h.num_draco_faces > h.num_faces) {
      return Corrupt("Draco face count out of range");
    }
    if (h.num_points < 3 || uint64_t{h.num_points} > 3 * uint64_t{h.num_draco_faces} ||
        h.num_copies >= h.num_points || h.num_points - h.num_copies > h.num_vertices) {
      return Corrupt("Draco point or split counts out of range");
    }
    if (draco_size == 0) return Corrupt("empty Draco buffer");
  }
  DDC_ASSIGN_OR_RETURN(const uint32_t vertex_size, ReadCount(in, "vertex stream size"));
  DDC_ASSIGN_OR_RETURN(const uint32_t face_size, ReadCount(in, "face stream size"));
  DDC_ASSIGN_OR_RETURN(const uint32_t side_size, ReadCount(in, "side stream size"));
  const bool want_vertex = h.order != OrderMode::kNone ? h.num_points > 0 : h.num_copies > 0;
  const bool want_face = h.order == OrderMode::kAll && h.has_draco;
  const bool want_side = h.num_side_faces() > 0;
  if ((vertex_size > 0) != want_vertex || (face_size > 0) != want_face ||
      (side_size > 0) != want_side) {
    return Corrupt("stream sizes disagree with the counts");
  }
  DDC_ASSIGN_OR_RETURN(h.draco, in.ReadBytes(draco_size));
  DDC_ASSIGN_OR_RETURN(h.vertex, in.ReadBytes(vertex_size));
  DDC_ASSIGN_OR_RETURN(h.face, in.ReadBytes(face_size));
  DDC_ASSIGN_OR_RETURN(h.side, in.ReadBytes(side_size));
  if (!in.AtEnd()) return Corrupt(std::to_string(in.remaining()) + " trailing bytes");
  return h;
}

// Vertex order kept (kAll, kVertices): the input vertex index of every Draco point.
Status DecodeVertexWalk(const Header& h, const std::vector<uint32_t>& draco_faces,
                        std::vector<uint32_t>* point_to_vertex) {
  RangeDecoder dec(h.vertex.data, h.vertex.size);
  const PointGraph graph = BuildPointGraph(h.num_points, draco_faces);
  VertexWalk walk(&graph, h.num_points);
  PlacementModels models;
  AdaptiveBitModel copy_flag;
  uint32_t unreferenced_left = h.num_unreferenced();
  uint32_t copies_left = h.num_copies;
  int context = kKindContextOther;
  point_to_vertex->assign(h.num_points, kNone);
  for (uint32_t v = 0; v < h.num_vertices; ++v) {
    if (!dec.ok()) break;
    const uint32_t kind = DecodeKind(dec, models, context, walk.frontier().size(),
                                     walk.outside().size(), unreferenced_left > 0);
    if (kind == kKindUnreferenced) {
      if (unreferenced_left == 0) return Corrupt("more unreferenced vertices than announced");
      --unreferenced_left;
      context = kKindContextOther;
      continue;
    }
    uint32_t point, key_position;
    if (kind == kNone ||
        !DecodePlacement(dec, models, kind, walk, &point, &key_position, &context)) {
      return Corrupt("impossible vertex placement");
    }
    if (point == kNone) point = key_position;
    walk.Assign(point, v);
    (*point_to_vertex)[point] = v;
    while (copies_left > 0 && copy_flag.Decode(dec) != 0) {
      const uint32_t copy_kind = DecodeKind(dec, models, kKindContextCopy, walk.frontier().size(),
                                            walk.outside().size(), false);
      int ignored;
      if (copy_kind == kNone ||
          !DecodePlacement(dec, models, copy_kind, walk, &point, &key_position, &ignored)) {
        return Corrupt("impossible split-point placement");
      }
      if (point == kNone) point = key_position;
      walk.Assign(point, v);
      (*point_to_vertex)[point] = v;
      --copies_left;
    }
  }
  DDC_RETURN_IF_ERROR(dec.Finish());
  if (walk.num_unassigned() != 0 || unreferenced_left != 0 || copies_left != 0) {
    return Corrupt("vertex stream does not account for every point");
  }
  return OkStatus();
}

// kNone: the decoder's vertex index of every Draco point.
Status DecodeCopyMap(const Header& h, std::vector<uint32_t>* new_of_point) {
  new_of_point->resize(h.num_points);
  if (h.num_copies == 0) {
    for (uint32_t p = 0; p < h.num_points; ++p) (*new_of_point)[p] = p;
    return OkStatus();
  }
  RangeDecoder dec(h.vertex.data, h.vertex.size);
  AdaptiveBitModel copy_flag;
  uint32_t assigned = 0;
  uint32_t copies_left = h.num_copies;
  for (uint32_t p = 0; p < h.num_points; ++p) {
    bool is_copy = false;
    if (copies_left > 0 && assigned > 0) {
      is_copy = h.num_points - p > copies_left ? copy_flag.Decode(dec) != 0 : true;
    }
    if (is_copy) {
      (*new_of_point)[p] = DecodeUniform(dec, assigned);
      --copies_left;
    } else {
      (*new_of_point)[p] = assigned++;
    }
  }
  DDC_RETURN_IF_ERROR(dec.Finish());
  if (copies_left != 0) return Corrupt("split-point map does not account for every copy");
  return OkStatus();
}

Status DecodeSideFaces(const Header& h, std::vector<uint32_t>* corners) {
  // Each corner is DecodeUniform over the V vertices, at least MinUniformBits(V) bits, and a
  // range-coded stream of n bytes carries at most 8n + 32 bits: a face count the stream cannot
  // hold is refused before the corners are allocated.
  const uint64_t num_corners = uint64_t{h.num_side_faces()} * 3;
  const uint64_t bits_per_corner = MinUniformBits(h.num_vertices);
  if (num_corners * bits_per_corner > 8 * uint64_t{h.side.size} + 64) {
    return Status(StatusCode::kTruncated,
                  "side stream too short for its " + std::to_string(h.num_side_faces()) + " faces");
  }
  corners->resize(num_corners);
  if (corners->empty()) return OkStatus();
  RangeDecoder dec(h.side.data, h.side.size);
  for (size_t i = 0; i < corners->size() && dec.ok(); ++i) {
    (*corners)[i] = DecodeUniform(dec, h.num_vertices);
  }
  return dec.Finish();
}

// kAll: the input face order and corner rotation over the pool.
Status DecodeFaceOrder(const Header& h, const std::vector<uint32_t>& pool,
                       std::vector<uint32_t>* triangles) {
  RangeDecoder dec(h.face.data, h.face.size);
  FaceOrder order(&pool, h.num_vertices);
  PlacementModels models;
  std::vector<AdaptiveFrequencyModel> rotation(kNumRotationContexts, AdaptiveFrequencyModel(3));
  int context = kKindContextOther;
  triangles->resize(size_t{h.num_faces} * 3);
  const uint32_t* previous = nullptr;
  for (uint32_t i = 0; i < h.num_faces; ++i) {
    if (!dec.ok()) break;
    const uint32_t kind =
        DecodeKind(dec, models, context, order.frontier().size(), order.outside().size(), false);
    uint32_t face, key_position;
    if (kind == kNone ||
        !DecodePlacement(dec, models, kind, order, &face, &key_position, &context)) {
      return Corrupt("impossible face placement");
    }
    if (face == kNone) face = order.FaceAtKeyPosition(key_position);
    const uint32_t* source = &pool[3 * size_t{face}];
    uint32_t* corners = &(*triangles)[3 * size_t{i}];
    if (face < h.num_draco_faces) {
      const int t = static_cast<int>(
          rotation[RotationContext(source, RotationReference(order, face, previous))].Decode(dec));
      const int shift = (MinPosition(source) - t + 3) % 3;
      for (int k = 0; k < 3; ++k) corners[k] = source[(k + shift) % 3];
    } else {
      for (int k = 0; k < 3; ++k) corners[k] = source[k];
    }
    order.Place(face, corners);
    previous = corners;
  }
  return dec.Finish();
}

Result<DecodedConnectivity> DecodeImpl(const uint8_t* data, size_t size,
                                       const ConnectivityLimits& limits) {
  DDC_ASSIGN_OR_RETURN(const Header h, ReadHeader(data, size, limits));
  DecodedConnectivity out;
  out.num_vertices = h.num_vertices;
  out.order = h.order;

  std::vector<uint32_t> draco_faces;
  if (h.has_draco) {
    DDC_ASSIGN_OR_RETURN(
        DracoFaces draco,
        DecodeDracoConnectivity(h.draco.data, h.draco.size, h.num_points, h.num_draco_faces));
    draco_faces = std::move(draco.faces);
  }
  // The vertex index of every Draco point: the input's (walk) or the coder's (copy map).
  std::vector<uint32_t> vertex_of_point;
  if (h.order == OrderMode::kNone) {
    DDC_RETURN_IF_ERROR(DecodeCopyMap(h, &vertex_of_point));
  } else if (h.has_draco) {
    DDC_RETURN_IF_ERROR(DecodeVertexWalk(h, draco_faces, &vertex_of_point));
  }
  std::vector<uint32_t> side;
  DDC_RETURN_IF_ERROR(DecodeSideFaces(h, &side));
  // Draco's faces, then the side faces: the pool the face stream orders, or the result.
  std::vector<uint32_t> pool;
  pool.reserve(size_t{h.num_faces} * 3);
  for (const uint32_t p : draco_faces) pool.push_back(vertex_of_point[p]);
  pool.insert(pool.end(), side.begin(), side.end());
  if (h.order == OrderMode::kAll && h.has_draco) {
    DDC_RETURN_IF_ERROR(DecodeFaceOrder(h, pool, &out.triangles));
  } else {
    out.triangles = std::move(pool);
  }
  return out;
}

}  // namespace

Result<DecodedConnectivity> DecodeConnectivity(const uint8_t* data, size_t size,
                                               const ConnectivityLimits& limits) {
  if (data == nullptr && size > 0) return Corrupt("null data");
  try {
    return DecodeImpl(data, size, limits);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory decoding connectivity");
  }
}

}  // namespace ddc::connectivity
