// SPDX-License-Identifier: Apache-2.0
// Vertices in very many faces: duplicate faces and polygons fan-triangulated around one corner.
// Draco's corner table is quadratic in the faces around a point, so before the encoder split
// busy vertices into several Draco points (draco_bridge_encoder.cc, kMaxFacesPerPoint) 30000
// copies of one triangle took 5 s and a fan of 10^6 triangles did not finish. Not timed: the
// ctest TIMEOUT of this binary is the guard; the tests check that such meshes round-trip exactly.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "connectivity/connectivity_decoder.h"
#include "connectivity/connectivity_encoder.h"
#include "tests/connectivity/mesh_generators.h"

namespace ddc::connectivity {
namespace {

using testing::TestMesh;

void ExpectExactRoundTrip(const TestMesh& m, OrderMode keep_order) {
  ConnectivityOptions opts;
  opts.keep_order = keep_order;
  Result<ConnectivityEncoding> enc = EncodeConnectivity(m.num_vertices, m.triangles, opts);
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  Result<DecodedConnectivity> dec =
      DecodeConnectivity(enc.value().payload.data(), enc.value().payload.size());
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  ASSERT_EQ(dec.value().num_vertices, m.num_vertices);
  ASSERT_EQ(dec.value().triangles.size(), m.triangles.size());
  ASSERT_EQ(dec.value().order, keep_order);
  if (keep_order == OrderMode::kAll) {
    EXPECT_TRUE(dec.value().triangles == m.triangles);
    return;
  }
  // Relabelled: decoded face j is input face face_order[j], corners rotated at most; the
  // vertices too in kNone.
  const std::vector<uint32_t>& vo = enc.value().vertex_order;
  const std::vector<uint32_t>& fo = enc.value().face_order;
  ASSERT_EQ(vo.empty(), keep_order == OrderMode::kVertices);
  ASSERT_EQ(fo.size(), m.num_faces());
  const auto input_vertex = [&](uint32_t v) { return vo.empty() ? v : vo[v]; };
  for (uint32_t j = 0; j < m.num_faces(); ++j) {
    const uint32_t* got = &dec.value().triangles[3 * size_t{j}];
    const uint32_t* want = &m.triangles[3 * size_t{fo[j]}];
    const std::array<uint32_t, 3> mapped = {input_vertex(got[0]), input_vertex(got[1]),
                                            input_vertex(got[2])};
    bool same = false;
    for (int r = 0; r < 3; ++r) {
      same |=
          mapped[r] == want[0] && mapped[(r + 1) % 3] == want[1] && mapped[(r + 2) % 3] == want[2];
    }
    ASSERT_TRUE(same) << "new face " << j << " is not input face " << fo[j];
  }
}

TestMesh Copies(uint32_t copies) {
  TestMesh m;
  m.num_vertices = 3;
  for (uint32_t i = 0; i < copies; ++i) m.triangles.insert(m.triangles.end(), {0, 1, 2});
  return m;
}

// A polygon of `corners` corners fan-triangulated as the mesh readers do: (0, i, i + 1).
TestMesh Fan(uint32_t corners) {
  TestMesh m;
  m.num_vertices = corners;
  for (uint32_t i = 1; i + 1 < corners; ++i) m.triangles.insert(m.triangles.end(), {0, i, i + 1});
  return m;
}

TEST(ConnectivityBusyVertexTest, RoundTripsAMillionCopiesOfOneTriangle) {
  ExpectExactRoundTrip(Copies(1000000), OrderMode::kAll);
}

TEST(ConnectivityBusyVertexTest, RoundTripsAPolygonOfAMillionCorners) {
  ExpectExactRoundTrip(Fan(1000000), OrderMode::kAll);
}

// Busy vertices among ordinary ones, every order mode: a grid with a cone of 2000 triangles on one
// vertex, 3000 copies of one of its faces (some rotated or reversed), everything shuffled.
TEST(ConnectivityBusyVertexTest, RoundTripsBusyVerticesInsideAMeshInEveryMode) {
  TestMesh m = testing::Grid(20, 20);
  const uint32_t apex = 210, rim = m.num_vertices;
  m.num_vertices += 2000;
  for (uint32_t i = 0; i < 2000; ++i) {
    m.triangles.insert(m.triangles.end(), {apex, rim + i, rim + (i + 1) % 2000});
  }
  const std::array<uint32_t, 3> face = {m.triangles[30], m.triangles[31], m.triangles[32]};
  for (uint32_t i = 0; i < 3000; ++i) {
    if (i % 3 == 0) m.triangles.insert(m.triangles.end(), {face[0], face[1], face[2]});
    if (i % 3 == 1) m.triangles.insert(m.triangles.end(), {face[1], face[2], face[0]});
    if (i % 3 == 2) m.triangles.insert(m.triangles.end(), {face[0], face[2], face[1]});
  }
  std::mt19937 rng(16);
  m = testing::RotateCorners(testing::ShuffleFaces(testing::ShuffleVertices(m, rng), rng), rng);
  for (const OrderMode mode : {OrderMode::kAll, OrderMode::kVertices, OrderMode::kNone}) {
    ExpectExactRoundTrip(m, mode);
  }
}

}  // namespace
}  // namespace ddc::connectivity
