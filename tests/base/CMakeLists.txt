ddc_add_gtest(NAME base_tests SOURCES
  status_builders_test.cc
  status_macros_test.cc)
