// SPDX-License-Identifier: Apache-2.0
// Encoder presets: named fixed parameters for Encode, shared by every front end (ddenc
// --preset). They are relative to the data (the basis size from the PCA's own KG, the δ step
// from the first frame's bounding-box diagonal, the anchors from the vertex count), so a name
// means the same on any animation.
#ifndef DDCODEC_PRESETS_H_
#define DDCODEC_PRESETS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/export.h"
#include "ddcodec/options.h"
#include "ddcodec/status.h"

namespace ddc {

// What a preset sets; every other EncoderOptions field is the caller's. A front end fills from
// the preset the fields its user did not give.
struct EncoderPreset {
  const char* name = "";        // "small", "balanced" or "high"
  double target_pca_kg = 0;     // EncoderOptions::target_pca_kg, with basis_size 0
  uint32_t basis_bits = 0;      // EncoderOptions::basis_bits
  uint32_t delta_bits = 0;      // EncoderOptions::delta_bits (a relative step)
  uint32_t anchor_divisor = 1;  // EncoderOptions::anchor_count = PresetAnchorCount
};

// The preset a front end uses when none is named.
inline constexpr const char* kDefaultEncoderPreset = "balanced";

// Every preset, from the smallest stream to the most faithful: small, balanced, high.
DDC_EXPORT const std::vector<EncoderPreset>& EncoderPresets();

// The preset called `name`; kInvalidArgument listing the valid names otherwise.
DDC_EXPORT Result<EncoderPreset> FindEncoderPreset(const std::string& name);

// The anchor count `preset` gives an animation of `num_vertices` vertices:
// max(1, num_vertices / anchor_divisor).
DDC_EXPORT uint32_t PresetAnchorCount(const EncoderPreset& preset, uint32_t num_vertices);

// The EncoderOptions fields a preset sets, marked when the caller gave them itself.
struct PresetFieldsGiven {
  bool basis_size = false;     // basis_size
  bool target_pca_kg = false;  // target_pca_kg
  bool basis_bits = false;     // basis_bits
  bool delta_bits = false;     // delta_bits
  bool anchor_count = false;   // anchor_count
};

// `options` with the preset's value in each field the caller did not give: target_pca_kg
// unless basis_size or target_pca_kg was given, basis_bits, delta_bits, and anchor_count =
// PresetAnchorCount(preset, num_vertices). The one rule of every front end (ddenc --preset,
// the Python module), so that the same request gives the same options, hence the same bytes.
DDC_EXPORT EncoderOptions ApplyEncoderPreset(const EncoderPreset& preset,
                                             const PresetFieldsGiven& given, uint32_t num_vertices,
                                             EncoderOptions options);

}  // namespace ddc

#endif  // DDCODEC_PRESETS_H_
