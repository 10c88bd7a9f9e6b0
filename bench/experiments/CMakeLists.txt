# The thesis's experiments (docs/experiments.md): run_experiments.sh builds and runs this.
# Needs CGAL (header-only, Debian libcgal-dev) for the Delaunay triangulation of the peaks
# samples; without it the program is not built.
find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "CGAL not found: bench/experiments (docs/experiments.md) is not built")
  return()
endif()
add_executable(experiments experiments.cc ${PROJECT_SOURCE_DIR}/tests/processing/processing_meshes.cc
  ${PROJECT_SOURCE_DIR}/tests/support/test_meshes.cc)
target_link_libraries(experiments PRIVATE ddc_laplacian_bench_support ddc_internal CGAL::CGAL)
ddc_target_warnings(experiments)
