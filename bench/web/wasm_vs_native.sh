#!/usr/bin/env bash
# The WebAssembly decoder against the native one, in one run, on the same streams:
#   native dddec (one thread, and all cores) writing a .pc2 (the decode plus its file output),
#   native decode_stages' "Decode total" (FrameDecoder::Open + every frame, no I/O, one thread),
#   the WebAssembly decoder under Node.js (bench/web/wasm_decode.mjs: same V8 engine as Chromium).
# Medians of REPEAT runs (default 5); prints a Markdown table with the ratios to native.
# Usage: bench/web/wasm_vs_native.sh BUILD_DIR WEB_DIR STREAM.ddm... (REPEAT=N in the environment)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$1"; web="$2"; shift 2
repeat="${REPEAT:-5}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
wall_ms() {  # wall_ms CMD...: milliseconds of one run
  local start end
  start=$(date +%s%N); "$@" > /dev/null; end=$(date +%s%N)
  echo $(( (end - start) / 1000000 ))
}

echo "| stream | F x V | dddec 1 thread, ms | dddec all cores, ms | native decode, 1 thread, ms | wasm decode, ms | wasm / native decode | wasm / dddec 1 thread | wasm first frame, ms (instantiate + open + frame 0) |"
echo "|---|---|---|---|---|---|---|---|---|"
for stream in "$@"; do
  one=$(for _ in $(seq "$repeat"); do
    wall_ms "$build/apps/dddec" "$stream" -o "$work/x.pc2" --force -q --threads 1; done | median)
  all=$(for _ in $(seq "$repeat"); do
    wall_ms "$build/apps/dddec" "$stream" -o "$work/x.pc2" --force -q --threads 0; done | median)
  stages="$("$build/bench/codec/decode_stages" "$stream" --repeat "$repeat" --threads 1)"
  native=$(awk '/^Decode total/ {printf "%.0f", $3 * 1000}' <<< "$stages")
  wasm_json="$(node "$here/wasm_decode.mjs" "$web" "$stream" --repeat "$repeat")"
  read -r frames vertices decode latency instantiate open first < <(/usr/bin/python3 -c '
import json, sys
r = json.loads(sys.argv[1])
print(r["frames"], r["vertices"], round(r["decode"]), round(r["first_frame_latency"]),
      round(r["instantiate"]), round(r["open"]), round(r["first_frame"], 1))' "$wasm_json")
  ratio_native=$(awk -v a="$decode" -v b="$native" 'BEGIN {printf "%.2f", a / b}')
  ratio_dddec=$(awk -v a="$decode" -v b="$one" 'BEGIN {printf "%.2f", a / b}')
  echo "| $(basename "$stream") | $frames x $vertices | $one | $all | $native | $decode | $ratio_native | $ratio_dddec | $latency ($instantiate + $open + $first) |"
done
