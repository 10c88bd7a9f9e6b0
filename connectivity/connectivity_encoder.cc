// SPDX-License-Identifier: Apache-2.0
#include "connectivity/connectivity_encoder.h"

#include <algorithm>
#include <array>
#include <map>
#include <new>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/byte_io.h"
#include "bitstream/range_encoder.h"
#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_shared.h"
#include "connectivity/draco_bridge_encoder.h"
#include "connectivity/order_coding_shared.h"

namespace ddc::connectivity {
namespace {

using bitstream::AdaptiveBitModel;
using bitstream::AdaptiveFrequencyModel;
using bitstream::ByteWriter;
using bitstream::RangeEncoder;

// value uniformly in [0, count); nothing is coded when count <= 1 (docs/FORMAT.md, "Uniform").
void EncodeUniform(RangeEncoder& enc, uint32_t value, uint32_t count) {
  if (count <= 1) return;
  if (count <= bitstream::kMaxFrequencyTotal) {
    enc.EncodeFrequency(value, 1, count);
    return;
  }
  const uint32_t high_count = ((count - 1) >> 16) + 1;
  const uint32_t high = value >> 16;
  enc.EncodeFrequency(high, 1, high_count);
  const uint32_t low_count = high + 1 < high_count ? 0x10000u : ((count - 1) & 0xFFFFu) + 1;
  EncodeUniform(enc, value & 0xFFFFu, low_count);
}

// value in [0, bound) as bucket symbol (model) plus uniform offset within the bucket.
void EncodeBucketed(RangeEncoder& enc, AdaptiveFrequencyModel& model, uint32_t symbol_offset,
                    uint32_t value, uint32_t bound) {
  const uint32_t bucket = BucketOf(value);
  model.Encode(enc, symbol_offset + bucket);
  const uint32_t base = BucketBase(bucket);
  EncodeUniform(enc, value - base, std::min(BucketSpan(bucket), bound - base));
}

// Codes which item of a placement sequence comes next: by frontier rank, or by its position
// among the items outside the frontier (in key order) relative to the previous such item.
// No kind symbol is coded when the decoder can infer kKindKey: empty frontier and no
// unreferenced vertex possible (docs/FORMAT.md, "Placements"). Returns the next kind context.
template <typename Walk>
int EncodePlacement(RangeEncoder& enc, PlacementModels& models, int context, Walk& walk,
                    uint32_t item, uint32_t key_position, bool unreferenced_possible) {
  const RecencyFrontier& frontier = walk.frontier();
  if (frontier.Contains(item)) {
    const uint32_t rank = frontier.RankOf(item);
    EncodeBucketed(enc, models.kind[context], kKindRank, rank, frontier.size());
    return KindContextAfterRank(rank);
  }
  if (frontier.size() > 0 || unreferenced_possible) models.kind[context].Encode(enc, kKindKey);
  const OrderedSubset& outside = walk.outside();
  const uint32_t n = outside.size();
  const uint32_t rank = outside.Rank(key_position);
  const uint32_t predicted = std::min(walk.last_key_rank(), n - 1);
  EncodeBucketed(enc, models.key_bucket, 0, FoldAround(rank, predicted, n), n);
  walk.set_last_key_rank(rank);
  return kKindContextOther;
}

std::vector<uint8_t> FinishStream(ByteWriter& writer, RangeEncoder& enc) {
  enc.Finish();
  return writer.Take();
}

// Everything the streams need, derived from the input and Draco's result.
struct Plan {
  uint32_t num_vertices = 0;
  uint32_t num_faces = 0;
  bool has_draco = false;
  DracoConnectivity draco;                  // when has_draco
  std::vector<uint32_t> draco_face_source;  // per Draco face: its input face
  std::vector<uint32_t> side_faces;         // input faces Draco does not carry, in input order
  uint32_t num_copies = 0;                  // Draco points beyond the first of each vertex
  uint32_t num_unreferenced = 0;            // input vertices without a Draco point
};

// Rotates a face so that its smallest index comes first (cyclic order kept).
std::array<uint32_t, 3> CanonicalRotation(uint32_t a, uint32_t b, uint32_t c) {
  if (b < a && b <= c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

// Matches Draco's faces to input faces (same corners, same cyclic order). False when Draco
// returned a face that is not one of the input faces.
bool MatchDracoFaces(const std::vector<uint32_t>& triangles,
                     const std::vector<uint32_t>& candidate_faces, Plan* plan) {
  std::map<std::array<uint32_t, 3>, std::vector<uint32_t>> by_key;
  for (const uint32_t f : candidate_faces) {
    by_key[CanonicalRotation(triangles[3 * size_t{f}], triangles[3 * size_t{f} + 1],
                             triangles[3 * size_t{f} + 2])]
        .push_back(f);
  }
  for (auto& entry : by_key) std::reverse(entry.second.begin(), entry.second.end());
  const std::vector<uint32_t>& faces = plan->draco.faces;
  const std::vector<uint32_t>& to_input = plan->draco.point_to_input;
  const size_t num_draco_faces = faces.size() / 3;
  plan->draco_face_source.resize(num_draco_faces);
  std::vector<uint8_t> carried(plan->num_faces, 0);
  for (size_t j = 0; j < num_draco_faces; ++j) {
    auto it = by_key.find(CanonicalRotation(to_input[faces[3 * j]], to_input[faces[3 * j + 1]],
                                            to_input[faces[3 * j + 2]]));
    if (it == by_key.end() || it->second.empty()) return false;
    plan->draco_face_source[j] = it->second.back();  // input order among equal faces
    carried[it->second.back()] = 1;
    it->second.pop_back();
  }
  plan->side_faces.clear();
  for (uint32_t f = 0; f < plan->num_faces; ++f) {
    if (!carried[f]) plan->side_faces.push_back(f);
  }
  return true;
}

// Copies of one face (same corners in the same cyclic order) beyond the first kMaxDracoCopies
// are side faces. Draco makes every copy a component of its own (three points, coded as copies
// of their vertices): 10^6 copies of one triangle took 10 s and 3.9 MB that way, against 4.8
// bits a copy as a side face of a 3-vertex mesh. Meshes with fewer copies are unchanged.
constexpr uint32_t kMaxDracoCopies = 256;

// Per face: 1 when it is such an excess copy. Only faces whose three vertices are each in more
// than kMaxDracoCopies triangles can be one, so ordinary meshes sort nothing.
std::vector<uint8_t> ExcessCopies(uint32_t num_vertices, const std::vector<uint32_t>& triangles) {
  const uint32_t num_faces = static_cast<uint32_t>(triangles.size() / 3);
  std::vector<uint8_t> excess(num_faces, 0);
  std::vector<uint32_t> corners(num_vertices, 0);
  for (const uint32_t v : triangles) ++corners[v];
  std::vector<std::array<uint32_t, 4>> keys;  // canonical rotation, then the face
  for (uint32_t f = 0; f < num_faces; ++f) {
    const uint32_t* c = &triangles[3 * size_t{f}];
    if (corners[c[0]] <= kMaxDracoCopies || corners[c[1]] <= kMaxDracoCopies ||
        corners[c[2]] <= kMaxDracoCopies) {
      continue;
    }
    const std::array<uint32_t, 3> key = CanonicalRotation(c[0], c[1], c[2]);
    keys.push_back({key[0], key[1], key[2], f});
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    while (j < keys.size() && std::equal(keys[j].begin(), keys[j].begin() + 3, keys[i].begin())) {
      if (j - i >= kMaxDracoCopies) excess[keys[j][3]] = 1;  // in face order within the run
      ++j;
    }
    i = j;
  }
  return excess;
}

Result<Plan> MakePlan(uint32_t num_vertices, const std::vector<uint32_t>& triangles) {
  Plan plan;
  plan.num_vertices = num_vertices;
  plan.num_faces = static_cast<uint32_t>(triangles.size() / 3);
  // Faces with a repeated index are degenerate for Draco (it drops them): side faces; so are
  // excess copies.
  const std::vector<uint8_t> excess = ExcessCopies(num_vertices, triangles);
  std::vector<uint32_t> candidates;
  std::vector<uint32_t> candidate_triangles;
  for (uint32_t f = 0; f < plan.num_faces; ++f) {
    const uint32_t* c = &triangles[3 * size_t{f}];
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0] || excess[f]) continue;
    candidates.push_back(f);
    candidate_triangles.insert(candidate_triangles.end(), c, c + 3);
  }
  if (!candidates.empty()) {
    Result<DracoConnectivity> draco = EncodeDracoConnectivity(num_vertices, candidate_triangles);
    if (!draco.ok() && draco.status().code() != StatusCode::kInternal) return draco.status();
    if (draco.ok()) {
      plan.draco = std::move(draco).value();
      plan.has_draco = MatchDracoFaces(triangles, candidates, &plan);
    }
    // Otherwise Draco failed or changed the faces: carry every face as a side face.
  }
  if (!plan.has_draco) {
    plan.draco = DracoConnectivity();
    plan.draco_face_source.clear();
    plan.side_faces.resize(plan.num_faces);
    for (uint32_t f = 0; f < plan.num_faces; ++f) plan.side_faces[f] = f;
  }
  std::vector<uint8_t> seen(num_vertices, 0);
  uint32_t distinct = 0;
  for (const uint32_t v : plan.draco.point_to_input) {
    if (!seen[v]) {
      seen[v] = 1;
      ++distinct;
    }
  }
  plan.num_copies = plan.draco.num_points - distinct;
  plan.num_unreferenced = num_vertices - distinct;
  return plan;
}

// Draco points of each input vertex, in point order (CSR).
struct PointsOfVertex {
  std::vector<uint32_t> offsets;
  std::vector<uint32_t> points;
};
PointsOfVertex GroupPoints(const Plan& plan) {
  PointsOfVertex g;
  g.offsets.assign(size_t{plan.num_vertices} + 1, 0);
  for (const uint32_t v : plan.draco.point_to_input) ++g.offsets[v + 1];
  for (uint32_t v = 0; v < plan.num_vertices; ++v) g.offsets[v + 1] += g.offsets[v];
  g.points.resize(plan.draco.point_to_input.size());
  std::vector<uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (uint32_t p = 0; p < plan.draco.num_points; ++p) {
    g.points[fill[plan.draco.point_to_input[p]]++] = p;
  }
  return g;
}

// Vertex order kept (kAll, kVertices): input vertex index -> Draco point(s), walking indices 0, 1,
// 2, ...
std::vector<uint8_t> EncodeVertexWalk(const Plan& plan) {
  ByteWriter writer;
  RangeEncoder enc(&writer);
  const PointGraph graph = BuildPointGraph(plan.draco.num_points, plan.draco.faces);
  VertexWalk walk(&graph, plan.draco.num_points);
  const PointsOfVertex groups = GroupPoints(plan);
  PlacementModels models;
  AdaptiveBitModel copy_flag;
  uint32_t unreferenced_left = plan.num_unreferenced;
  uint32_t copies_left = plan.num_copies;
  int context = kKindContextOther;
  for (uint32_t v = 0; v < plan.num_vertices; ++v) {
    const uint32_t begin = groups.offsets[v], end = groups.offsets[v + 1];
    if (begin == end) {
      if (walk.frontier().size() > 0 || walk.outside().size() > 0) {
        models.kind[context].Encode(enc, kKindUnreferenced);
      }
      --unreferenced_left;
      context = kKindContextOther;
      continue;
    }
    const uint32_t primary = groups.points[begin];
    context = EncodePlacement(enc, models, context, walk, primary, primary, unreferenced_left > 0);
    walk.Assign(primary, v);
    if (copies_left == 0) continue;
    for (uint32_t i = begin + 1; i < end; ++i) {
      copy_flag.Encode(enc, 1);
      const uint32_t copy = groups.points[i];
      EncodePlacement(enc, models, kKindContextCopy, walk, copy, copy, false);
      walk.Assign(copy, v);
      --copies_left;
    }
    if (copies_left > 0) copy_flag.Encode(enc, 0);
  }
  return FinishStream(writer, enc);
}

// kNone: which Draco points are further copies of an earlier point's vertex.
// new_of_point receives the decoder's vertex index of every point.
std::vector<uint8_t> EncodeCopyMap(const Plan& plan, std::vector<uint32_t>* new_of_point) {
  ByteWriter writer;
  RangeEncoder enc(&writer);
  AdaptiveBitModel copy_flag;
  std::vector<uint32_t> new_of_vertex(plan.num_vertices, kNone);
  new_of_point->assign(plan.draco.num_points, kNone);
  uint32_t assigned = 0;
  uint32_t copies_left = plan.num_copies;
  for (uint32_t p = 0; p < plan.draco.num_points; ++p) {
    const uint32_t v = plan.draco.point_to_input[p];
    const bool is_copy = new_of_vertex[v] != kNone;
    if (copies_left > 0 && assigned > 0 && plan.draco.num_points - p > copies_left) {
      copy_flag.Encode(enc, is_copy ? 1 : 0);
    }
    if (is_copy) {
      EncodeUniform(enc, new_of_vertex[v], assigned);
      (*new_of_point)[p] = new_of_vertex[v];
      --copies_left;
    } else {
      new_of_vertex[v] = assigned;
      (*new_of_point)[p] = assigned++;
    }
  }
  return FinishStream(writer, enc);
}

// Side faces: 3 indices each, uniform in [0, num_vertices), in the decoder's index space.
std::vector<uint8_t> EncodeSideFaces(const std::vector<uint32_t>& side_corners,
                                     uint32_t num_vertices) {
  ByteWriter writer;
  RangeEncoder enc(&writer);
  for (const uint32_t v : side_corners) EncodeUniform(enc, v, num_vertices);
  return FinishStream(writer, enc);
}

// kAll: the input face order over the pool (Draco faces, then side faces) and the
// corner rotation of every Draco face.
std::vector<uint8_t> EncodeFaceOrder(const Plan& plan, const std::vector<uint32_t>& triangles) {
  const uint32_t num_draco_faces = static_cast<uint32_t>(plan.draco_face_source.size());
  std::vector<uint32_t> pool;
  pool.reserve(triangles.size());
  for (const uint32_t p : plan.draco.faces) pool.push_back(plan.draco.point_to_input[p]);
  std::vector<uint32_t> pool_of_input(plan.num_faces, kNone);
  for (uint32_t j = 0; j < num_draco_faces; ++j) pool_of_input[plan.draco_face_source[j]] = j;
  for (size_t s = 0; s < plan.side_faces.size(); ++s) {
    const uint32_t f = plan.side_faces[s];
    pool.insert(pool.end(), &triangles[3 * size_t{f}], &triangles[3 * size_t{f}] + 3);
    pool_of_input[f] = num_draco_faces + static_cast<uint32_t>(s);
  }

  ByteWriter writer;
  RangeEncoder enc(&writer);
  FaceOrder order(&pool, plan.num_vertices);
  PlacementModels models;
  std::vector<AdaptiveFrequencyModel> rotation(kNumRotationContexts, AdaptiveFrequencyModel(3));
  int context = kKindContextOther;
  const uint32_t* previous = nullptr;
  for (uint32_t i = 0; i < plan.num_faces; ++i) {
    const uint32_t face = pool_of_input[i];
    context = EncodePlacement(enc, models, context, order, face, order.KeyPosition(face), false);
    const uint32_t* corners = &triangles[3 * size_t{i}];
    if (face < num_draco_faces) {
      rotation[RotationContext(&pool[3 * size_t{face}], RotationReference(order, face, previous))]
          .Encode(enc, static_cast<uint32_t>(MinPosition(corners)));
    }
    order.Place(face, corners);
    previous = corners;
  }
  return FinishStream(writer, enc);
}

struct Streams {
  std::vector<uint8_t> vertex, face, side;
};

uint8_t PayloadFlags(const Plan& plan, OrderMode mode) {
  uint8_t flags = 0;
  if (mode != OrderMode::kNone) flags |= kFlagOrderPreserved;
  if (mode == OrderMode::kVertices) flags |= kFlagDracoFaceOrder;
  if (plan.has_draco) flags |= kFlagHasDraco;
  return flags;
}

std::vector<uint8_t> Assemble(const Plan& plan, OrderMode mode, const Streams& streams,
                              ConnectivityByteCounts* bytes) {
  ByteWriter out;
  out.WriteU8(PayloadFlags(plan, mode));
  out.WriteVarint(plan.num_vertices);
  out.WriteVarint(plan.num_faces);
  if (plan.has_draco) {
    out.WriteVarint(plan.draco.num_points);
    out.WriteVarint(plan.draco.faces.size() / 3);
    out.WriteVarint(plan.num_copies);
    out.WriteVarint(plan.draco.bytes.size());
  }
  out.WriteVarint(streams.vertex.size());
  out.WriteVarint(streams.face.size());
  out.WriteVarint(streams.side.size());
  const size_t header = out.size();
  out.WriteBytes(plan.draco.bytes.data(), plan.draco.bytes.size());
  out.WriteBytes(streams.vertex.data(), streams.vertex.size());
  out.WriteBytes(streams.face.data(), streams.face.size());
  out.WriteBytes(streams.side.data(), streams.side.size());
  const bool walk = mode != OrderMode::kNone;  // else the vertex stream is the copy map
  bytes->draco = plan.draco.bytes.size();
  bytes->vertex_permutation = walk ? streams.vertex.size() : 0;
  bytes->face_permutation = streams.face.size();
  bytes->side_info = header + streams.side.size() + (walk ? 0 : streams.vertex.size());
  return out.Take();
}

// The corners of the side faces in input order, through new_of_vertex when given.
std::vector<uint32_t> SideCorners(const Plan& plan, const std::vector<uint32_t>& triangles,
                                  const std::vector<uint32_t>* new_of_vertex) {
  std::vector<uint32_t> corners;
  corners.reserve(3 * plan.side_faces.size());
  for (const uint32_t f : plan.side_faces) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = triangles[3 * size_t{f} + k];
      corners.push_back(new_of_vertex != nullptr ? (*new_of_vertex)[v] : v);
    }
  }
  return corners;
}

