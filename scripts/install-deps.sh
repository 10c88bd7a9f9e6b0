#!/usr/bin/env bash
# Installs, with apt-get, the Debian 12 packages ddcodec needs to build, test and benchmark.
# Only what is missing is installed; run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev          # dense and sparse linear algebra
  libsuitesparse-dev     # CHOLMOD sparse Cholesky
  libdraco-dev draco     # Edgebreaker connectivity coding; draco_encoder for the baseline
  libzstd-dev zstd       # metadata chunk compression; zstd baseline
  libxxhash-dev          # XXH64 chunk checksums
  libassimp-dev          # FBX, Collada, ... input (mesh/assimp_*.cc, CMake option DDC_WITH_ASSIMP)
  libtinygltf-dev        # glTF 2.0 parsing (mesh/gltf_*.cc; header only, see DdcDependencies.cmake)
  libcli11-dev           # command-line parsing for the tools
  libspectra-dev         # Lanczos condition-number estimates
  libcgal-dev            # Delaunay triangulation for bench/experiments (header-only, with GMP/Boost)
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev     # JSON for tinygltf (mesh/) and the golden files' expected.json in tests
  clang-14 libclang-rt-14-dev  # libFuzzer targets
  clang-format-14        # the format check (scripts/check-format.sh, ctest "format")
  python3-numpy python3-matplotlib  # bench scripts (run with /usr/bin/python3)
  python3-dev pybind11-dev           # the Python module (python/, DDC_BUILD_PYTHON)
  python3-pytest python3-venv python3-setuptools python3-wheel  # its tests and `pip install .`
  chromium               # headless browser for the viewer tests (tests/web; emscripten: build-web.sh)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
