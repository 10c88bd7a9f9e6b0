#!/usr/bin/env bash
# Hostile streams (issue 16, section 3) through the tools: every corrupt stream exits 3 from
# dddec and ddinfo --verify, with the library's message; a few hundred bytes declaring 2^20
# frames are refused by the default --max-frames before any work; stream metadata never
# reaches the terminal raw and ddinfo --json stays valid JSON; --frames past the end clamps.
# The streams come from make_hostile_streams (tests/codec/hostile_streams.h).
# Usage: hostile_streams_test.sh BIN_DIR MAKE_HOSTILE_STREAMS WORK_DIR
set -euo pipefail
bin="$1"; make_hostile="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work/streams"
dddec="$bin/dddec"; ddinfo="$bin/ddinfo"; ddcmp="$bin/ddcmp"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"
"$make_hostile" "$work/streams"
s="$work/streams"

# --- Every corrupt stream: exit 3 (CORRUPT_DATA) from every tool that decodes, nothing written.
count=0
for expect_file in "$s"/*.expect; do
  name="$(basename "$expect_file" .expect)"; piece="$(cat "$expect_file")"
  expect 3 "CORRUPT_DATA: .*$(sed 's/[][\.*^$]/\\&/g' <<<"$piece")" "$dddec" "$s/$name.ddm" -o "$work/out-$name"
  expect 3 "CORRUPT_DATA" "$ddinfo" "$s/$name.ddm" --verify
  expect 3 "CORRUPT_DATA" "$ddinfo" "$s/$name.ddm" --verify --json
  expect 3 "CORRUPT_DATA" "$ddcmp" "$s/valid.ddm" "$s/$name.ddm"
  [ ! -e "$work/out-$name" ] || fail "dddec left output for $name"
  count=$((count + 1))
done
[ "$count" -ge 15 ] || fail "only $count hostile streams"
# The chunk-table rules hold without --verify too (ddinfo reads the container).
for name in duplicate-basis deltas-not-required metadata-required; do
  expect 3 "CORRUPT_DATA" "$ddinfo" "$s/$name.ddm"
done
# Frame names the decoder refuses, ddinfo refuses as well, without --verify (it lists the names).
expect 3 "CORRUPT_DATA: metadata: .*starts with '.'" "$ddinfo" "$s/name-dotdot.ddm"
# A name with an escape sequence is shown escaped in the message, never raw.
err="$("$dddec" "$s/name-escape.ddm" -o "$work/x" 2>&1)" || true
! grep -q $'\x1b' <<<"$err" || fail "dddec passed a raw ESC to the terminal: $err"
no_temporaries "$work"

# --- Amplification: 2^20 frames in a few hundred bytes are refused by the default limits,
# at once; raising --max-frames meets --max-memory (2^20 x 23 x 12 bytes > 100 MiB).
size="$(stat -c %s "$s/many-frames.ddm")"
[ "$size" -lt 1024 ] || fail "many-frames.ddm has $size bytes"
start="$(date +%s%N)"
expect 3 "LIMIT_EXCEEDED: num_frames 1048576 exceeds the limit 65536 (raise --max-frames" \
  "$ddinfo" "$s/many-frames.ddm" --verify
expect 3 "LIMIT_EXCEEDED: num_frames 1048576 exceeds the limit 65536" "$dddec" "$s/many-frames.ddm" -o "$work/many"
expect 3 "LIMIT_EXCEEDED: .*exceed" "$dddec" "$s/many-frames.ddm" -o "$work/many" --max-frames 2000000 --max-memory 100M
expect 3 "LIMIT_EXCEEDED: .*exceed" "$ddinfo" "$s/many-frames.ddm" --verify --max-frames 2000000 --max-memory 100M
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
[ "$elapsed_ms" -lt 3000 ] || fail "refusing many-frames.ddm took $elapsed_ms ms"
[ ! -e "$work/many" ] || fail "dddec wrote frames of many-frames.ddm"
expect 1 "max-memory" "$dddec" "$s/valid.ddm" -o "$work/x" --max-memory lots
# Within raised limits it is a valid stream; --verify streams the frames (no 100 MB buffer).
"$ddinfo" "$s/many-frames.ddm" --verify --max-frames 1048576 --max-memory 2G > /dev/null ||
  fail "ddinfo --verify with raised limits"

# --- Metadata with NUL, ESC / OSC, C1 and non-UTF-8 bytes.
"$ddinfo" "$s/metadata.ddm" --json > "$work/meta.json"
python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8", errors="strict"))' "$work/meta.json" ||
  fail "ddinfo --json printed invalid JSON: $(cat -v "$work/meta.json")"
python3 - "$work/meta.json" <<'PY' || fail "ddinfo --json lost or mangled metadata: $(cat -v "$work/meta.json")"
import json, sys
m = json.load(open(sys.argv[1], encoding="utf-8"))["metadata"]
assert m["key\u0000with NUL"] == "value\u0000after NUL", m
assert m["encoder"] == "ddcodec \u001b]0;owned\u0007\u001b[2J", m
assert m["latin1"] == "caf\ufffd \ufffd\ufffd", m
assert m["c1"] == "csi \u009b31m", m
assert m["utf8"] == "na\u00efve \u20ac", m
PY
grep -q '\\u009b' "$work/meta.json" || fail "ddinfo --json passed a C1 control raw"
"$ddinfo" "$s/metadata.ddm" > "$work/meta.txt"
if LC_ALL=C grep -q $'[\x01-\x08\x0b-\x1f\x7f]\|\xc2[\x80-\x9f]' "$work/meta.txt"; then
  fail "ddinfo passed control characters to the terminal: $(cat -v "$work/meta.txt")"
fi
grep -qF 'ddcodec \x1b]0;owned\x07\x1b[2J' "$work/meta.txt" || fail "ddinfo did not show ESC escaped: $(cat -v "$work/meta.txt")"
grep -qF 'caf\xe9 \xff\xfe' "$work/meta.txt" || fail "ddinfo did not show non-UTF-8 bytes escaped"
grep -qF 'na'$'\xc3\xaf''ve' "$work/meta.txt" || fail "ddinfo mangled valid UTF-8"

# --- --frames past the end of the stream (10 frames): clamped, with a note.
err="$("$dddec" "$s/valid.ddm" -o "$work/clamped" --frames 5:50 -q 2>&1)" || fail "--frames 5:50: $err"
grep -q "note: --frames 5:50 clamped to 5:10 (the stream has 10 frames)" <<<"$err" || fail "no clamp note: $err"
[ "$(ls "$work/clamped" | tr '\n' ' ')" = "0005.obj 0006.obj 0007.obj 0008.obj 0009.obj " ] ||
  fail "--frames 5:50 wrote $(ls "$work/clamped")"
"$dddec" "$s/valid.ddm" -o "$work/whole" --frames 0:10 -q 2>"$work/err" && [ ! -s "$work/err" ] ||
  fail "--frames 0:10 noted: $(cat "$work/err")"
expect 1 "selects no frames of the stream's 10 (valid: A:B with 0 <= A < B <= 10" \
  "$dddec" "$s/valid.ddm" -o "$work/x" --frames 12:20
expect 1 "selects no frames" "$dddec" "$s/valid.ddm" -o "$work/x" --frames 10
no_temporaries "$work"
echo "hostile streams: OK ($count corrupt streams)"
