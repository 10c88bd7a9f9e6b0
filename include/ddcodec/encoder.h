// SPDX-License-Identifier: Apache-2.0
// Encoding of animated triangle meshes into .ddm streams.
#ifndef DDCODEC_ENCODER_H_
#define DDCODEC_ENCODER_H_

#include <cstdint>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/export.h"
#include "ddcodec/options.h"
#include "ddcodec/status.h"

namespace ddc {

struct EncodedStream {
  std::vector<uint8_t> bytes;  // one complete .ddm stream
  EncodeStats stats;
};

// Encodes `animation` (see ddcodec/animation.h for its layout) with `options`.
// Errors: kInvalidArgument for an animation that fails ValidateAnimation() or options that
// fail ValidateEncoderOptions(); kNumericalFailure when a fit or factorization fails;
// kResourceExhausted when memory runs out.
// Deterministic: the same animation and options give the same bytes, whatever
// options.threads is, and whether it is given as an AnimatedMesh or as a view of the same
// arrays. Thread-safe: calls share no state.
// Peak memory: the animation plus the larger of the PCA's working set and the self-check's
// (the model plus the decoder's working set); measured figures: codec/README.md ("Memory").
// A view's positions are read in place, never copied whole.
DDC_EXPORT Result<EncodedStream> Encode(const AnimationView& animation,
                                        const EncoderOptions& options);
DDC_EXPORT Result<EncodedStream> Encode(const AnimatedMesh& animation,
                                        const EncoderOptions& options);

// The same bytes as Encode(const AnimatedMesh&, ...), for a caller that needs the animation no
// more: its positions are released once the PCA model is built, before the Laplacian, δ and
// self-check stages. The peak is then the animation plus the PCA's working set. Errors,
// determinism and thread safety as above. `animation` is left empty (a default AnimatedMesh)
// on success and on error.
DDC_EXPORT Result<EncodedStream> Encode(AnimatedMesh&& animation, const EncoderOptions& options);

}  // namespace ddc

#endif  // DDCODEC_ENCODER_H_
