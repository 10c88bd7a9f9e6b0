find_package(CLI11 CONFIG REQUIRED)
# Uses only the public API, like an application.
add_executable(codec_run codec_run.cc)
target_link_libraries(codec_run PRIVATE ddc_bench_common ddcodec::ddcodec CLI11::CLI11)
ddc_target_warnings(codec_run)

# Internal stages of the decoder, timed one by one.
add_executable(decode_stages decode_stages.cc)
target_link_libraries(decode_stages PRIVATE ddc_internal CLI11::CLI11)
ddc_target_warnings(decode_stages)
