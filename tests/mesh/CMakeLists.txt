ddc_add_gtest(NAME mesh_tests SOURCES
  mesh_test_util.cc
  natural_sort_test.cc
  obj_reader_test.cc
  ply_reader_test.cc
  off_reader_test.cc
  topology_report_test.cc
  round_trip_test.cc
  attribute_io_test.cc
  bad_input_test.cc
  procedural_test.cc
  write_mesh_file_test.cc
  frame_producer_writer_test.cc
  point_cache_test.cc
  gltf_writer_test.cc
  gltf_test_builder.cc
  gltf_reader_test.cc
  gltf_attributes_test.cc)
# The Khronos glTF-Validator, where tests/apps' gltf_output_cli installs it (npm).
target_compile_definitions(mesh_tests PRIVATE
  DDC_GLTF_VALIDATOR_DIR="${CMAKE_BINARY_DIR}/gltf-validator"
  DDC_VALIDATE_GLTF_JS="${PROJECT_SOURCE_DIR}/tests/apps/validate_gltf.js")
target_sources(mesh_tests PRIVATE assimp_support_test.cc)
if(DDC_WITH_ASSIMP)
  # Builds its scenes with Assimp's own types and exporter.
  target_sources(mesh_tests PRIVATE assimp_reader_test.cc)
  target_compile_definitions(mesh_tests PRIVATE DDC_TEST_WITH_ASSIMP=1)
else()
  target_compile_definitions(mesh_tests PRIVATE DDC_TEST_WITH_ASSIMP=0)
endif()

# Reads the five shared sequences and the shared glTF files (skips visibly when
# ../shared/datasets is absent).
ddc_add_gtest(NAME mesh_dataset_tests SOURCES mesh_test_util.cc dataset_test.cc
  gltf_dataset_test.cc
  LABELS unit dataset TIMEOUT 600)
