// SPDX-License-Identifier: Apache-2.0
// Mesh attributes through the stream (format version 6): polygons, texture coordinates,
// colours and face labels come back with every order mode, and polygons the stream cannot
// rebuild come back as their triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "base/mesh_attributes.h"
#include "codec/polygon_faces_shared.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

constexpr uint32_t kCells = 6;  // cloth cells per side: 7 x 7 vertices

uint32_t GridVertex(uint32_t i, uint32_t j) { return j * (kCells + 1) + i; }

// The cloth's positions over a polygon mesh: row 0's first two cells are one hexagon, the
// other cells of row 0 stay pairs of triangles, every other cell is a quad; texture
// coordinates per vertex except that row 0's corners use their own copies (a seam along row
// 1); RGB colours of k / 255; groups by row parity, materials by column half.
AnimatedMesh DecoratedCloth() {
  ProceduralOptions options;
  options.frames = 8;
  options.resolution = kCells;
  AnimatedMesh cloth = MakeProceduralAnimation(ProceduralKind::kCloth, options).value();
  const uint32_t V = cloth.num_vertices;
  std::vector<uint32_t> triangles;
  MeshAttributes& a = cloth.attributes;
  auto add_polygon = [&](std::vector<uint32_t> corners, uint32_t row, uint32_t column) {
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
      triangles.insert(triangles.end(), {corners[0], corners[k], corners[k + 1]});
      for (const uint32_t c : {corners[0], corners[k], corners[k + 1]}) {
        a.texcoord_indices.push_back(row == 0 ? c + V : c);
      }
      a.face_groups.push_back(row % 2);
      a.face_materials.push_back(column < kCells / 2 ? 0 : 1);
    }
    a.polygon_sizes.push_back(static_cast<uint32_t>(corners.size()));
  };
  add_polygon({GridVertex(0, 0), GridVertex(1, 0), GridVertex(2, 0), GridVertex(2, 1),
               GridVertex(1, 1), GridVertex(0, 1)},
              0, 0);
  for (uint32_t j = 0; j < kCells; ++j) {
    for (uint32_t i = j == 0 ? 2 : 0; i < kCells; ++i) {
      const uint32_t v00 = GridVertex(i, j), v10 = GridVertex(i + 1, j);
      const uint32_t v01 = GridVertex(i, j + 1), v11 = GridVertex(i + 1, j + 1);
      if (j == 0) {
        add_polygon({v00, v10, v11}, j, i);
        add_polygon({v00, v11, v01}, j, i);
      } else {
        add_polygon({v00, v10, v11, v01}, j, i);
      }
    }
  }
  cloth.triangles = triangles;
  for (uint32_t copy = 0; copy < 2; ++copy) {
    for (uint32_t v = 0; v < V; ++v) {
      a.texcoords.push_back(static_cast<float>(v % (kCells + 1)) / kCells);
      a.texcoords.push_back(static_cast<float>(v / (kCells + 1)) / kCells + 0.5f * copy);
    }
  }
  a.color_channels = 3;
  for (uint32_t v = 0; v < V; ++v) {
    for (uint32_t k = 0; k < 3; ++k)
      a.colors.push_back(static_cast<float>((v * 37 + k * 91) % 256) / 255.0f);
  }
  a.group_names = {"even rows", "odd rows"};
  a.material_names = {"left", "right"};
  a.material_library = "cloth.mtl";
  EXPECT_TRUE(ValidateAnimation(cloth).ok()) << ValidateAnimation(cloth).ToString();
  return cloth;
}

EncoderOptions Options(OrderMode order, uint32_t texcoord_bits = 12) {
  EncoderOptions options;
  options.basis_size = 6;
  options.threads = 1;
  options.keep_order = order;
  options.texcoord_bits = texcoord_bits;
  return options;
}

struct RoundTrip {
  EncodeStats stats;
  AnimatedMesh decoded;
};

