#!/usr/bin/env bash
# The viewer page (web/viewer/) in headless Chromium: a ddgen animation, encoded by ddenc, opened
# by ?src= and by the file picker must give the title's frame and vertex counts and the sums of
# all coordinates that the native dddec gives (via .pc2); a corrupt, a truncated and a missing
# stream, and a site without its .wasm, must each show an error and leave the tab answering
# (viewer_test.mjs does the browser part). Chromium is driven by npm's playwright-core,
# screenshots read by npm's pngjs: both are installed into WORK_DIR/npm when missing (never into
# the sources). Exits 77 (skipped) when the site has not been built, or without node, npm,
# chromium or those packages.
# Usage: web_viewer_test.sh BIN_DIR WEB_DIR WORK_DIR
#   BIN_DIR: ddgen, ddenc, dddec; WEB_DIR: what scripts/build-web.sh built
set -euo pipefail
bin="$1"; web="$2"; work="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$here/../apps/cli_test_lib.sh"

skip() { echo "SKIP: $*"; exit 77; }
if [ ! -f "$web/ddcodec-wasm.wasm" ]; then
  skip "DDC_WEB_DIR has no WebAssembly build (run scripts/build-web.sh)"
fi
[ -f "$web/viewer/index.html" ] || skip "DDC_WEB_DIR has no viewer/ (run scripts/build-web.sh)"
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  skip "node or npm not found"
fi
chromium="${DDC_CHROMIUM:-$(command -v chromium || true)}"
if [ -z "$chromium" ] || [ ! -x "$chromium" ]; then
  skip "chromium not found (set DDC_CHROMIUM to a Chromium or Chrome binary)"
fi

# npm packages: kept across runs in WORK_DIR/npm; everything else is made anew in WORK_DIR/run.
npm_dir="$work/npm"; run="$work/run"
rm -rf "$run"; mkdir -p "$run/site/streams" "$npm_dir"
if [ ! -d "$npm_dir/node_modules/playwright-core" ] || [ ! -d "$npm_dir/node_modules/pngjs" ]; then
  if ! timeout 300 npm install --prefix "$npm_dir" --no-save --no-package-lock --no-audit \
      --no-fund playwright-core pngjs > "$run/npm.log" 2>&1; then
    cat "$run/npm.log"
    skip "npm install playwright-core pngjs failed (network?)"
  fi
fi

# The streams: a good one, the same with 4 bytes flipped in the middle, its first half.
"$bin/ddgen" "$run/orig" --kind tube --frames 40 > /dev/null
streams="$run/site/streams"
"$bin/ddenc" "$run/orig" -o "$streams/tube.ddm" -q
"$bin/dddec" "$streams/tube.ddm" -o "$run/tube.pc2" -q
# A stream with frame times: the animation as a glTF at 12 fps, encoded again.
"$bin/dddec" "$streams/tube.ddm" -o "$run/tube12.glb" --fps 12 -q
"$bin/ddenc" "$run/tube12.glb" -o "$streams/timed.ddm" -q
size="$(stat -c %s "$streams/tube.ddm")"
cp "$streams/tube.ddm" "$streams/corrupt.ddm"
for offset in $((size / 2)) $((size / 2 + 1)) $((size / 2 + 2)) $((size / 2 + 3)); do
  byte="$(od -An -tu1 -j "$offset" -N 1 "$streams/tube.ddm" | tr -d ' ')"
  # shellcheck disable=SC2059  # the format is the escaped byte
  printf "\\$(printf %03o $((byte ^ 0xff)))" |
    dd of="$streams/corrupt.ddm" bs=1 seek="$offset" conv=notrunc status=none
done
cmp -s "$streams/tube.ddm" "$streams/corrupt.ddm" && fail "corrupt.ddm is the same as tube.ddm"
head -c $((size / 2)) "$streams/tube.ddm" > "$streams/truncated.ddm"
# The native decoder refuses both (exit 3), so the page must too.
expect 3 "CORRUPT_DATA" "$bin/dddec" "$streams/corrupt.ddm" -o "$run/corrupt.pc2"
expect 3 "TRUNCATED" "$bin/dddec" "$streams/truncated.ddm" -o "$run/truncated.pc2"

# The site beside the streams, as links (the API at the top, the page in viewer/).
for entry in ddcodec.js ddcodec-worker.js ddcodec-wasm.js ddcodec-wasm.wasm viewer; do
  ln -s "$(cd "$web" && pwd)/$entry" "$run/site/$entry"
done
# And a copy without the WebAssembly binary, whose page must say which file is missing.
mkdir -p "$run/site/no-wasm"
for entry in ddcodec.js ddcodec-worker.js ddcodec-wasm.js viewer; do
  ln -s "$(cd "$web" && pwd)/$entry" "$run/site/no-wasm/$entry"
done

# The browser part in its own process group, so that the server (in it), Chromium and anything
# they started end with it, however this script ends.
setsid node "$here/viewer_test.mjs" "$npm_dir" "$chromium" "$run/site" "$run/tube.pc2" &
node_pid=$!
trap 'kill -- -"$node_pid" 2> /dev/null || true' EXIT
status=0
wait "$node_pid" || status=$?
[ "$status" -eq 0 ] || fail "viewer_test.mjs exited $status (its FAIL lines above say why)"
echo "PASS"
