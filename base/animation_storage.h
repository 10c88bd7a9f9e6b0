// SPDX-License-Identifier: Apache-2.0
// The part of ValidateAnimation(const AnimatedMesh&) that a view of the mesh cannot check: that
// the vectors hold what the counts say. The AnimatedMesh overloads of the encoder, rate control
// and the metrics run it and then hand ViewOf(mesh) to the view overloads, which validate the
// rest; so the positions are scanned once and the first violation named is today's.
#ifndef DDC_BASE_ANIMATION_STORAGE_H_
#define DDC_BASE_ANIMATION_STORAGE_H_

#include "ddcodec/animation.h"
#include "ddcodec/status.h"

namespace ddc::base {

// kInvalidArgument with ValidateAnimation's message when the animation has no vertices, frames
// or triangles, its index count is not a multiple of 3, or positions.size() is not F x V x 3.
// Once it passes, ViewOf(animation) points at as much memory as its counts say.
Status CheckAnimationStorage(const AnimatedMesh& animation);

}  // namespace ddc::base

#endif  // DDC_BASE_ANIMATION_STORAGE_H_
