#!/usr/bin/env bash
# The four tools end to end (zstd's playTests.sh in spirit): ddgen -> ddenc -> dddec -> ddcmp
# round trip with an error check, rate control to a bpfv target, ddinfo, every exit code
# that a command line can provoke, the messages for bad inputs, and that nothing partial is
# left behind after a failure or an interrupt.
# Usage: ddtools_test.sh BIN_DIR WORK_DIR   (BIN_DIR holds ddgen, ddenc, dddec, ddinfo, ddcmp)
set -euo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
ddgen="$bin/ddgen"; ddenc="$bin/ddenc"; dddec="$bin/dddec"; ddinfo="$bin/ddinfo"; ddcmp="$bin/ddcmp"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

"$ddgen" "$work/orig" --kind tube --frames 40 --resolution 12 --seed 3 > /dev/null
"$ddgen" "$work/other" --kind tube --frames 40 --resolution 10 --seed 3 > /dev/null
"$ddgen" "$work/short" --kind tube --frames 30 --resolution 12 --seed 3 > /dev/null
orig_listing="$(ls -l --time-style=+%s.%N "$work/orig" | md5sum)"

# --- Round trip with fixed parameters (preset), in two formats.
"$ddenc" "$work/orig" -o "$work/a.ddm" -q
[ -s "$work/a.ddm" ] || fail "ddenc wrote no stream"
"$ddinfo" "$work/a.ddm" | output_has "vertices 302, triangles 600, frames 40" || fail "ddinfo header"
"$ddinfo" "$work/a.ddm" | output_has "^  deltas " || fail "ddinfo lists no deltas chunk"
"$ddinfo" "$work/a.ddm" --json --verify | output_has '"decoded":true' || fail "ddinfo --verify"
for format in obj ply; do
  "$dddec" "$work/a.ddm" -o "$work/dec-$format" --format "$format" -q
  [ "$(ls "$work/dec-$format" | sed 's/\.[a-z]*$//')" = "$(ls "$work/orig" | sed 's/\.[a-z]*$//')" ] ||
    fail "dddec did not restore the frame names ($format)"
  kg="$("$ddcmp" "$work/orig" "$work/dec-$format" --json | json_number kg)"
  [ -n "$kg" ] && below "$kg" 3.0 && below 0.01 "$kg" || fail "round trip KG $kg ($format)"
done
# Comparing against the stream itself gives the same numbers (the writer is exact).
kg_stream="$("$ddcmp" "$work/orig" "$work/a.ddm" --json | json_number kg)"
[ "$kg_stream" = "$("$ddcmp" "$work/orig" "$work/dec-obj" --json | json_number kg)" ] ||
  fail "KG via the stream ($kg_stream) differs from KG via the decoded folder"
"$ddcmp" "$work/orig" "$work/dec-obj" | output_has "STED" || fail "ddcmp prints no STED"
# A frame range.
"$dddec" "$work/a.ddm" -o "$work/range" --frames 5:8 -q
[ "$(ls "$work/range" | wc -l)" = 3 ] || fail "--frames 5:8 did not write 3 frames"
[ "$(ls "$work/range" | head -1)" = "$(ls "$work/orig" | sed -n 6p)" ] || fail "--frames names"
# --- Order modes. The default keeps the vertex order only (faces in the coder's order).
"$ddinfo" "$work/a.ddm" | output_has "order kept: vertices" || fail "the default is not vertices"
"$ddinfo" "$work/a.ddm" --json | output_has '"order":"vertices"' || fail "ddinfo --json order"
for mode in all vertices; do
  out="$("$ddenc" "$work/orig" -o "$work/order-$mode.ddm" --keep-order "$mode" --measure)"
  grep -q "KG .* STED" <<<"$out" || fail "--measure with --keep-order $mode"
  "$ddinfo" "$work/order-$mode.ddm" | output_has "order kept: $mode" || fail "ddinfo order $mode"
  "$dddec" "$work/order-$mode.ddm" -o "$work/order-$mode" -q
  kg="$("$ddcmp" "$work/orig" "$work/order-$mode" --json | json_number kg)"
  [ -n "$kg" ] && below "$kg" 3.0 || fail "ddcmp after --keep-order $mode: KG $kg"
  kg_stream="$("$ddcmp" "$work/orig" "$work/order-$mode.ddm" --json | json_number kg)"
  [ "$kg" = "$kg_stream" ] || fail "--keep-order $mode: KG $kg (folder) vs $kg_stream (stream)"
