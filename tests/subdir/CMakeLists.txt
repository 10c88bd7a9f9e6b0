# A tiny application that embeds ddcodec with add_subdirectory (no tests, apps or install).
cmake_minimum_required(VERSION 3.20)
project(ddcodec_subdir_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
add_subdirectory("${DDCODEC_SOURCE_DIR}" ddcodec)
add_executable(consumer ../consumer/consumer.cc)
target_link_libraries(consumer PRIVATE ddcodec::ddcodec)
add_executable(decoder_consumer ../consumer/decoder_consumer.cc)
target_link_libraries(decoder_consumer PRIVATE ddcodec::decoder)
