add_library(ddc_laplacian_bench_support STATIC sequence.cc)
target_link_libraries(ddc_laplacian_bench_support PUBLIC ddc_internal)

ddc_add_benchmark(NAME laplacian_bench SOURCES laplacian_bench.cc)
target_link_libraries(laplacian_bench PRIVATE ddc_laplacian_bench_support)

# Not a Google Benchmark: prints the ridge table of bench/RESULTS.md (see its header).
add_executable(dd_ridge_experiment dd_ridge_experiment.cc)
target_link_libraries(dd_ridge_experiment PRIVATE ddc_laplacian_bench_support)
ddc_target_warnings(dd_ridge_experiment)