done
# Faces in the coder's order: another list than the input's, the same triangles.
[ "$(grep '^f ' "$work/order-all/$(ls "$work/order-all" | head -1)")" != \
  "$(grep '^f ' "$work/order-vertices/$(ls "$work/order-vertices" | head -1)")" ] ||
  fail "--keep-order vertices wrote the input's face list"
cmp -s "$work/order-all.ddm" "$work/order-vertices.ddm" && fail "modes all and vertices agree"
# Reordered vertices encode and decode (but cannot be compared with the input).
"$ddenc" "$work/orig" -o "$work/reordered.ddm" --keep-order none -q
"$ddenc" "$work/orig" -o "$work/no-keep-order.ddm" --no-keep-order -q
cmp -s "$work/reordered.ddm" "$work/no-keep-order.ddm" || fail "--no-keep-order is not none"
"$dddec" "$work/reordered.ddm" -o "$work/reordered" -q
"$ddinfo" "$work/reordered.ddm" | output_has "order kept: none" || fail "ddinfo order flag"
expect 2 "is not among the triangles of" "$ddcmp" "$work/orig" "$work/reordered"
expect 1 "--measure needs the vertex order" "$ddenc" "$work/orig" -o "$work/x.ddm" \
  --keep-order none --measure
expect 1 "unknown order mode" "$ddenc" "$work/orig" -o "$work/x.ddm" --keep-order faces
expect 1 "cannot be combined" "$ddenc" "$work/orig" -o "$work/x.ddm" --keep-order all \
  --no-keep-order

# --- Rate control lands within 3 % of a bpfv target and reports KG and STED.
out="$("$ddenc" "$work/orig" -o "$work/rc.ddm" --target-bpfv 3.2 --json)"
bpfv="$(json_number bpfv <<<"$out")"
within "$bpfv" 3.2 0.03 || fail "--target-bpfv 3.2 reached $bpfv"
grep -q '"met":true' <<<"$out" || fail "rate control did not report the target met"
grep -q '"sted":' <<<"$out" || fail "rate control reported no STED"
real="$(awk -v n="$(stat -c %s "$work/rc.ddm")" 'BEGIN { print 8 * n / (40 * 302) }')"
within "$real" 3.2 0.03 || fail "the file holds $real bpfv"
"$ddenc" "$work/orig" -o "$work/rc.ddm" --target-bpfv 3.2 --force | output_has "KG .* STED" ||
  fail "the text summary lacks KG / STED"
