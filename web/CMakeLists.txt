# The WebAssembly decoder: ddcodec's decoder-only library and a small binding
# (src/ddcodec_wasm.cc), compiled by Debian's Emscripten. Configure it with emcmake; the
# dependencies come from Debian's source packages, which scripts/build-web.sh fetches
# (`apt-get source draco libzstd`) and, for Draco, builds with Draco's own CMake:
#   DDC_DRACO_SOURCE_DIR  the unpacked draco source package
#   DDC_DRACO_BUILD_DIR   its Emscripten build (libdraco_decoder.a, draco/draco_features.h)
#   DDC_ZSTD_SOURCE_DIR   the unpacked libzstd source package (its decompressor is compiled here)
# Eigen is header-only: Debian's libeigen3-dev headers are used as they are. No CHOLMOD: the
# decoder solves with Eigen's SimplicialLDLT (laplacian/sparse_solver.cc).
cmake_minimum_required(VERSION 3.20)
project(ddcodec_web LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is built by Emscripten: run scripts/build-web.sh (or emcmake cmake)")
endif()
foreach(input IN ITEMS DDC_DRACO_SOURCE_DIR DDC_DRACO_BUILD_DIR DDC_ZSTD_SOURCE_DIR)
  if(NOT IS_DIRECTORY "${${input}}")
    message(FATAL_ERROR "${input} must name a folder (scripts/build-web.sh sets it)")
  endif()
endforeach()

# Native WebAssembly exceptions everywhere: the decoder catches std::bad_alloc and reports
# kResourceExhausted instead of aborting (Chrome 95+, Firefox 100+, Safari 15.2+).
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)
# 128-bit SIMD (Chrome 91+, Firefox 89+, Safari 16.4+): LLVM vectorizes Eigen's scalar kernels
# and the synthesis loops, without reassociating floating point (the same frames); samba decodes
# 26 % faster (bench/RESULTS.md, "web").
add_compile_options(-msimd128)

# Eigen: Debian's headers. Only that folder is put on the include path, never /usr/include,
# whose glibc headers must not shadow Emscripten's libc.
find_path(DDC_EIGEN_INCLUDE_DIR signature_of_eigen3_matrix_library
  PATHS /usr/include/eigen3 NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(Eigen3::Eigen INTERFACE IMPORTED)
target_include_directories(Eigen3::Eigen SYSTEM INTERFACE "${DDC_EIGEN_INCLUDE_DIR}")

# xxHash: Debian's one header, copied alone into the build folder, with its implementation
# inlined where it is used (XXH_INLINE_ALL) instead of linking libxxhash.so.
find_file(DDC_XXHASH_HEADER xxhash.h PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH
  REQUIRED)
configure_file("${DDC_XXHASH_HEADER}" "${PROJECT_BINARY_DIR}/xxhash-include/xxhash.h" COPYONLY)
add_library(XXHASH::XXHASH INTERFACE IMPORTED)
target_include_directories(XXHASH::XXHASH SYSTEM INTERFACE "${PROJECT_BINARY_DIR}/xxhash-include")
target_compile_definitions(XXHASH::XXHASH INTERFACE XXH_INLINE_ALL)

# zstd: the decompressor and its common files only (no compressor, legacy formats or assembly).
file(GLOB DDC_ZSTD_SOURCES "${DDC_ZSTD_SOURCE_DIR}/lib/common/*.c"
  "${DDC_ZSTD_SOURCE_DIR}/lib/decompress/*.c")
add_library(ddc_web_zstd STATIC ${DDC_ZSTD_SOURCES})
target_include_directories(ddc_web_zstd SYSTEM PUBLIC "${DDC_ZSTD_SOURCE_DIR}/lib")
target_compile_definitions(ddc_web_zstd PRIVATE ZSTD_DISABLE_ASM ZSTD_LEGACY_SUPPORT=0
  XXH_NAMESPACE=ZSTD_)
add_library(zstd::libzstd_static ALIAS ddc_web_zstd)

# Draco: its decoder's objects, built by Draco's own CMake and archived by build-web.sh.
add_library(draco::draco_static STATIC IMPORTED)
set_target_properties(draco::draco_static PROPERTIES
  IMPORTED_LOCATION "${DDC_DRACO_BUILD_DIR}/libdraco_decoder.a"
  INTERFACE_INCLUDE_DIRECTORIES "${DDC_DRACO_SOURCE_DIR}/src;${DDC_DRACO_BUILD_DIR}")

# ddcodec itself, decoder only.
set(DDC_DECODER_ONLY ON)
set(DDC_WITH_CHOLMOD OFF)
foreach(whole_library_option IN ITEMS DDC_BUILD_TESTS DDC_BUILD_APPS DDC_BUILD_BENCH
                                     DDC_INSTALL DDC_CHECK_LAYERS)
  set(${whole_library_option} OFF)
endforeach()
add_subdirectory("${PROJECT_SOURCE_DIR}/.." ddcodec EXCLUDE_FROM_ALL)

# ddcodec-wasm.js + ddcodec-wasm.wasm: a factory (createDDCodecWasm) that web/js/ddcodec-worker.js
# loads. No file system, memory grows up to 4 GiB.
add_executable(ddcodec-wasm src/ddcodec_wasm.cc)
target_link_libraries(ddcodec-wasm PRIVATE ddcodec::decoder)
target_compile_options(ddcodec-wasm PRIVATE -Wall -Wextra -Wshadow)
target_link_options(ddcodec-wasm PRIVATE
  -lembind
  -sMODULARIZE=1
  -sEXPORT_NAME=createDDCodecWasm
  -sENVIRONMENT=web,worker,node
  -sFILESYSTEM=0
  -sALLOW_MEMORY_GROWTH=1
  -sMAXIMUM_MEMORY=4GB)
