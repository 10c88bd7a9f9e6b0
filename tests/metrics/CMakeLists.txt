ddc_add_gtest(NAME metrics_tests
  SOURCES
    compare_animations_test.cc
    compare_views_test.cc
    diameter_test.cc
    edge_graph_test.cc
    sted_test.cc
  LABELS unit)
