ddc_add_gtest(NAME codec_tests SOURCES
  anchor_selection_test.cc
  animation_test.cc
  attributes_test.cc
  codec_roundtrip_test.cc
  coding_blocks_test.cc
  dd_weight_coding_test.cc
  decode_robustness_test.cc
  encode_view_test.cc
  frame_decoder_test.cc
  frame_times_test.cc
  point_grid_test.cc
  reference_extent_test.cc
  stream_section_test.cc)

# Golden streams (tests/golden/v2, v3): content shared by the test and the one-off generator.
add_library(codec_golden_streams STATIC golden_streams.cc)
target_link_libraries(codec_golden_streams PUBLIC ddc_internal)
ddc_add_gtest(NAME codec_golden_tests SOURCES golden_codec_test.cc LABELS golden)
target_link_libraries(codec_golden_tests PRIVATE codec_golden_streams)

# Not a test: writes a golden directory once. Never rerun on committed files.
add_executable(make_codec_golden make_codec_golden.cc)
target_link_libraries(make_codec_golden PRIVATE codec_golden_streams ddc_test_support)

ddc_add_gtest(NAME codec_dataset_tests SOURCES codec_dataset_test.cc decoder_threads_test.cc
  LABELS "unit;dataset" TIMEOUT 900)

# Public API extensions for the tools (issue 8): InspectStream, EncodeToTarget, its option
# checks, the presets.
ddc_add_gtest(NAME codec_tools_tests SOURCES
  presets_test.cc
  rate_control_options_test.cc
  rate_control_test.cc
  stream_inspect_test.cc)

# Every rate and distortion target on every procedural kind ends in a stream (issue 16).
ddc_add_gtest(NAME codec_rate_control_property_tests SOURCES rate_control_property_test.cc
  LABELS "unit;property" TIMEOUT 600)

# Hostile headers (issue 11): its own binary, because it replaces operator new and wraps malloc
# and friends to count what the decoder allocates (Eigen's storage included).
# Hostile streams (issue 16): crafted from a real one, shared with the command-line tests,
# which get them as files from make_hostile_streams.
add_library(codec_hostile_streams STATIC hostile_streams.cc)
target_link_libraries(codec_hostile_streams PUBLIC ddc_internal)
ddc_target_warnings(codec_hostile_streams)
add_executable(make_hostile_streams make_hostile_streams.cc)
target_link_libraries(make_hostile_streams PRIVATE codec_hostile_streams)
ddc_target_warnings(make_hostile_streams)
ddc_add_gtest(NAME codec_hostile_header_tests SOURCES hostile_header_test.cc)
target_link_libraries(codec_hostile_header_tests PRIVATE codec_hostile_streams)
target_link_options(codec_hostile_header_tests PRIVATE
  -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign)

# Rate control's searches on synthetic functions (issue 22): the 1-D step search, the pattern
# search.
ddc_add_gtest(NAME codec_rate_search_tests SOURCES
  pattern_search_test.cc
  step_search_test.cc)
