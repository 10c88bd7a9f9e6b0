// SPDX-License-Identifier: Apache-2.0
// The size that the encoder's relative steps (δ bits, the mean step, rate control's step search)
// are measured against.
#ifndef DDC_CODEC_REFERENCE_EXTENT_ENCODER_H_
#define DDC_CODEC_REFERENCE_EXTENT_ENCODER_H_

#include <cstdint>

#include "ddcodec/animation.h"

namespace ddc::codec {

struct ReferenceExtent {
  double diagonal = 0;                 // of frame 0's axis-aligned bounding box, see below
  uint32_t unreferenced_vertices = 0;  // vertices no triangle uses, left out of the box
};

// Frame 0's bounding box over the vertices that some triangle references. Exporters leave
// unreferenced vertices behind (a stray point far away would otherwise coarsen every step);
// they are still coded, but do not set the scale. With no triangles (not a valid animation),
// every vertex counts. Precondition: num_vertices >= 1 and positions hold frame 0.
ReferenceExtent FirstFrameReferenceExtent(const AnimationView& animation);

}  // namespace ddc::codec

#endif  // DDC_CODEC_REFERENCE_EXTENT_ENCODER_H_
