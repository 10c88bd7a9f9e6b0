#!/usr/bin/env bash
# Whole-process wall time and peak RSS of ddenc and dddec on one sequence, as a user runs
# them (bench/RESULTS.md, "codec: process footprint"), next to the float32 size of the
# animation; then the decoder's stages (decode_stages, median of 7).
# Usage: bench/codec/process_footprint.sh BUILD_DIR SEQUENCE_DIR [ddenc args...]
#   default ddenc args: --basis-size 55 --basis-bits 18 --delta-bits 10
# Each tool runs 3 times; the table shows the median wall time and the largest peak RSS.
set -euo pipefail
build="$1"; seq="$2"; shift 2
if [ $# -eq 0 ]; then set -- --basis-size 55 --basis-bits 18 --delta-bits 10; fi
out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT
num() { grep -o "\"$1\":[-0-9.eE+]*" | head -1 | cut -d: -f2; }
"$build/apps/ddenc" "$seq" -o "$out/s.ddm" --json "$@" > "$out/j"
V="$(num vertices < "$out/j")"; F="$(num frames < "$out/j")"
input_mb="$(awk -v v="$V" -v f="$F" 'BEGIN { printf "%.1f", v * f * 3 * 4 / 1e6 }')"
measure() {  # label, command...: prints "| label | median wall | max RSS MB | ratio |"
  local label="$1"; shift
  local walls=() rss=0
  for _ in 1 2 3; do
    /usr/bin/time -f '%e %M' -o "$out/t" "$@" > /dev/null
    read -r wall kb < "$out/t"
    walls+=("$wall"); [ "$kb" -gt "$rss" ] && rss="$kb"
  done
  local median; median="$(printf '%s\n' "${walls[@]}" | sort -n | sed -n 2p)"
  printf '| %s | %s | %.1f | %.2f |\n' "$label" "$median" "$(awk -v k="$rss" 'BEGIN { print k * 1024 / 1e6 }')" \
    "$(awk -v k="$rss" -v i="$input_mb" 'BEGIN { print k * 1024 / 1e6 / i }')"
}
echo "Sequence $(basename "$seq"): V = $V, F = $F, float32 positions $input_mb MB; ddenc $*; stream $(num bytes < "$out/j") B, $(num bpfv < "$out/j") bpfv."
echo
echo "| process | wall s (median of 3) | peak RSS MB (max of 3) | RSS / float32 input |"
echo "|---|---|---|---|"
measure "ddenc (read, encode, self-check, write)" "$build/apps/ddenc" "$seq" -o "$out/e.ddm" --force -q "$@"
measure "dddec (decode, synthesize, write OBJ)" "$build/apps/dddec" "$out/s.ddm" -o "$out/frames" --force -q
measure "dddec --frames 0 (decode, one frame)" "$build/apps/dddec" "$out/s.ddm" -o "$out/one" --force -q --frames 0
measure "process baseline (dddec --version)" "$build/apps/dddec" --version
echo
echo '```'
"$build/bench/codec/decode_stages" "$out/s.ddm" --repeat 7
echo '```'
