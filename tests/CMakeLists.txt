# The test suite. Labels: unit, golden, cli, install, fuzz-replay, bench-smoke; also property (the
# rate-control sweep) and dataset (the shared sequences), which run with unit as well.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED CONFIG)  # golden files' expected.json
include(GoogleTest)

# Where tests find data: the shared datasets (absent on some machines: tests skip that part
# visibly) and the committed golden files.
get_filename_component(DDC_SHARED_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)
set(DDC_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests")

# ddc_add_gtest(NAME name SOURCES a.cc b.cc [LABELS unit ...] [TIMEOUT seconds])
# One GoogleTest executable, linked with the internals, registered test by test.
function(ddc_add_gtest)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ddc_internal ddc_test_support GTest::gtest GTest::gtest_main)
  ddc_target_warnings(${ARG_NAME})
  # gtest_discover_tests flattens PROPERTIES into one list, so LABELS "unit;property" would
  # arrive as LABELS unit, then "property" taken for a property name, and the TIMEOUT after it
  # lost (CMake issue 17812). One LABELS pair per label instead: ctest adds them up.
  set(label_properties "")
  foreach(label IN LISTS ARG_LABELS)
    list(APPEND label_properties LABELS ${label})
  endforeach()
  gtest_discover_tests(${ARG_NAME}
    PROPERTIES ${label_properties} TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

add_library(ddc_test_support STATIC support/procedural_fixture.cc support/test_meshes.cc
  support/test_paths.cc)
target_link_libraries(ddc_test_support PUBLIC ddc_internal GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(ddc_test_support PRIVATE
  DDC_TEST_DATA_DIR="${DDC_TEST_DATA_DIR}"
  DDC_SHARED_DATASETS_DIR="${DDC_SHARED_DATASETS_DIR}"
  DDC_UNPACKED_DATASETS_DIR="${PROJECT_BINARY_DIR}/datasets")
ddc_target_warnings(ddc_test_support)

# One folder per module, mirroring the sources (tests/bitstream/ for bitstream/, ...).
file(GLOB ddc_test_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT ddc_test_dirs)
foreach(dir IN LISTS ddc_test_dirs)
  if(NOT dir MATCHES "^(install|subdir|support)$" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

# Consumers: find_package(ddcodec) against an installed copy, and add_subdirectory.
if(DDC_INSTALL)
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
      -DGENERATOR=${CMAKE_GENERATOR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900)
endif()
add_test(NAME subdirectory_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/subdir_consumer
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/subdir
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/subdir/run_subdir_consumer.cmake)
set_tests_properties(subdirectory_consumer PROPERTIES LABELS install TIMEOUT 1800)

# Dependencies between modules point one way (scripts/check-layering.sh reads the #includes).
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit)

# Every tracked C++ file as clang-format 14 lays it out (.clang-format); skipped, visibly, where
# clang-format 14 is not installed.
add_test(NAME format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
