find_package(CLI11 CONFIG REQUIRED)
# Uses only the public API, like an application.
add_executable(codec_run codec_run.cc)
target_link_libraries(codec_run PRIVATE ddc_bench_common ddcodec::ddcodec CLI11::CLI11)
ddc_target_warnings(codec_run)

# Internal stages of the decoder, timed one by one.
add_executable(decode_stages decode_stages.cc)
target_link_libraries(decode_stages PRIVATE ddc_internal CLI11::CLI11)
ddc_target_warnings(decode_stages)

# CHOLMOD's orderings and simplicial / supernodal choices on a stream's normal equations.
if(DDC_WITH_CHOLMOD)
  add_executable(cholmod_orderings cholmod_orderings.cc)
  target_link_libraries(cholmod_orderings PRIVATE ddc_internal CHOLMOD::CHOLMOD CLI11::CLI11)
  ddc_target_warnings(cholmod_orderings)
endif()