RoundTrip EncodeDecode(const AnimatedMesh& animation, const EncoderOptions& options) {
  const Result<EncodedStream> stream = Encode(animation, options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  if (!stream.ok()) return {};
  const std::vector<uint8_t>& bytes = stream.value().bytes;
  Result<AnimatedMesh> decoded = Decode(bytes.data(), bytes.size());
  EXPECT_TRUE(decoded.ok()) << decoded.status().ToString();
  if (!decoded.ok()) return {};
  EXPECT_TRUE(ValidateAnimation(decoded.value()).ok());
  const Result<FrameDecoder> frames = FrameDecoder::Open(bytes.data(), bytes.size());
  EXPECT_TRUE(frames.ok());
  if (frames.ok()) {
    EXPECT_EQ(frames.value().triangles(), decoded.value().triangles);
    EXPECT_EQ(frames.value().attributes().polygon_sizes, decoded.value().attributes.polygon_sizes);
  }
  return {stream.value().stats, std::move(decoded).value()};
}

// One face as a user sees it: its corners from the lowest vertex on (orientation kept), with
// each corner's texture coordinate, and its labels.
struct Face {
  std::vector<uint32_t> corners;
  std::vector<float> uv;
  uint32_t group = 0;
  uint32_t material = 0;
  bool operator<(const Face& o) const { return corners < o.corners; }
};

std::vector<Face> Faces(const AnimatedMesh& m) {
  const MeshAttributes& a = m.attributes;
  std::vector<uint32_t> sizes = a.polygon_sizes;
  if (sizes.empty()) sizes.assign(m.num_triangles(), 3);
  std::vector<Face> faces;
  std::vector<uint32_t> corners;
  size_t first = 0;
  for (const uint32_t n : sizes) {
    base::PolygonCorners(m.triangles.data(), first, n, &corners);
    // The corner slots of the fan: corner 0 of the first triangle, then corner 1 and 2.
    std::vector<uint32_t> slots = {static_cast<uint32_t>(3 * first),
                                   static_cast<uint32_t>(3 * first + 1)};
    for (uint32_t k = 0; k + 2 < n; ++k)
      slots.push_back(static_cast<uint32_t>(3 * (first + k) + 2));
    const size_t start = std::min_element(corners.begin(), corners.end()) - corners.begin();
    Face face;
    for (size_t c = 0; c < n; ++c) {
      const size_t i = (start + c) % n;
      face.corners.push_back(corners[i]);
      if (!a.texcoord_indices.empty()) {
        const uint32_t t = a.texcoord_indices[slots[i]];
        face.uv.push_back(a.texcoords[2 * t]);
        face.uv.push_back(a.texcoords[2 * t + 1]);
      }
    }
    face.group = a.face_groups.empty() ? 0 : a.face_groups[first];
    face.material = a.face_materials.empty() ? 0 : a.face_materials[first];
    faces.push_back(face);
    first += n - 2;
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

void ExpectSameFaces(const AnimatedMesh& got, const AnimatedMesh& want, float uv_tolerance) {
  const std::vector<Face> a = Faces(got);
  const std::vector<Face> b = Faces(want);
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    SCOPED_TRACE("face " + std::to_string(f));
    ASSERT_EQ(a[f].corners, b[f].corners);
    EXPECT_EQ(a[f].group, b[f].group);
    EXPECT_EQ(a[f].material, b[f].material);
    ASSERT_EQ(a[f].uv.size(), b[f].uv.size());
    for (size_t k = 0; k < a[f].uv.size(); ++k) EXPECT_NEAR(a[f].uv[k], b[f].uv[k], uv_tolerance);
  }
}

void ExpectSameNamesAndColours(const MeshAttributes& got, const MeshAttributes& want) {
  EXPECT_EQ(got.group_names, want.group_names);
  EXPECT_EQ(got.material_names, want.material_names);
  EXPECT_EQ(got.material_library, want.material_library);
  EXPECT_EQ(got.color_channels, want.color_channels);
}

TEST(AttributesTest, OrderAllGivesBackTheInputsPolygonsAndLabelsExactly) {
  const AnimatedMesh cloth = DecoratedCloth();
  const RoundTrip r = EncodeDecode(cloth, Options(OrderMode::kAll));
  const MeshAttributes& a = r.decoded.attributes;
  EXPECT_EQ(r.decoded.triangles, cloth.triangles);
  EXPECT_EQ(a.polygon_sizes, cloth.attributes.polygon_sizes);
  EXPECT_EQ(a.face_groups, cloth.attributes.face_groups);
  EXPECT_EQ(a.face_materials, cloth.attributes.face_materials);
  EXPECT_EQ(a.colors, cloth.attributes.colors);  // 8 bits restore k / 255 exactly
  ExpectSameNamesAndColours(a, cloth.attributes);
  // 12 bits over [0, 1.5]: half a step.
  ExpectSameFaces(r.decoded, cloth, 0.5f * 1.5f / 4095 + 1e-7f);
  // Only the used coordinates are sent: rows 1..6 of the originals, rows 0..1 of the copies.
  EXPECT_EQ(a.texcoords.size() / 2, 6 * 7 + 2 * 7);
  EXPECT_EQ(r.stats.polygons_triangulated, 0u);
  const auto section =
      std::find_if(r.stats.sections.begin(), r.stats.sections.end(),
                   [](const SectionSize& s) { return s.id == StreamSection::kAttributes; });
  ASSERT_NE(section, r.stats.sections.end());
  EXPECT_GT(section->bytes, 0u);
}

TEST(AttributesTest, ExactTextureCoordinatesWithZeroBits) {
  const AnimatedMesh cloth = DecoratedCloth();
  const RoundTrip r = EncodeDecode(cloth, Options(OrderMode::kAll, 0));
  ExpectSameFaces(r.decoded, cloth, 0.0f);
}

TEST(AttributesTest, OrderVerticesGivesBackTheSamePolygonsAsRotations) {
  const AnimatedMesh cloth = DecoratedCloth();
  for (const uint32_t bits : {0u, 10u}) {
    SCOPED_TRACE(bits);
    const RoundTrip r = EncodeDecode(cloth, Options(OrderMode::kVertices, bits));
    EXPECT_EQ(r.decoded.attributes.polygon_sizes.size(), cloth.attributes.polygon_sizes.size());
    EXPECT_EQ(r.decoded.attributes.colors, cloth.attributes.colors);
    ExpectSameNamesAndColours(r.decoded.attributes, cloth.attributes);
    ExpectSameFaces(r.decoded, cloth, bits == 0 ? 0.0f : 0.5f * 1.5f / 1023 + 1e-7f);
  }
}

TEST(AttributesTest, OrderNoneKeepsThePolygonSizesAndTheColourSet) {
  const AnimatedMesh cloth = DecoratedCloth();
  const RoundTrip r = EncodeDecode(cloth, Options(OrderMode::kNone));
  std::vector<uint32_t> got = r.decoded.attributes.polygon_sizes;
  std::vector<uint32_t> want = cloth.attributes.polygon_sizes;
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  std::vector<float> got_colors = r.decoded.attributes.colors;
  std::vector<float> want_colors = cloth.attributes.colors;
  std::sort(got_colors.begin(), got_colors.end());
  std::sort(want_colors.begin(), want_colors.end());
  EXPECT_EQ(got_colors, want_colors);
  ExpectSameNamesAndColours(r.decoded.attributes, cloth.attributes);
}

TEST(AttributesTest, AStreamWithoutAttributesHasNone) {
  AnimatedMesh cloth = DecoratedCloth();
  cloth.attributes = MeshAttributes();
  const RoundTrip r = EncodeDecode(cloth, Options(OrderMode::kVertices));
  EXPECT_TRUE(r.decoded.attributes.empty());
  for (const SectionSize& s : r.stats.sections) EXPECT_NE(s.id, StreamSection::kAttributes);
}

TEST(AttributesTest, APolygonWhoseDiagonalIsNonManifoldComesBackAsTriangles) {
  // A third triangle on the hexagon's first diagonal (corner 0 to corner 2) makes that edge
  // non-manifold: the stream cannot flag it, so the hexagon is given up; the rest survive.
  AnimatedMesh cloth = DecoratedCloth();
  MeshAttributes& a = cloth.attributes;
  cloth.triangles.insert(cloth.triangles.end(),
                         {GridVertex(2, 0), GridVertex(0, 0), GridVertex(6, 6)});
  a.polygon_sizes.push_back(3);
  a.texcoord_indices.insert(a.texcoord_indices.end(), {0, 0, 0});
  a.face_groups.push_back(0);
  a.face_materials.push_back(0);
  ASSERT_TRUE(ValidateAnimation(cloth).ok()) << ValidateAnimation(cloth).ToString();
  const RoundTrip r = EncodeDecode(cloth, Options(OrderMode::kAll));
  EXPECT_EQ(r.stats.polygons_triangulated, 1u);
  EXPECT_EQ(r.decoded.triangles, cloth.triangles);
  ASSERT_EQ(r.decoded.attributes.polygon_sizes.size(), a.polygon_sizes.size() + 3);
  EXPECT_EQ(std::vector<uint32_t>(r.decoded.attributes.polygon_sizes.begin(),
                                  r.decoded.attributes.polygon_sizes.begin() + 4),
            (std::vector<uint32_t>{3, 3, 3, 3}));
}

TEST(AttributesTest, EncoderRefusesAttributesBreakingTheirContract) {
  AnimatedMesh cloth = DecoratedCloth();
  cloth.attributes.colors[5] = 1.5f;
  const Result<EncodedStream> stream = Encode(cloth, Options(OrderMode::kAll));
  ASSERT_FALSE(stream.ok());
  EXPECT_EQ(stream.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(stream.status().message().find("colour"), std::string::npos)
      << stream.status().message();
  cloth = DecoratedCloth();
  cloth.attributes.polygon_sizes[0] = 5;  // the hexagon's fan no longer matches the sizes
  EXPECT_FALSE(Encode(cloth, Options(OrderMode::kAll)).ok());
}

TEST(PolygonFacesTest, AFlaggedDiagonalJoinsTwoTrianglesIntoAQuadFromItsApex) {
  // Quad 0 1 2 3 as (1 2 0) and (0 2 3): the apex is the first shared corner of the first
  // triangle, 2; its corners follow the boundary from there.
  const std::vector<uint32_t> triangles = {1, 2, 0, 0, 2, 3};
  const codec::CodedEdges edges = codec::FindCodedEdges(triangles);
  ASSERT_EQ(edges.first.size(), 1u);
  const codec::PolygonFaces faces = codec::BuildPolygonFaces(triangles, edges, {1});
  ASSERT_TRUE(faces.invalid_groups.empty());
  EXPECT_EQ(faces.sizes, (std::vector<uint32_t>{4}));
  EXPECT_EQ(faces.triangles, (std::vector<uint32_t>{2, 3, 0, 2, 0, 1}));
  const codec::PolygonFaces unflagged = codec::BuildPolygonFaces(triangles, edges, {0});
  EXPECT_EQ(unflagged.sizes, (std::vector<uint32_t>{3, 3}));
  EXPECT_EQ(unflagged.triangles, triangles);
}

TEST(PolygonFacesTest, FlagsThatDoNotMakeAFanAreInvalid) {
  // Three triangles in a strip always share a vertex: the fan of a pentagon around it (2).
  const std::vector<uint32_t> three = {0, 1, 2, 2, 1, 3, 2, 3, 4};
  const codec::CodedEdges three_edges = codec::FindCodedEdges(three);
  ASSERT_EQ(three_edges.first.size(), 2u);
  const codec::PolygonFaces fan = codec::BuildPolygonFaces(three, three_edges, {1, 1});
  ASSERT_TRUE(fan.invalid_groups.empty());
  EXPECT_EQ(fan.sizes, (std::vector<uint32_t>{5}));
  // Four in a strip share none: not a fan polygon.
  const std::vector<uint32_t> strip = {0, 1, 2, 2, 1, 3, 2, 3, 4, 4, 3, 5};
  const codec::CodedEdges strip_edges = codec::FindCodedEdges(strip);
  ASSERT_EQ(strip_edges.first.size(), 3u);
  const codec::PolygonFaces bad = codec::BuildPolygonFaces(strip, strip_edges, {1, 1, 1});
  ASSERT_EQ(bad.invalid_groups.size(), 1u);
  EXPECT_EQ(bad.invalid_groups[0], (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(bad.sizes, (std::vector<uint32_t>{3, 3, 3, 3}));
}

}  // namespace
}  // namespace ddc
