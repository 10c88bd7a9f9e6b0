// SPDX-License-Identifier: Apache-2.0
// ddcodec/presets.h: the preset table front ends share, its lookup and its anchor rule.
#include "ddcodec/presets.h"

#include <gtest/gtest.h>

#include <string>

#include "ddcodec/options.h"

namespace ddc {
namespace {

TEST(EncoderPresetsTest, ListsSmallBalancedHighWithTheirParameters) {
  const std::vector<EncoderPreset>& presets = EncoderPresets();
  ASSERT_EQ(presets.size(), 3u);
  EXPECT_STREQ(presets[0].name, "small");
  EXPECT_EQ(presets[0].target_pca_kg, 0.4);
  EXPECT_EQ(presets[0].basis_bits, 12u);
  EXPECT_EQ(presets[0].delta_bits, 7u);
  EXPECT_EQ(presets[0].anchor_divisor, 12u);
  EXPECT_STREQ(presets[1].name, "balanced");
  EXPECT_EQ(presets[1].target_pca_kg, 0.2);
  EXPECT_EQ(presets[1].basis_bits, 14u);
  EXPECT_EQ(presets[1].delta_bits, 10u);
  EXPECT_EQ(presets[1].anchor_divisor, 12u);
  EXPECT_STREQ(presets[2].name, "high");
  EXPECT_EQ(presets[2].target_pca_kg, 0.08);
  EXPECT_EQ(presets[2].basis_bits, 16u);
  EXPECT_EQ(presets[2].delta_bits, 12u);
  EXPECT_EQ(presets[2].anchor_divisor, 12u);
}

TEST(EncoderPresetsTest, EveryPresetGivesValidEncoderOptions) {
  for (const EncoderPreset& preset : EncoderPresets()) {
    EncoderOptions options;
    options.basis_size = 0;
    options.target_pca_kg = preset.target_pca_kg;
    options.basis_bits = preset.basis_bits;
    options.delta_bits = preset.delta_bits;
    options.anchor_count = PresetAnchorCount(preset, 1000);
    EXPECT_TRUE(ValidateEncoderOptions(options).ok()) << preset.name;
  }
}

TEST(EncoderPresetsTest, FindsEachPresetByNameAndTheDefault) {
  for (const EncoderPreset& preset : EncoderPresets()) {
    const Result<EncoderPreset> found = FindEncoderPreset(preset.name);
    ASSERT_TRUE(found.ok()) << preset.name;
    EXPECT_STREQ(found.value().name, preset.name);
    EXPECT_EQ(found.value().basis_bits, preset.basis_bits);
  }
  const Result<EncoderPreset> fallback = FindEncoderPreset(kDefaultEncoderPreset);
  ASSERT_TRUE(fallback.ok());
  EXPECT_STREQ(fallback.value().name, "balanced");
}

TEST(EncoderPresetsTest, AnUnknownNameIsRefusedListingTheValidOnes) {
  for (const std::string name : {"huge", "", "Small", "balanced "}) {
    const Result<EncoderPreset> found = FindEncoderPreset(name);
    ASSERT_FALSE(found.ok()) << name;
    EXPECT_EQ(found.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(found.status().message(),
              "unknown preset '" + name + "' (valid: small, balanced, high)");
  }
}

TEST(EncoderPresetsTest, AnchorsAreAShareOfTheVerticesAndAtLeastOne) {
  const EncoderPreset preset = FindEncoderPreset("balanced").value();
  EXPECT_EQ(PresetAnchorCount(preset, 9971), 830u);  // samba
  EXPECT_EQ(PresetAnchorCount(preset, 24), 2u);
  EXPECT_EQ(PresetAnchorCount(preset, 11), 1u);
  EXPECT_EQ(PresetAnchorCount(preset, 0), 1u);
}

TEST(EncoderPresetsTest, ApplyFillsOnlyTheFieldsNotGiven) {
  const EncoderPreset preset = FindEncoderPreset("small").value();
  EncoderOptions mine;
  mine.basis_size = 7;
  mine.target_pca_kg = 0.9;
  mine.basis_bits = 20;
  mine.delta_bits = 3;
  mine.anchor_count = 5;
  mine.laplacian = LaplacianKind::kTutte;

  const EncoderOptions none_given = ApplyEncoderPreset(preset, {}, 9971, mine);
  EXPECT_EQ(none_given.target_pca_kg, preset.target_pca_kg);
  EXPECT_EQ(none_given.basis_bits, preset.basis_bits);
  EXPECT_EQ(none_given.delta_bits, preset.delta_bits);
  EXPECT_EQ(none_given.anchor_count, PresetAnchorCount(preset, 9971));
  EXPECT_EQ(none_given.basis_size, 7u);  // not a preset field
  EXPECT_EQ(none_given.laplacian, LaplacianKind::kTutte);

  PresetFieldsGiven all;
  all.basis_bits = all.delta_bits = all.anchor_count = all.target_pca_kg = true;
  const EncoderOptions all_given = ApplyEncoderPreset(preset, all, 9971, mine);
  EXPECT_EQ(all_given.target_pca_kg, 0.9);
  EXPECT_EQ(all_given.basis_bits, 20u);
  EXPECT_EQ(all_given.delta_bits, 3u);
  EXPECT_EQ(all_given.anchor_count, 5u);

  // An explicit basis size makes the PCA rule the caller's too.
  PresetFieldsGiven basis_size_only;
  basis_size_only.basis_size = true;
  EXPECT_EQ(ApplyEncoderPreset(preset, basis_size_only, 9971, mine).target_pca_kg, 0.9);
}

}  // namespace
}  // namespace ddc
