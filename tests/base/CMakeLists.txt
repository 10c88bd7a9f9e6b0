ddc_add_gtest(NAME base_tests SOURCES
  bounding_box_test.cc
  laplacian_kind_test.cc
  parallel_test.cc
  status_builders_test.cc
  status_macros_test.cc)
