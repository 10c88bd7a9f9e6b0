# Every dependency comes from Debian's packages (scripts/install-deps.sh); nothing is downloaded.
include(GNUInstallDirs)

# A project that embeds ddcodec may define these targets itself (web/CMakeLists.txt builds
# Draco's decoder and zstd from Debian's sources with Emscripten); they are looked for only
# when absent.
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
if(NOT TARGET draco::draco AND NOT TARGET draco::draco_static)
  find_package(draco REQUIRED CONFIG)
endif()
if(NOT TARGET zstd::libzstd_shared AND NOT TARGET zstd::libzstd_static)
  find_package(zstd REQUIRED CONFIG)
endif()
if(NOT TARGET XXHASH::XXHASH)
  find_package(XXHASH REQUIRED)
endif()
find_package(Threads REQUIRED)
if(NOT DDC_DECODER_ONLY)
  # glTF parsing for mesh/ (ReadGltfAnimation): tinygltf's implementation is compiled into
  # mesh/gltf_tinygltf.cc with hidden symbols rather than linked from Debian's libtinygltf.so,
  # because libdraco.so exports its own, older tinygltf under the same symbol names (the two
  # clash at run time). Only its header (and nlohmann/json.hpp, which it includes) is needed.
  find_package(TinyGLTF REQUIRED CONFIG)
  find_package(nlohmann_json 3 REQUIRED CONFIG)
endif()
if(DDC_WITH_CHOLMOD)
  find_package(CHOLMOD REQUIRED)
endif()
if(DDC_WITH_ASSIMP)
  # FBX, Collada, ... for mesh/assimp_*.cc (ReadAssimpAnimation); Debian's package is a shared
  # library whose config also finds draco.
  find_package(assimp CONFIG)
  if(NOT assimp_FOUND OR NOT TARGET assimp::assimp)
    message(FATAL_ERROR "DDC_WITH_ASSIMP is ON but Assimp was not found: install the Debian "
                        "package libassimp-dev (scripts/install-deps.sh), or configure with "
                        "-DDDC_WITH_ASSIMP=OFF")
  endif()
endif()

# Debian's draco and zstd export either a shared or a static target: take the first that exists.
foreach(candidate IN ITEMS draco::draco draco::draco_static)
  if(TARGET ${candidate})
    set(DDC_DRACO_TARGET ${candidate})
    break()
  endif()
endforeach()
foreach(candidate IN ITEMS zstd::libzstd_shared zstd::libzstd_static)
  if(TARGET ${candidate})
    set(DDC_ZSTD_TARGET ${candidate})
    break()
  endif()
endforeach()
if(NOT DDC_DRACO_TARGET OR NOT DDC_ZSTD_TARGET)
  message(FATAL_ERROR "draco or zstd found, but without a usable imported target")
endif()

set(DDC_PRIVATE_DEPENDENCIES Eigen3::Eigen ${DDC_DRACO_TARGET} ${DDC_ZSTD_TARGET} XXHASH::XXHASH
    Threads::Threads)
if(DDC_WITH_CHOLMOD)
  list(APPEND DDC_PRIVATE_DEPENDENCIES CHOLMOD::CHOLMOD)
endif()
if(DDC_WITH_ASSIMP)
  list(APPEND DDC_PRIVATE_DEPENDENCIES assimp::assimp)
endif()

# The public API carries no dependency types, so every dependency is PRIVATE; for a static
# ddcodec the exported link interface still names them ($<LINK_ONLY:...>), and the package
# config re-finds them.
function(ddc_link_dependencies target)
  target_link_libraries(${target} PRIVATE ${DDC_PRIVATE_DEPENDENCIES})
  if(DDC_WITH_CHOLMOD)
    target_compile_definitions(${target} PRIVATE DDC_WITH_CHOLMOD=1)
  endif()
endfunction()
