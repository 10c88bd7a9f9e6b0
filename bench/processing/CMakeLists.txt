ddc_add_benchmark(NAME processing_bench SOURCES processing_bench.cc
  ${PROJECT_SOURCE_DIR}/tests/processing/processing_meshes.cc
  ${PROJECT_SOURCE_DIR}/tests/support/test_meshes.cc)
