#!/usr/bin/env bash
# Point caches and pipes through the tools: ddgen -> ddenc -> dddec -o x.pc2 (+ x.obj) ->
# ddenc x.pc2 --mesh x.obj -> dddec -o y.pc2, compared within the codec's error (ddcmp), the
# same for MDD; `ddenc ... -o - | dddec - -o out/` gives the frames a file gives; bad inputs
# (truncated cache, mismatched mesh, missing --mesh, a failing encoder upstream of a pipe)
# exit non-zero naming the file, and write nothing.
# Usage: point_cache_pipe_test.sh BIN_DIR WORK_DIR   (BIN_DIR: ddgen, ddenc, dddec, ddinfo, ddcmp)
set -euo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
ddgen="$bin/ddgen"; ddenc="$bin/ddenc"; dddec="$bin/dddec"; ddinfo="$bin/ddinfo"; ddcmp="$bin/ddcmp"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

"$ddgen" "$work/orig" --kind cloth --frames 20 --resolution 12 --seed 5 > /dev/null
"$ddenc" "$work/orig" -o "$work/a.ddm" -q
"$dddec" "$work/a.ddm" -o "$work/dec-a" -q

for format in pc2 mdd; do
  # The decoded frames as a cache, with the base mesh beside it.
  "$dddec" "$work/a.ddm" -o "$work/x-$format.$format" -q
  [ -s "$work/x-$format.$format" ] && [ -s "$work/x-$format.obj" ] ||
    fail "dddec -o x-$format.$format wrote no cache + mesh"
  # The cache holds exactly the frames the folder got (KG 0), and reads as the same animation.
  kg="$("$ddcmp" "$work/dec-a" "$work/x-$format.$format" --mesh "$work/x-$format.obj" --json | json_number kg)"
  [ "$kg" = "0" ] || fail "x.$format differs from the decoded folder (KG $kg)"
  # Encode the cache, decode to a cache again: within the codec's error of the original.
  "$ddenc" "$work/x-$format.$format" --mesh "$work/x-$format.obj" -o "$work/b-$format.ddm" -q
  "$ddinfo" "$work/b-$format.ddm" | output_has "frames 20" || fail "ddinfo: b-$format.ddm frames"
  "$dddec" "$work/b-$format.ddm" -o "$work/y-$format.$format" -q
  [ -s "$work/y-$format.obj" ] || fail "dddec -o y.$format wrote no base mesh"
  kg="$("$ddcmp" "$work/orig" "$work/y-$format.$format" --mesh "$work/y-$format.obj" --json | json_number kg)"
  below "$kg" 1.0 || fail "orig vs y.$format: KG $kg % too large"
  kg="$("$ddcmp" "$work/x-$format.$format" "$work/y-$format.$format" --mesh "$work/x-$format.obj" --json | json_number kg)"
  below "$kg" 1.0 || fail "x.$format vs y.$format: KG $kg % too large"
  # Existing outputs (the cache or its mesh) are refused without --force, replaced with it.
  expect 4 "y-$format.$format exists" "$dddec" "$work/b-$format.ddm" -o "$work/y-$format.$format"
  rm "$work/y-$format.$format"
  expect 4 "y-$format.obj exists" "$dddec" "$work/b-$format.ddm" -o "$work/y-$format.$format"
  [ ! -e "$work/y-$format.$format" ] || fail "a refused dddec wrote y.$format"
  "$dddec" "$work/b-$format.ddm" -o "$work/y-$format.$format" -q --force
  
done
# The extension is case-insensitive; --format forces a cache whatever the name.
"$dddec" "$work/a.ddm" -o "$work/upper.PC2" -q
"$ddenc" "$work/upper.PC2" --mesh "$work/upper.obj" -o "$work/upper.ddm" -q
"$dddec" "$work/a.ddm" -o "$work/forced" --format mdd -q
[ -s "$work/forced" ] && [ -s "$work/forced.obj" ] || fail "--format mdd wrote no cache + mesh"
expect 1 "names a point cache" "$dddec" "$work/a.ddm" -o "$work/z.pc2" --format obj
expect 1 "both the point cache and its base mesh" "$dddec" "$work/a.ddm" -o "$work/z.obj" --format pc2
no_temporaries "$work"

