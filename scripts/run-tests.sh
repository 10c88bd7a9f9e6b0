#!/usr/bin/env bash
# Everything the test suite needs on a fresh Debian 12 machine: installs the dependencies,
# builds, builds the WebAssembly decoder and viewer into build/web (scripts/build-web.sh), runs
# every test (C++, pytest on the Python module, and the viewer in headless Chromium), builds
# the golden tests at -O0 (Debug) and runs them (the encoder must give the same symbols in both
# build types, docs/DETERMINISM.md), then rebuilds with AddressSanitizer +
# UndefinedBehaviorSanitizer and runs the suite again (the install consumers, benchmarks, the
# rate-control property sweep, ctest label property, and the browser tests are left out of
# that last run). DDC_SKIP_WEB=1, DDC_SKIP_DEBUG=1 and DDC_SKIP_SANITIZERS=1 skip those stages.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${DDC_JOBS:-$(nproc)}"

bash "$root/scripts/install-deps.sh"

bash "$root/scripts/build.sh" "$root/build"
# The WebAssembly decoder and the viewer page, which the browser tests (ctest label web) load
# from build/web (DDC_WEB_DIR).
if [ "${DDC_SKIP_WEB:-0}" != 1 ]; then
  bash "$root/scripts/build-web.sh" "$root/build/web"
fi
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure

if [ "${DDC_SKIP_DEBUG:-0}" != 1 ]; then
  cmake -S "$root" -B "$root/build-debug" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DDDC_BUILD_BENCH=OFF \
    -DDDC_BUILD_PYTHON=OFF
  cmake --build "$root/build-debug" -j "$jobs" --target codec_golden_tests bitstream_golden_tests \
    connectivity_golden_tests
  ctest --test-dir "$root/build-debug" -j "$jobs" --output-on-failure -L golden
fi

if [ "${DDC_SKIP_SANITIZERS:-0}" != 1 ]; then
  # The Python module stays out: an ASan-built extension needs the sanitizer runtime preloaded
  # into the interpreter; the decoder's safety on any bytes is the C++ tests' and fuzzers' job.
  bash "$root/scripts/build.sh" "$root/build-asan" -DDDC_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DDDC_BUILD_BENCH=OFF -DDDC_BUILD_PYTHON=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$root/build-asan" -j "$jobs" --output-on-failure -LE 'install|bench|property|web'
fi