out="$("$ddenc" "$work/orig" -o "$work/kg.ddm" --target-kg 0.8 --json --effort 0)"
below "$(json_number kg <<<"${out#*\"quality\"}")" 0.8 || fail "--target-kg 0.8 exceeded"

# --- Exit 1: usage.
expect 1 "required" "$ddenc" "$work/orig"
expect 1 "unknown-option\|The following argument" "$ddenc" "$work/orig" -o "$work/x.ddm" --bogus
expect 1 "unknown mesh format 'stl'" "$dddec" "$work/a.ddm" -o "$work/x" --format stl
expect 1 "unknown Laplacian kind" "$ddenc" "$work/orig" -o "$work/x.ddm" --laplacian cube
expect 1 "unknown preset" "$ddenc" "$work/orig" -o "$work/x.ddm" --preset huge
expect 1 "basis_bits" "$ddenc" "$work/orig" -o "$work/x.ddm" --basis-bits 40
expect 1 "cannot be combined" "$ddenc" "$work/orig" -o "$work/x.ddm" --target-bpfv 1 --delta-bits 9
expect 1 "Excludes\|excludes" "$ddenc" "$work/orig" -o "$work/x.ddm" --target-bpfv 1 --target-kg 1
expect 1 "selects no frames" "$dddec" "$work/a.ddm" -o "$work/x" --frames 8:5
expect 1 "malformed --frames" "$dddec" "$work/a.ddm" -o "$work/x" --frames a:b
grep -q "Exit status" <<<"$("$ddenc" --help)" || fail "--help lacks the exit codes"
grep -q "Examples" <<<"$("$ddenc" --help)" || fail "--help lacks examples"
for tool in "$ddenc" "$dddec" "$ddinfo" "$ddcmp"; do
  "$tool" --version | output_has "ddcodec [0-9]" || fail "$tool --version"
done

# --- Exit 2: input.
expect 2 "folder $work/missing does not exist" "$ddenc" "$work/missing" -o "$work/x.ddm"
mkdir -p "$work/bad"; cp "$work/orig/"*.obj "$work/bad/"
first="$(ls "$work/bad" | head -1)"; echo "f 1 2 999999" >> "$work/bad/$first"
expect 2 "$first" "$ddenc" "$work/bad" -o "$work/x.ddm"
expect 2 "vertex counts differ" "$ddcmp" "$work/orig" "$work/other"
expect 2 "frame counts differ" "$ddcmp" "$work/orig" "$work/short"
expect 2 "does not exist" "$ddcmp" "$work/orig" "$work/missing"
expect 2 "cannot open" "$dddec" "$work/missing.ddm" -o "$work/x"
expect 2 "is a folder" "$ddinfo" "$work/orig"

# --- Exit 3: corrupt stream.
size="$(stat -c %s "$work/a.ddm")"
head -c $((size / 2)) "$work/a.ddm" > "$work/truncated.ddm"
expect 3 "TRUNCATED" "$dddec" "$work/truncated.ddm" -o "$work/x"
expect 3 "TRUNCATED" "$ddinfo" "$work/truncated.ddm"
expect 3 "TRUNCATED" "$ddcmp" "$work/orig" "$work/truncated.ddm"
cp "$work/a.ddm" "$work/corrupt.ddm"
printf '\x55' | dd of="$work/corrupt.ddm" bs=1 seek=$((size / 2)) conv=notrunc status=none
expect 3 "CORRUPT_DATA" "$dddec" "$work/corrupt.ddm" -o "$work/x"
expect 3 "CORRUPT_DATA" "$ddinfo" "$work/corrupt.ddm"
cp "$work/orig/$first" "$work/not-a-stream.ddm"
expect 3 "bad magic" "$ddinfo" "$work/not-a-stream.ddm"
: > "$work/empty.ddm"
expect 3 "TRUNCATED" "$dddec" "$work/empty.ddm" -o "$work/x"

# --- Exit 4: output.
before="$(md5sum < "$work/a.ddm")"
expect 4 "exists (use --force" "$ddenc" "$work/orig" -o "$work/a.ddm"
[ "$(md5sum < "$work/a.ddm")" = "$before" ] || fail "a refused ddenc changed the existing file"
"$ddenc" "$work/orig" -o "$work/a.ddm" --force --preset high -q
[ "$(md5sum < "$work/a.ddm")" != "$before" ] || fail "--force did not replace the file"
expect 4 "does not exist" "$ddenc" "$work/orig" -o "$work/no/such/dir/x.ddm"
expect 4 "is a folder" "$ddenc" "$work/orig" -o "$work/orig"
expect 4 "not empty" "$dddec" "$work/a.ddm" -o "$work/dec-obj"
"$dddec" "$work/a.ddm" -o "$work/dec-obj" --force -q
touch "$work/plain-file"
expect 4 "not a folder" "$dddec" "$work/a.ddm" -o "$work/plain-file"

# --- Exit 5: rate control misses an unreachable target; nothing is written.
expect 5 "missed --target-bpfv 0.01" "$ddenc" "$work/orig" -o "$work/low.ddm" --target-bpfv 0.01 --effort 0
[ ! -e "$work/low.ddm" ] || fail "a missed target left $work/low.ddm"
"$ddenc" "$work/orig" -o "$work/low.ddm" --target-bpfv 0.01 --effort 0 --best-effort -q
[ -s "$work/low.ddm" ] || fail "--best-effort wrote nothing"

# --- Exit 6: an allocation fails (RESOURCE_EXHAUSTED). An address-space limit of 80 MB lets
# the small animation encode but not a 40401-vertex, 20-frame one (resolution 160 fails too;
# 120 stopped failing once the encoder got leaner). The sanitizers reserve terabytes of
# shadow memory, so there the small run fails too and the check is skipped. (OMP_NUM_THREADS:
# libgomp aborts when it cannot create its threads.)
"$ddgen" "$work/oom" --kind cloth --frames 20 --resolution 200 --format ply > /dev/null
memory_limited() { ( ulimit -v 80000; OMP_NUM_THREADS=1 exec "$@" ); }
if memory_limited "$ddenc" "$work/orig" -o "$work/oom-small.ddm" -q --threads 1 2>/dev/null; then
  expect 6 "RESOURCE_EXHAUSTED: .*out of memory" memory_limited "$ddenc" "$work/oom" -o "$work/oom.ddm" -q --threads 1
  [ ! -e "$work/oom.ddm" ] || fail "an out-of-memory ddenc left $work/oom.ddm"
else
  echo "SKIP: exit 6 under ulimit -v (the tools do not start with an 80 MB address space here)"
fi
rm -rf "$work/oom" "$work/oom-small.ddm"
# Exit 7 (internal) has no trigger by design (it is a bug); cli_common_tests checks its mapping.

# --- Nothing partial remains after failures, and inputs are untouched.
for x in x x.ddm missing.ddm; do [ ! -e "$work/$x" ] || fail "a failed run left $work/$x"; done
no_temporaries "$work"
[ "$(ls -l --time-style=+%s.%N "$work/orig" | md5sum)" = "$orig_listing" ] || fail "an input changed"
# Interrupted runs: either complete output or none, and never a temporary. (Where the
# signal lands is up to the scheduler; both outcomes are checked.)
"$ddgen" "$work/big" --kind cloth --frames 60 --resolution 64 --format ply > /dev/null
# (SIGINT is ignored by background jobs of a script, hence TERM and HUP.)
"$ddenc" "$work/big" -o "$work/big.ddm" -q
for signal in TERM HUP; do
  for delay in 0.1 0.3; do
    rm -rf "$work/int.ddm" "$work/int-dec"
    "$ddenc" "$work/big" -o "$work/int.ddm" -q --threads 1 & pid=$!
    sleep "$delay"; kill -s "$signal" "$pid" 2>/dev/null || true; status=0; { wait "$pid"; } 2>/dev/null || status=$?
    # A signal that lands after the output is committed (renamed into place) still kills the
    # process; then the output must be whole. Otherwise there must be none.
    if [ -e "$work/int.ddm" ]; then "$ddinfo" "$work/int.ddm" > /dev/null || fail "interrupted ddenc ($status): bad output"
    else [ "$status" -ne 0 ] || fail "ddenc succeeded without output"; fi
    "$dddec" "$work/big.ddm" -o "$work/int-dec" -q --format ply-ascii --threads 1 & pid=$!
    sleep "$delay"; kill -s "$signal" "$pid" 2>/dev/null || true; status=0; { wait "$pid"; } 2>/dev/null || status=$?
    if [ -e "$work/int-dec" ]; then [ "$(ls "$work/int-dec" | wc -l)" = 60 ] || fail "interrupted dddec ($status): incomplete"
    else [ "$status" -ne 0 ] || fail "dddec succeeded without output"; fi
    no_temporaries "$work"
  done
done
echo "ddenc/dddec/ddinfo/ddcmp: OK"