# --- Bad caches: exit 2 naming the file, nothing written.
expect 1 "needs --mesh" "$ddenc" "$work/x-pc2.pc2" -o "$work/bad.ddm"
expect 1 "only for a point cache" "$ddenc" "$work/orig" --mesh "$work/x-pc2.obj" -o "$work/bad.ddm"
expect 1 "needs --mesh" "$ddcmp" "$work/orig" "$work/x-pc2.pc2"
head -c 1000 "$work/x-pc2.pc2" > "$work/trunc.pc2"
expect 2 "trunc.pc2: file is shorter than its header says" \
  "$ddenc" "$work/trunc.pc2" --mesh "$work/x-pc2.obj" -o "$work/bad.ddm"
head -c 1000 "$work/x-mdd.mdd" > "$work/trunc.mdd"
expect 2 "trunc.mdd: file is shorter than its header says" \
  "$ddenc" "$work/trunc.mdd" --mesh "$work/x-pc2.obj" -o "$work/bad.ddm"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/small.obj"
expect 2 "x-pc2.pc2 has [0-9]* points but base mesh .*small.obj has 3 vertices" \
  "$ddenc" "$work/x-pc2.pc2" --mesh "$work/small.obj" -o "$work/bad.ddm"
expect 2 "missing.pc2" "$ddenc" "$work/missing.pc2" --mesh "$work/x-pc2.obj" -o "$work/bad.ddm"
[ ! -e "$work/bad.ddm" ] || fail "a failed ddenc wrote bad.ddm"
no_temporaries "$work"

# --- Pipes: the same frames as through a file; summaries on stderr, stdout only the stream.
"$ddenc" "$work/orig" -o - 2> "$work/enc.err" > "$work/piped.ddm"
cmp -s "$work/piped.ddm" "$work/a.ddm" || fail "ddenc -o - wrote other bytes than -o a.ddm"
grep -q "ddenc: .* -> -: 20 frames" "$work/enc.err" || fail "ddenc -o - printed no summary on stderr"
"$ddenc" "$work/orig" -o - -q | "$dddec" - -o "$work/dec-pipe" -q
diff -r "$work/dec-a" "$work/dec-pipe" > /dev/null || fail "the pipe decoded other frames"
"$ddenc" "$work/orig" -o - -q | "$ddinfo" - | output_has "frames 20" || fail "ddinfo - via a pipe"
"$ddenc" "$work/x-mdd.mdd" --mesh "$work/x-pc2.obj" -o - -q | "$dddec" - -o "$work/pipe.pc2" -q
[ -s "$work/pipe.pc2" ] && [ -s "$work/pipe.obj" ] || fail "cache through a pipe"
expect 1 "cannot be combined with -o -" "$ddenc" "$work/orig" -o - --json
# A failing encoder upstream writes nothing to the pipe; dddec then fails and writes nothing.
status=0
"$ddenc" "$work/trunc.pc2" --mesh "$work/x-pc2.obj" -o - 2> /dev/null |
  "$dddec" - -o "$work/dec-broken" 2> "$work/dec.err" || status=$?
[ "$status" -eq 3 ] || fail "dddec after a failed ddenc exited $status, expected 3"
grep -q "TRUNCATED" "$work/dec.err" || fail "dddec after a failed ddenc: $(cat "$work/dec.err")"
[ ! -e "$work/dec-broken" ] || fail "dddec wrote a folder from a failed pipe"
# A stream cut mid-way (an encoder killed while writing) is refused whole.
head -c "$(($(stat -c %s "$work/a.ddm") / 2))" "$work/a.ddm" | { "$dddec" - -o "$work/dec-cut" 2> /dev/null && fail "cut accepted"; true; }
[ ! -e "$work/dec-cut" ] || fail "dddec wrote a folder from a cut stream"
no_temporaries "$work"
echo "point_cache_pipe_test: OK"
