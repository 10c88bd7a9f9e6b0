# Fuzz targets. Each target source defines LLVMFuzzerTestOneInput and is built twice:
#  - <name>: the libFuzzer executable, only with DDC_BUILD_FUZZERS=ON (clang; configure with
#    -DCMAKE_CXX_COMPILER=clang++-14 -DDDC_SANITIZE=ON -DDDC_BUILD_FUZZERS=ON);
#  - <name>_replay: always, with fuzz_replay_main.cc, registered as a ctest (label fuzz-replay)
#    that runs every file of corpus/<short>/ and crashes/<short>/, <short> being <name> without
#    its "_fuzzer" suffix. A crash found by a fuzzer goes to crashes/<short>/ with its fix.
# Run a fuzzer on a scratch copy of its corpus (README.md has the exact commands):
#   build-fuzz/tests/fuzz/<name> -max_total_time=60 -rss_limit_mb=2048 -malloc_limit_mb=2048 /tmp/fz-<short>
# (new corpus entries go to the first directory; add only small, interesting ones to git).
# Targets: container_reader (container + payload decoders), stream_decoder (the public decoder
# API with small DecoderLimits), mesh_reader (OBJ/PLY/OFF parsers and folder reader),
# roundtrip (Encode twice -> identical bytes -> Decode within the options' error bound).
if(DDC_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DDC_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  if(NOT DDC_SANITIZE)
    message(FATAL_ERROR "DDC_BUILD_FUZZERS needs -DDDC_SANITIZE=ON (ASan/UBSan everywhere)")
  endif()
  # Coverage feedback from the library code itself, not just from the fuzz target.
  target_compile_options(ddcodec PRIVATE -fsanitize=fuzzer-no-link)
endif()

function(ddc_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES" ${ARGN})
  if(DDC_BUILD_FUZZERS)
    add_executable(${ARG_NAME} ${ARG_SOURCES})
    target_link_libraries(${ARG_NAME} PRIVATE ddc_internal)
    target_compile_options(${ARG_NAME} PRIVATE -fsanitize=fuzzer)
    target_link_options(${ARG_NAME} PRIVATE -fsanitize=fuzzer)
    ddc_target_warnings(${ARG_NAME})
  endif()
  add_executable(${ARG_NAME}_replay ${ARG_SOURCES} fuzz_replay_main.cc)
  target_link_libraries(${ARG_NAME}_replay PRIVATE ddc_internal)
  ddc_target_warnings(${ARG_NAME}_replay)
  string(REGEX REPLACE "_fuzzer$" "" corpus_name ${ARG_NAME})
  add_test(NAME fuzz_replay_${ARG_NAME}
    COMMAND ${ARG_NAME}_replay
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus_name}
      ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${corpus_name})
  set_tests_properties(fuzz_replay_${ARG_NAME} PROPERTIES LABELS fuzz-replay TIMEOUT 300)
endfunction()

ddc_add_fuzzer(NAME container_reader_fuzzer SOURCES container_reader_fuzzer.cc)
ddc_add_fuzzer(NAME stream_decoder_fuzzer SOURCES stream_decoder_fuzzer.cc)
ddc_add_fuzzer(NAME mesh_reader_fuzzer SOURCES mesh_reader_fuzzer.cc)
ddc_add_fuzzer(NAME roundtrip_fuzzer SOURCES roundtrip_fuzzer.cc)

# Not a test: writes seed inputs from procedural animations (tests/fuzz/README.md).
add_executable(make_fuzz_seeds make_fuzz_seeds.cc)
target_link_libraries(make_fuzz_seeds PRIVATE ddc_internal)
ddc_target_warnings(make_fuzz_seeds)