// Draco's faces then the side faces: face j of the decoder's list is input face face_order[j].
std::vector<uint32_t> CoderFaceOrder(const Plan& plan) {
  std::vector<uint32_t> order = plan.draco_face_source;
  order.insert(order.end(), plan.side_faces.begin(), plan.side_faces.end());
  return order;
}

Result<ConnectivityEncoding> EncodeImpl(uint32_t num_vertices,
                                        const std::vector<uint32_t>& triangles,
                                        const ConnectivityOptions& opts) {
  DDC_ASSIGN_OR_RETURN(const Plan plan, MakePlan(num_vertices, triangles));
  ConnectivityEncoding result;
  Streams streams;
  std::vector<uint32_t> expected;  // what the decoder must return, unless kAll
  std::vector<uint32_t> side_corners;
  switch (opts.keep_order) {
    case OrderMode::kAll:
      if (plan.draco.num_points > 0) streams.vertex = EncodeVertexWalk(plan);
      if (plan.has_draco) streams.face = EncodeFaceOrder(plan, triangles);
      side_corners = SideCorners(plan, triangles, nullptr);
      break;
    case OrderMode::kVertices:
      if (plan.draco.num_points > 0) streams.vertex = EncodeVertexWalk(plan);
      result.face_order = CoderFaceOrder(plan);
      for (const uint32_t p : plan.draco.faces) expected.push_back(plan.draco.point_to_input[p]);
      side_corners = SideCorners(plan, triangles, nullptr);
      expected.insert(expected.end(), side_corners.begin(), side_corners.end());
      break;
    case OrderMode::kNone: {
      std::vector<uint32_t> new_of_point;
      std::vector<uint8_t> copy_stream = EncodeCopyMap(plan, &new_of_point);
      if (plan.num_copies > 0) streams.vertex = std::move(copy_stream);
      std::vector<uint32_t> new_of_vertex(num_vertices, kNone);
      result.vertex_order.reserve(num_vertices);
      for (uint32_t p = 0; p < plan.draco.num_points; ++p) {
        const uint32_t v = plan.draco.point_to_input[p];
        if (new_of_vertex[v] == kNone) {
          new_of_vertex[v] = new_of_point[p];
          result.vertex_order.push_back(v);
        }
      }
      for (uint32_t v = 0; v < num_vertices; ++v) {
        if (new_of_vertex[v] == kNone) {
          new_of_vertex[v] = static_cast<uint32_t>(result.vertex_order.size());
          result.vertex_order.push_back(v);
        }
      }
      result.face_order = CoderFaceOrder(plan);
      for (const uint32_t p : plan.draco.faces) expected.push_back(new_of_point[p]);
      side_corners = SideCorners(plan, triangles, &new_of_vertex);
      expected.insert(expected.end(), side_corners.begin(), side_corners.end());
      break;
    }
  }
  if (!side_corners.empty()) streams.side = EncodeSideFaces(side_corners, num_vertices);
  result.payload = Assemble(plan, opts.keep_order, streams, &result.bytes);

  // Self-check: the payload must decode to exactly what we promise.
  ConnectivityLimits limits;
  limits.max_vertices = num_vertices;
  limits.max_faces = plan.num_faces;
  Result<DecodedConnectivity> decoded =
      DecodeConnectivity(result.payload.data(), result.payload.size(), limits);
  if (!decoded.ok()) {
    return Status(StatusCode::kInternal, "connectivity self-check: payload does not decode: " +
                                             decoded.status().ToString());
  }
  const std::vector<uint32_t>& want = opts.keep_order == OrderMode::kAll ? triangles : expected;
  if (decoded.value().num_vertices != num_vertices || decoded.value().triangles != want ||
      decoded.value().order != opts.keep_order) {
    return Status(StatusCode::kInternal, "connectivity self-check: decoded mesh differs");
  }
  return result;
}

}  // namespace

