# The decoder-only library on its own: a test program linked with ddcodec::decoder and nothing
# else of ddcodec (so any decoder object that needs an encoder symbol fails this link), and a
# check of the archive's symbols.
add_executable(decoder_only_tests decoder_only_test.cc)
target_link_libraries(decoder_only_tests PRIVATE ddcodec::decoder GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(decoder_only_tests PRIVATE
  DDC_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/v6/")
ddc_target_warnings(decoder_only_tests)
gtest_discover_tests(decoder_only_tests PROPERTIES LABELS unit TIMEOUT 120)

add_test(NAME decoder_only_symbols
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_decoder_symbols.sh
    $<TARGET_FILE:ddcodec_decoder> ${CMAKE_NM})
set_tests_properties(decoder_only_symbols PROPERTIES LABELS unit)
