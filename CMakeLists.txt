# ddcodec: compression of animated triangle meshes with data-dependent Laplacians.
cmake_minimum_required(VERSION 3.20)
project(ddcodec VERSION 0.1.0 LANGUAGES CXX)

# Top-level detection (libigl): tests, apps and fuzzers are ours to build only
# when ddcodec is the project being built, not when embedded.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DDC_TOP_LEVEL ON)
else()
  set(DDC_TOP_LEVEL OFF)
endif()

# Only the decoder-only library, ddcodec_decoder: no encoder, no mesh files, no processing, and
# only the dependencies decoding needs (Eigen, Draco's decoder, zstd, xxHash). For players
# and the WebAssembly build (web/CMakeLists.txt), which supply Draco and zstd themselves.
option(DDC_DECODER_ONLY "Build only the decoder-only library ddcodec_decoder" OFF)
if(DDC_TOP_LEVEL AND NOT DDC_DECODER_ONLY)
  set(DDC_WHOLE_LIBRARY_DEFAULT ON)
else()
  set(DDC_WHOLE_LIBRARY_DEFAULT OFF)
endif()

option(DDC_BUILD_TESTS "Build the test suite" ${DDC_WHOLE_LIBRARY_DEFAULT})
option(DDC_BUILD_APPS "Build the command-line tools" ${DDC_WHOLE_LIBRARY_DEFAULT})
option(DDC_BUILD_BENCH "Build the benchmarks" ${DDC_WHOLE_LIBRARY_DEFAULT})
option(DDC_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
option(DDC_WITH_CHOLMOD "Use SuiteSparse CHOLMOD (GPL-2.0+ Supernodal module) for sparse Cholesky" ON)
# Reading FBX, Collada and the other animated formats Assimp imports (mesh/assimp_*.cc,
# ReadAssimpAnimation). Part of the mesh files, so off (and refused) in a decoder-only build.
if(DDC_DECODER_ONLY)
  set(DDC_ASSIMP_DEFAULT OFF)
else()
  set(DDC_ASSIMP_DEFAULT ON)
endif()
option(DDC_WITH_ASSIMP "Read FBX, Collada and other animated formats through Assimp (libassimp-dev)" ${DDC_ASSIMP_DEFAULT})
option(DDC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DDC_INSTALL "Generate install and export rules" ${DDC_WHOLE_LIBRARY_DEFAULT})
option(DDC_CHECK_LAYERS "Link one executable per layer to prove it uses only the layers below it" ${DDC_WHOLE_LIBRARY_DEFAULT})
if(DDC_DECODER_ONLY)
  foreach(whole_library_option IN ITEMS DDC_BUILD_TESTS DDC_BUILD_APPS DDC_BUILD_BENCH
                                       DDC_BUILD_FUZZERS DDC_INSTALL DDC_CHECK_LAYERS
                                       DDC_WITH_ASSIMP)
    if(${whole_library_option})
      message(FATAL_ERROR "${whole_library_option} needs the whole library; "
                          "DDC_DECODER_ONLY builds only ddcodec_decoder")
    endif()
  endforeach()
  set(DDC_BUILD_PYTHON OFF CACHE STRING "Build the Python module: ON, OFF or AUTO" FORCE)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

include(DdcCompileOptions)
include(DdcDependencies)

include(DdcPython)
include(DdcLayers)

# The layers, lowest first (each module's CMakeLists.txt defines its own with ddc_add_layer,
# naming what it depends on): base <- bitstream <- {pca, connectivity}; base <- {laplacian,
# mesh, metrics}; codec_dec joins what a decoder needs, codec_enc adds the encoder;
# processing builds on laplacian; apps use only the public API. The *_enc layers (and
# laplacian_fit) hold what only encoding needs.
# A decoder-only build defines the encoder's layers too (codec/ declares both), but builds
# only what ddcodec_decoder needs (ddc_add_layer marks every layer EXCLUDE_FROM_ALL there).
if(DDC_DECODER_ONLY)
  set(DDC_MODULES base bitstream laplacian pca connectivity metrics codec)
else()
  set(DDC_MODULES base bitstream laplacian pca connectivity metrics mesh codec processing)
endif()
foreach(module IN LISTS DDC_MODULES)
  add_subdirectory(${module})
endforeach()

if(NOT DDC_DECODER_ONLY)
  # The library applications link: every layer's objects, one archive (or shared library).
  ddc_layer_objects(DDC_ALL_OBJECTS codec_enc mesh metrics processing laplacian_properties)
  add_library(ddcodec ${DDC_ALL_OBJECTS})
  add_library(ddcodec::ddcodec ALIAS ddcodec)
  set_target_properties(ddcodec PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
endif()

# The decoder-only library: what decoding a stream needs and nothing of the encoder (no
# encoder, Draco-encoder or rate-control symbol); for players and the WebAssembly build.
# Always a static archive, libddcodec_decoder.a.
ddc_layer_objects(DDC_DECODER_OBJECTS codec_dec)
add_library(ddcodec_decoder STATIC ${DDC_DECODER_OBJECTS})
add_library(ddcodec::decoder ALIAS ddcodec_decoder)
set_target_properties(ddcodec_decoder PROPERTIES EXPORT_NAME decoder)

include(GenerateExportHeader)
if(DDC_DECODER_ONLY)
  set(DDC_LIBRARIES ddcodec_decoder)
else()
  set(DDC_LIBRARIES ddcodec ddcodec_decoder)
endif()
# export.h is generated for the whole library (its DDC_EXPORT tests ddcodec_EXPORTS, which the
# layers' objects define for a shared libddcodec), or for the decoder-only one when alone.
list(GET DDC_LIBRARIES 0 DDC_EXPORT_HEADER_TARGET)
generate_export_header(${DDC_EXPORT_HEADER_TARGET}
  BASE_NAME DDC
  EXPORT_FILE_NAME "${PROJECT_BINARY_DIR}/include/ddcodec/export.h")
configure_file(cmake/version.h.in "${PROJECT_BINARY_DIR}/include/ddcodec/version.h" @ONLY)
foreach(library IN LISTS DDC_LIBRARIES)
  target_include_directories(${library} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  ddc_link_dependencies(${library})
endforeach()

if(NOT DDC_DECODER_ONLY)
  # Tests and internal tools see the internals: the source root plus every dependency.
  add_library(ddc_internal INTERFACE)
  target_link_libraries(ddc_internal INTERFACE ddcodec ${DDC_PRIVATE_DEPENDENCIES})
  target_include_directories(ddc_internal INTERFACE ${PROJECT_SOURCE_DIR})
endif()

if(DDC_BUILD_APPS AND EXISTS "${PROJECT_SOURCE_DIR}/apps/CMakeLists.txt")
  add_subdirectory(apps)
endif()
if(DDC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DDC_PYTHON_ENABLED)
  add_subdirectory(python)
endif()
if(DDC_BUILD_BENCH AND EXISTS "${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
if(DDC_INSTALL)
  include(DdcInstall)
endif()
