ddc_add_gtest(NAME connectivity_tests SOURCES
  connectivity_test.cc
  mesh_generators.cc
  order_coding_test.cc)
ddc_add_gtest(NAME connectivity_golden_tests LABELS unit golden SOURCES
  connectivity_golden_test.cc
  mesh_generators.cc)
# Vertices in 10^6 faces (duplicates, a polygon's fan): not timed, the TIMEOUT is the guard
# (a few seconds now; minutes to hours before Draco's points were capped at 256 faces).
ddc_add_gtest(NAME connectivity_busy_vertex_tests SOURCES busy_vertex_test.cc mesh_generators.cc
  TIMEOUT 120)
