// SPDX-License-Identifier: Apache-2.0
// The procedural animations (ddcodec/procedural.h) as test fixtures: a generator failure is a
// test failure, not a crash. Needs GoogleTest (ddc_test_support), unlike test_meshes.h.
#ifndef DDC_TESTS_SUPPORT_PROCEDURAL_FIXTURE_H_
#define DDC_TESTS_SUPPORT_PROCEDURAL_FIXTURE_H_

#include <cstdint>

#include "ddcodec/animation.h"
#include "ddcodec/procedural.h"

namespace ddc::testing {

// MakeProceduralAnimation(kind, {frames, resolution, seed}); on failure an EXPECT fails and the
// animation is empty.
AnimatedMesh Procedural(ProceduralKind kind, uint32_t frames, uint32_t resolution = 0,
                        uint64_t seed = 1);

}  // namespace ddc::testing

#endif  // DDC_TESTS_SUPPORT_PROCEDURAL_FIXTURE_H_
