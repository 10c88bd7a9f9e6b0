#!/usr/bin/env bash
# ddgen writes every kind in every format; ddmeshinfo reads it, writes it in another format and
# the copy reads back with the same positions hash. Bad usage exits non-zero with a message and
# leaves existing folders alone.  Usage: ddgen_ddmeshinfo_test.sh DDGEN DDMESHINFO WORK_DIR
set -euo pipefail
ddgen="$1"; info="$2"; work="$3"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$work"; mkdir -p "$work"
hash_of() { sed -n 's/^ *positions hash *//p'; }

for kind in tube cloth two-component sphere; do
  for format in obj ply ply-ascii ply-be off; do
    "$ddgen" "$work/$kind-$format" --kind "$kind" --frames 3 --seed 5 --format "$format" > /dev/null
    a="$("$info" "$work/$kind-$format" --write "$work/$kind-$format-copy" --format obj | hash_of)"
    b="$("$info" "$work/$kind-$format-copy" | hash_of)"
    [ -n "$a" ] && [ "$a" = "$b" ] || { echo "FAIL: $kind $format: hash $a vs $b"; exit 1; }
  done
done
"$info" "$work/two-component-obj" | output_has "components *2" || { echo "FAIL: components"; exit 1; }
# A single file reads too.
"$info" "$work/sphere-off/0000.off" | output_has "frames *1 " || { echo "FAIL: single file"; exit 1; }

expect_failure() {  # expect_failure PATTERN COMMAND...
  local pattern="$1"; shift
  local out status=0
  out="$("$@" 2>&1)" || status=$?
  [ "$status" -ne 0 ] || { echo "FAIL: '$*' succeeded"; exit 1; }
  grep -q -- "$pattern" <<<"$out" || { echo "FAIL: '$*' said: $out"; exit 1; }
}
before="$(ls "$work/tube-obj")"
expect_failure "not empty" "$ddgen" "$work/tube-obj" --kind sphere
[ "$(ls "$work/tube-obj")" = "$before" ] || { echo "FAIL: refused write changed the folder"; exit 1; }
"$ddgen" "$work/tube-obj" --kind sphere --frames 2 --force > /dev/null
[ "$(ls "$work/tube-obj" | wc -l)" = 2 ] || { echo "FAIL: --force did not replace"; exit 1; }
expect_failure "unknown procedural kind" "$ddgen" "$work/x" --kind cube
expect_failure "unknown mesh format" "$ddgen" "$work/x" --format stl
expect_failure "frames must be" "$ddgen" "$work/x" --frames 0
expect_failure "does not exist" "$info" "$work/missing"
[ ! -e "$work/x" ] || { echo "FAIL: failed ddgen left $work/x"; exit 1; }
echo "ddgen/ddmeshinfo: OK"
