# A tiny application that uses an installed ddcodec through find_package (Draco's install test).
cmake_minimum_required(VERSION 3.20)
project(ddcodec_install_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ddcodec 0.1 REQUIRED CONFIG)
add_executable(consumer ../consumer/consumer.cc)
target_link_libraries(consumer PRIVATE ddcodec::ddcodec)
add_executable(decoder_consumer ../consumer/decoder_consumer.cc)
target_link_libraries(decoder_consumer PRIVATE ddcodec::decoder)
