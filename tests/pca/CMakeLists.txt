ddc_add_gtest(NAME pca_tests SOURCES
  basis_coding_test.cc
  streaming_pca_test.cc
  trajectory_pca_test.cc
  trajectory_rows_test.cc)
