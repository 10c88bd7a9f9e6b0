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

option(DDC_BUILD_TESTS "Build the test suite" ${DDC_TOP_LEVEL})
option(DDC_BUILD_APPS "Build the command-line tools" ${DDC_TOP_LEVEL})
option(DDC_BUILD_BENCH "Build the benchmarks" ${DDC_TOP_LEVEL})
option(DDC_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
option(DDC_WITH_CHOLMOD "Use SuiteSparse CHOLMOD (GPL-2.0+ Supernodal module) for sparse Cholesky" ON)
option(DDC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DDC_INSTALL "Generate install and export rules" ${DDC_TOP_LEVEL})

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

# The one library. Module folders add their sources to it with target_sources();
# their internal headers are included through the source root ("bitstream/...").
add_library(ddcodec)
add_library(ddcodec::ddcodec ALIAS ddcodec)
set_target_properties(ddcodec PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
include(GenerateExportHeader)
generate_export_header(ddcodec
  BASE_NAME DDC
  EXPORT_FILE_NAME "${PROJECT_BINARY_DIR}/include/ddcodec/export.h")
configure_file(cmake/version.h.in "${PROJECT_BINARY_DIR}/include/ddcodec/version.h" @ONLY)
target_include_directories(ddcodec
  PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
ddc_target_warnings(ddcodec)
ddc_link_dependencies(ddcodec)

# Internal modules, lowest layer first. Dependencies point one way:
# base <- bitstream <- {pca, connectivity}; base <- {mesh, laplacian, metrics};
# codec joins them all; processing builds on laplacian; apps use only the public API.
foreach(module IN ITEMS base mesh bitstream pca laplacian connectivity metrics codec processing)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()

# Tests and internal tools see the internals: the source root plus every dependency.
add_library(ddc_internal INTERFACE)
target_link_libraries(ddc_internal INTERFACE ddcodec ${DDC_PRIVATE_DEPENDENCIES})
target_include_directories(ddc_internal INTERFACE ${PROJECT_SOURCE_DIR})

if(DDC_BUILD_APPS AND EXISTS "${PROJECT_SOURCE_DIR}/apps/CMakeLists.txt")
  add_subdirectory(apps)
endif()
if(DDC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DDC_BUILD_BENCH AND EXISTS "${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
if(DDC_INSTALL)
  include(DdcInstall)
endif()