Result<ConnectivityEncoding> EncodeConnectivity(uint32_t num_vertices,
                                                const std::vector<uint32_t>& triangles,
                                                const ConnectivityOptions& opts) {
  DDC_FAIL_IF(
      triangles.size() % 3 != 0, kInvalidArgument,
      "triangle index count " + std::to_string(triangles.size()) + " is not a multiple of 3");
  DDC_FAIL_IF(opts.keep_order != OrderMode::kAll && opts.keep_order != OrderMode::kVertices &&
                  opts.keep_order != OrderMode::kNone,
              kInvalidArgument, "unknown order mode");
  DDC_FAIL_IF(num_vertices > kMaxFormatVertices, kInvalidArgument, "more than 2^30 vertices");
  DDC_FAIL_IF(triangles.size() / 3 > kMaxFormatFaces, kInvalidArgument, "more than 2^28 faces");
  for (size_t i = 0; i < triangles.size(); ++i) {
    DDC_FAIL_IF(triangles[i] >= num_vertices, kInvalidArgument,
                "triangle " + std::to_string(i / 3) + ": vertex index " +
                    std::to_string(triangles[i]) + " out of range (" +
                    std::to_string(num_vertices) + " vertices)");
  }
  try {
    return EncodeImpl(num_vertices, triangles, opts);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory encoding connectivity");
  }
}

}  // namespace ddc::connectivity
