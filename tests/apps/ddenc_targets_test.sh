#!/usr/bin/env bash
# ddenc rate control as a user meets it (issue 16): the targets that once ended in exit 7
# ("rate control ran no trial": small meshes whose first shape was the probe's) now end in a
# stream, the README's example included; a target out of reach exits 5 naming the closest rate;
# and with --json every failure is one JSON object on stdout.
# Usage: ddenc_targets_test.sh BIN_DIR WORK_DIR   (BIN_DIR holds ddgen, ddenc, dddec)
set -euo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
ddgen="$bin/ddgen"; ddenc="$bin/ddenc"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

"$ddgen" "$work/t" > /dev/null
"$ddgen" "$work/g" --kind two-component > /dev/null
"$ddgen" "$work/t2" --seed 2 > /dev/null
"$ddgen" "$work/sample" --kind tube --frames 60 --seed 1 > /dev/null  # the README's sample

# Each ends in a stream (exit 0) or in exit 5 with the closest rate; never anything else.
run_target() {
  local input="$1" target="$2" status=0 err
  err="$("$ddenc" "$work/$input" -o "$work/x.ddm" --target-bpfv "$target" --force -q 2>&1)" || status=$?
  case "$status" in
    0) [ -s "$work/x.ddm" ] || fail "$input --target-bpfv $target: exit 0 without a stream" ;;
    5) grep -q "closest reached [0-9.]* bpfv" <<<"$err" ||
         fail "$input --target-bpfv $target: exit 5 without the closest rate: $err" ;;
    *) fail "$input --target-bpfv $target exited $status: $err" ;;
  esac
  rm -f "$work/x.ddm"
}
for target in 1.5 1.55 1.6; do run_target t "$target"; done
for target in 1.0 1.1 1.2; do run_target g "$target"; done
run_target t2 1.5
# The README's example must be met, not merely reached.
"$ddenc" "$work/sample" -o "$work/sample.ddm" --target-bpfv 1.5 -q ||
  fail "the README's example (--target-bpfv 1.5 on the sample tube) exited $?"

# Out of reach: exit 5, the closest rate named, nothing written.
expect 5 "missed --target-bpfv 0.01: closest reached" "$ddenc" "$work/t" -o "$work/low.ddm" --target-bpfv 0.01 --effort 0
[ ! -e "$work/low.ddm" ] || fail "a missed target wrote a stream"

# --json: failures print one object on stdout, with the exit code, the status and the message.
status=0
out="$("$ddenc" "$work/t" -o "$work/low.ddm" --target-bpfv 0.01 --effort 0 --json 2>/dev/null)" || status=$?
[ "$status" = 5 ] || fail "--json target missed exited $status"
grep -q '^{"error":{"tool":"ddenc","exit_code":5,"message":"rate control missed' <<<"$out" ||
  fail "--json target missed printed: $out"
status=0
out="$("$ddenc" "$work/missing" -o "$work/m.ddm" --json 2>/dev/null)" || status=$?
[ "$status" = 2 ] || fail "--json missing input exited $status"
grep -q '"exit_code":2,"status":"IO_ERROR","message":".*missing' <<<"$out" ||
  fail "--json missing input printed: $out"
[ "$(wc -l <<<"$out")" = 1 ] || fail "--json printed more than one line: $out"
status=0
out="$("$ddenc" "$work/t" -o "$work/m.ddm" --json --effort 3 --target-bpfv 1 2>/dev/null)" || status=$?
[ "$status" = 1 ] || fail "--json bad effort exited $status"
grep -q '"exit_code":1,"message":"--effort must be 0, 1 or 2"' <<<"$out" || fail "--json usage error printed: $out"
echo "ddenc_targets_test: OK"
