// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "ddcodec/presets.h"

namespace ddc {

const std::vector<EncoderPreset>& EncoderPresets() {
  // Measured on samba in apps/README.md ("Presets").
  static const std::vector<EncoderPreset> presets = {
      {"small", 0.4, 12, 7, 12},
      {"balanced", 0.2, 14, 10, 12},
      {"high", 0.08, 16, 12, 12},
  };
  return presets;
}

Result<EncoderPreset> FindEncoderPreset(const std::string& name) {
  std::string valid;
  for (const EncoderPreset& preset : EncoderPresets()) {
    if (name == preset.name) return preset;
    valid += valid.empty() ? preset.name : std::string(", ") + preset.name;
  }
  return InvalidArgument("unknown preset '" + name + "' (valid: " + valid + ")");
}

uint32_t PresetAnchorCount(const EncoderPreset& preset, uint32_t num_vertices) {
  return std::max<uint32_t>(1, num_vertices / std::max<uint32_t>(1, preset.anchor_divisor));
}

EncoderOptions ApplyEncoderPreset(const EncoderPreset& preset, const PresetFieldsGiven& given,
                                  uint32_t num_vertices, EncoderOptions options) {
  if (!given.basis_size && !given.target_pca_kg) options.target_pca_kg = preset.target_pca_kg;
  if (!given.basis_bits) options.basis_bits = preset.basis_bits;
  if (!given.delta_bits) options.delta_bits = preset.delta_bits;
  if (!given.anchor_count) options.anchor_count = PresetAnchorCount(preset, num_vertices);
  return options;
}

}  // namespace ddc
