#!/usr/bin/env bash
# Builds the WebAssembly decoder and the viewer page into build/web/ (or the folder given):
#   ddcodec.js, ddcodec-worker.js, ddcodec-wasm.{js,wasm}  the JS API (web/README.md)
#   viewer/                                               the page (web/viewer/)
# Installs what is missing first, like install-deps.sh: Debian's emscripten (and dpkg-dev, which
# unpacks source packages), then fetches the sources of Debian's draco and libzstd with
# `apt-get source` (a private deb-src list; /etc/apt is not touched), builds Draco's library
# with Draco's own CMake and Emscripten, then web/CMakeLists.txt. three.js comes from npm
# (version pinned in web/package.json) into the build folder, never into the sources.
# Everything but the output lives under OUT/deps; a second run rebuilds only what changed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mkdir -p "${1:-$root/build/web}" && cd "${1:-$root/build/web}" && pwd)"
deps="$out/deps"
jobs="${DDC_JOBS:-$(nproc)}"
mkdir -p "$deps"

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
missing=()
for p in emscripten dpkg-dev nodejs npm ninja-build cmake; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    # npm is bundled with a Node.js that is not Debian's (nodesource): do not ask for both.
    if [ "$p" = npm ] && command -v npm > /dev/null; then continue; fi
    if [ "$p" = nodejs ] && command -v node > /dev/null; then continue; fi
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "build-web: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Debian's emscripten runs its JS optimizer with Debian's node-acorn, in /usr/share/nodejs,
# which a Node.js from elsewhere does not search; Draco's CMake wants EMSCRIPTEN set.
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"
export EMSCRIPTEN="${EMSCRIPTEN:-/usr/share/emscripten}"

# Sources of the release this machine runs, unpacked (with Debian's patches) by apt-get source.
codename="$(. /etc/os-release && echo "$VERSION_CODENAME")"
src="$deps/src"
if [ ! -f "$src/.fetched-$codename" ]; then
  rm -rf "$src" && mkdir -p "$src/apt/lists/partial"
  echo "deb-src http://deb.debian.org/debian $codename main" > "$src/apt/sources.list"
  apt_opts=(-q -o "Dir::Etc::SourceList=$src/apt/sources.list" -o Dir::Etc::SourceParts=/dev/null
            -o "Dir::State::Lists=$src/apt/lists")
  apt-get "${apt_opts[@]}" update > "$src/apt.log" 2>&1 || { cat "$src/apt.log"; exit 1; }
  (cd "$src" && apt-get "${apt_opts[@]}" source "draco/$codename" "libzstd/$codename") \
    >> "$src/apt.log" 2>&1 || { cat "$src/apt.log"; exit 1; }
  touch "$src/.fetched-$codename"
fi
draco_src="$(find "$src" -maxdepth 1 -type d -name 'draco-*' | head -n 1)"
zstd_src="$(find "$src" -maxdepth 1 -type d -name 'libzstd-*' | head -n 1)"
if [ -z "$draco_src" ] || [ -z "$zstd_src" ]; then
  echo "build-web: apt-get source left no draco-* or libzstd-* folder in $src" >&2; exit 1
fi

# Draco's decoder, built by its own CMake (no JS glue: our binding is web/src/ddcodec_wasm.cc):
# only the object libraries decoding needs (61 of Draco's 101 files), archived as
# libdraco_decoder.a. A missing one shows as an undefined symbol when ddcodec-wasm links.
draco_decoder_parts=(draco_attributes draco_compression_attributes_dec draco_compression_bit_coders
  draco_compression_decode draco_compression_entropy draco_compression_mesh_dec
  draco_compression_options draco_compression_point_cloud_dec draco_core draco_mesh draco_metadata
  draco_metadata_dec draco_point_cloud draco_points_dec)
emcmake cmake -S "$draco_src" -B "$deps/draco-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DDRACO_JS_GLUE=OFF -DCMAKE_CXX_FLAGS=-fwasm-exceptions > "$deps/draco-cmake.log" 2>&1 \
  || { cat "$deps/draco-cmake.log"; exit 1; }
cmake --build "$deps/draco-build" -j "$jobs" --target "${draco_decoder_parts[@]}"
draco_objects=()
for part in "${draco_decoder_parts[@]}"; do
  while IFS= read -r object; do draco_objects+=("$object"); done \
    < <(find "$deps/draco-build/CMakeFiles/$part.dir" -name '*.o' | sort)
done
rm -f "$deps/draco-build/libdraco_decoder.a"
emar rcs "$deps/draco-build/libdraco_decoder.a" "${draco_objects[@]}"

emcmake cmake -S "$root/web" -B "$deps/wasm-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DDDC_DRACO_SOURCE_DIR="$draco_src" -DDDC_DRACO_BUILD_DIR="$deps/draco-build" \
  -DDDC_ZSTD_SOURCE_DIR="$zstd_src" > "$deps/wasm-cmake.log" 2>&1 \
  || { cat "$deps/wasm-cmake.log"; exit 1; }
cmake --build "$deps/wasm-build" -j "$jobs" --target ddcodec-wasm

# three.js for the viewer, at the version web/package.json pins.
if [ ! -f "$deps/npm/node_modules/three/build/three.module.js" ] \
    || [ "$root/web/package.json" -nt "$deps/npm/package.json" ]; then
  mkdir -p "$deps/npm" && cp "$root/web/package.json" "$deps/npm/package.json"
  (cd "$deps/npm" && npm install --no-audit --no-fund --no-package-lock --omit=dev) \
    > "$deps/npm.log" 2>&1 || { cat "$deps/npm.log"; exit 1; }
fi

# The site: the API at the top, the page in viewer/.
cp "$deps/wasm-build/ddcodec-wasm.js" "$deps/wasm-build/ddcodec-wasm.wasm" "$out/"
cp "$root/web/js/ddcodec.js" "$root/web/js/ddcodec-worker.js" "$out/"
mkdir -p "$out/viewer"
cp "$root"/web/viewer/* "$out/viewer/"
# three.module.js imports three.core.js from the same folder (three r171 and later).
cp "$deps"/npm/node_modules/three/build/three.{module,core}.js "$out/viewer/"
# The one addon the page imports (as three/addons/..., its import map's prefix).
mkdir -p "$out/viewer/addons/controls"
cp "$deps"/npm/node_modules/three/examples/jsm/controls/OrbitControls.js "$out/viewer/addons/controls/"
echo "build-web: built $out (serve it with scripts/serve-web.sh)"
