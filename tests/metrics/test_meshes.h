// SPDX-License-Identifier: Apache-2.0
// Animations generated in code for the metrics tests (their grid is the shared WavingGrid of
// tests/support/test_meshes.h).
#ifndef DDC_TESTS_METRICS_TEST_MESHES_H_
#define DDC_TESTS_METRICS_TEST_MESHES_H_

#include <cstdint>
#include <random>
#include <vector>

#include "ddcodec/animation.h"

namespace ddc::metrics::testing {

// A triangle with sides 3 (v0 v1), 4 (v0 v2) and 5 (v1 v2), repeated num_frames times.
inline AnimatedMesh Triangle345(uint32_t num_frames = 1) {
  AnimatedMesh a;
  a.num_vertices = 3;
  a.num_frames = num_frames;
  a.triangles = {0, 1, 2};
  for (uint32_t f = 0; f < num_frames; ++f) {
    a.positions.insert(a.positions.end(), {0, 0, 0, 3, 0, 0, 0, 4, 0});
  }
  return a;
}

// a with every coordinate perturbed by seeded uniform noise in [-amplitude, amplitude].
inline AnimatedMesh Perturbed(AnimatedMesh a, float amplitude, uint32_t seed = 99) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(-amplitude, amplitude);
  for (float& p : a.positions) p += noise(rng);
  return a;
}

}  // namespace ddc::metrics::testing

#endif  // DDC_TESTS_METRICS_TEST_MESHES_H_
