#!/usr/bin/env bash
# No data loss (issue 11): every tool that writes refuses an existing output without --force and
# replaces it whole with it; a read-only output folder, an injected write failure (RLIMIT_FSIZE
# with SIGXFSZ at its default action, issue 16:
# write(2) fails with EFBIG) and SIGTERM / SIGINT / SIGHUP mid-write leave nothing partial and
# no temporary behind, and an old output intact; after SIGKILL mid-write the output path still
# holds the old output (only a hidden temporary may remain). Plus the tools' byte determinism
# across runs and thread counts.
# Mid-write signals are made deterministic with the tools' test hook DDC_TEST_PAUSE_WRITE_MS
# (apps/cli/safe_output.h): the tool pauses with its temporary partly (ddenc) or completely (dddec,
# ddgen, ddmeshinfo: before the move into place) written; the test waits for that temporary,
# then signals. (ddtools_test.sh also signals at random moments.)
# Usage: no_data_loss_test.sh BIN_DIR WORK_DIR  (BIN_DIR holds ddgen, ddenc, dddec, ddmeshinfo, ddmesh)
set -euo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
ddgen="$bin/ddgen"; ddenc="$bin/ddenc"; dddec="$bin/dddec"; ddmeshinfo="$bin/ddmeshinfo"
ddmesh="$bin/ddmesh"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"
# A fingerprint of a file or a folder (names and contents).
fingerprint() {
  if [ -d "$1" ]; then (cd "$1" && find . -type f | LC_ALL=C sort | xargs -r md5sum | md5sum)
  else md5sum < "$1"; fi
}
entries() { find "$1" -mindepth 1 -maxdepth 1 | wc -l; }

"$ddgen" "$work/orig" --kind tube --frames 30 --resolution 12 --seed 3 > /dev/null
"$ddenc" "$work/orig" -o "$work/a.ddm" -q
"$ddenc" "$work/orig" -o "$work/b.ddm" -q --preset high
[ "$(fingerprint "$work/a.ddm")" != "$(fingerprint "$work/b.ddm")" ] || fail "two presets gave one stream"

# --- --force, for every tool that writes. Refused: exit 4 (ddmesh: 1), output unchanged;
# forced: replaced whole (no stale file of the old folder survives).
"$dddec" "$work/a.ddm" -o "$work/old-dec" -q
echo stale > "$work/old-dec/stale.txt"
old_dec="$(fingerprint "$work/old-dec")"
# check_force WHAT OUTPUT CODE PATTERN REFUSED_COMMAND... : runs the command, which must be
# refused; then again with --force, which must replace OUTPUT.
check_force() {
  local what="$1" out="$2" code="$3" pattern="$4"; shift 4
  local before; before="$(fingerprint "$out")"
  expect "$code" "$pattern" "$@"
  [ "$(fingerprint "$out")" = "$before" ] || fail "$what: a refused write changed $out"
  "$@" --force > /dev/null 2>&1 || fail "$what: --force failed"
  [ "$(fingerprint "$out")" != "$before" ] || fail "$what: --force did not replace $out"
  [ ! -e "$out/stale.txt" ] || fail "$what: --force kept a file of the old folder"
  no_temporaries "$(dirname "$out")"
}
cp "$work/a.ddm" "$work/f.ddm"
check_force ddenc "$work/f.ddm" 4 "output $work/f.ddm exists (use --force" "$ddenc" "$work/orig" -o "$work/f.ddm" -q --preset high
cp -r "$work/old-dec" "$work/f-dec"
check_force dddec "$work/f-dec" 4 "output folder $work/f-dec is not empty (use --force" "$dddec" "$work/a.ddm" -o "$work/f-dec" -q
cp -r "$work/old-dec" "$work/f-gen"
check_force ddgen "$work/f-gen" 4 "output folder $work/f-gen is not empty (use --force" "$ddgen" "$work/f-gen" --frames 3
cp -r "$work/old-dec" "$work/f-info"
check_force ddmeshinfo "$work/f-info" 4 "is not empty (use --force" "$ddmeshinfo" "$work/orig" --write "$work/f-info"
cp "$work/orig/$(ls "$work/orig" | head -1)" "$work/f-mesh-in.obj"
cp "$work/f-mesh-in.obj" "$work/f-mesh.obj"
check_force "ddmesh (file)" "$work/f-mesh.obj" 1 "exists" "$ddmesh" smooth "$work/f-mesh-in.obj" -o "$work/f-mesh.obj"
cp -r "$work/old-dec" "$work/f-mesh"
check_force "ddmesh (folder)" "$work/f-mesh" 1 "not empty" "$ddmesh" smooth "$work/orig" -o "$work/f-mesh" --format obj
# An existing empty folder is not data: it is filled without --force.
mkdir "$work/empty-dec"; "$dddec" "$work/a.ddm" -o "$work/empty-dec" -q
[ "$(entries "$work/empty-dec")" = 30 ] || fail "dddec into an empty folder"
# A device, FIFO or socket is never replaced by a file (think of root and /dev/null).
mkfifo "$work/fifo"
expect 4 "$work/fifo exists and is not a regular file" "$ddenc" "$work/orig" -o "$work/fifo" --force -q
[ -p "$work/fifo" ] || fail "ddenc replaced a FIFO"

# --- A read-only output folder: exit 4 naming the folder, nothing written into it. Root
# ignores permission bits, so as root the tools run without CAP_DAC_OVERRIDE (setpriv).
mkdir "$work/ro"; chmod 555 "$work/ro"
unprivileged=()
if [ "$(id -u)" = 0 ]; then
  unprivileged=(setpriv --bounding-set=-dac_override,-dac_read_search --)
fi
if ! command -v "${unprivileged[0]:-true}" > /dev/null || "${unprivileged[@]}" touch "$work/ro/probe" 2>/dev/null; then
  rm -f "$work/ro/probe"
  echo "SKIP: read-only folder checks (cannot drop the permission override here)"
else
  u=("${unprivileged[@]}")
  expect 4 "cannot write into $work/ro: Permission denied" "${u[@]}" "$ddenc" "$work/orig" -o "$work/ro/a.ddm"
  expect 4 "cannot write into $work/ro: Permission denied" "${u[@]}" "$dddec" "$work/a.ddm" -o "$work/ro/dec"
  expect 4 "cannot write into $work/ro: Permission denied" "${u[@]}" "$dddec" "$work/a.ddm" -o "$work/ro/sub/dec"
  expect 4 "cannot write into $work/ro: Permission denied" "${u[@]}" "$ddgen" "$work/ro/gen"
  expect 4 "cannot write into $work/ro: Permission denied" "${u[@]}" "$ddmeshinfo" "$work/orig" --write "$work/ro/copy"
  [ "$(entries "$work/ro")" = 0 ] || fail "a write into a read-only folder left $(ls -A "$work/ro")"
  # A read-only existing output inside a writable folder is replaced with --force (the folder
  # entry is what changes), as cp/mv do; without --force it is refused as any existing output.
fi
chmod 755 "$work/ro"

# --- Injected write failure: RLIMIT_FSIZE of 1 KiB. The tools are started with SIGXFSZ at
# its default action (which kills the process, as under a user's `ulimit -f`): they must ignore
# it themselves, so that write(2) fails with EFBIG once a file reaches 1 KiB. Exit 4 naming the
# output; nothing new (no temporary either), old intact.
limited() { ( ulimit -f 1; exec env --default-signal=XFSZ "$@" ); }
expect 4 "cannot write $work/w.ddm: File too large" limited "$ddenc" "$work/orig" -o "$work/w.ddm" -q
[ ! -e "$work/w.ddm" ] || fail "a failed ddenc left $work/w.ddm"
cp "$work/a.ddm" "$work/w-old.ddm"
expect 4 "File too large" limited "$ddenc" "$work/orig" -o "$work/w-old.ddm" -q --force --preset high
[ "$(fingerprint "$work/w-old.ddm")" = "$(fingerprint "$work/a.ddm")" ] || fail "a failed ddenc --force changed the old output"
expect 4 "File too large" limited "$dddec" "$work/a.ddm" -o "$work/w-dec" -q
[ ! -e "$work/w-dec" ] || fail "a failed dddec left $work/w-dec"
expect 4 "File too large" limited "$dddec" "$work/a.ddm" -o "$work/new/sub/w-dec" -q
[ ! -e "$work/new" ] || fail "a failed dddec left the parents it created"
expect 4 "File too large" limited "$dddec" "$work/b.ddm" -o "$work/old-dec" -q --force
[ "$(fingerprint "$work/old-dec")" = "$old_dec" ] || fail "a failed dddec --force changed the old output"
expect 4 "File too large" limited "$ddgen" "$work/w-gen" --frames 3
[ ! -e "$work/w-gen" ] || fail "a failed ddgen left $work/w-gen"
expect 4 "File too large" limited "$ddmeshinfo" "$work/orig" --write "$work/w-info"
[ ! -e "$work/w-info" ] || fail "a failed ddmeshinfo left $work/w-info"
# ddmesh (exit 1 on any error) writes through ddc::WriteMeshFile / WriteAnimationFolder.
expect 1 "File too large" limited "$ddmesh" smooth "$work/f-mesh-in.obj" -o "$work/w-mesh.obj"
expect 1 "File too large" limited "$ddmesh" smooth "$work/orig" -o "$work/w-mesh" --format obj
[ ! -e "$work/w-mesh.obj" ] && [ ! -e "$work/w-mesh" ] || fail "a failed ddmesh left its output"
[ -z "$(find "$work" -maxdepth 1 -name '*.tmp-*')" ] || fail "a failed write left $(find "$work" -maxdepth 1 -name '*.tmp-*')"
no_temporaries "$work"

# --- Signals mid-write. wait_for PATTERN: waits (up to 60 s) until a path matching the glob
# exists (for a file: with some bytes in it).
wait_for() {
  local i
  for ((i = 0; i < 1200; ++i)); do
    for p in $1; do
      if [ -d "$p" ] || [ -s "$p" ]; then return 0; fi
    done
    sleep 0.05
  done
  fail "no $1 appeared"
}
signal_number() { kill -l "$1"; }
# run_paused COMMAND...: starts the command in the background with the write pause on and
# SIGINT at its default (a script's background jobs ignore it); sets pid.
run_paused() {
  DDC_TEST_PAUSE_WRITE_MS=30000 env --default-signal=INT "$@" > /dev/null 2>&1 &
  pid=$!
}
# finish SIGNAL: sends it to $pid, checks that the process died by it.
finish() {
  local status=0
  kill -s "$1" "$pid"
  wait "$pid" 2>/dev/null || status=$?
  [ "$status" -eq $((128 + $(signal_number "$1"))) ] || fail "killed by $1: exit status $status"
}
for sig in TERM INT HUP; do
  # ddenc, a new output: none after the signal.
  run_paused "$ddenc" "$work/orig" -o "$work/s.ddm" -q
  wait_for "$work/.s.ddm.tmp-*"
  partial="$(stat -c %s "$work"/.s.ddm.tmp-*)"
  [ "$partial" -lt "$(stat -c %s "$work/a.ddm")" ] || fail "ddenc was not paused mid-write ($partial bytes)"
  finish "$sig"
  [ ! -e "$work/s.ddm" ] || fail "ddenc killed by $sig left $work/s.ddm"
  # ddenc --force over an old output: the old one stays.
  cp "$work/a.ddm" "$work/s-old.ddm"
  run_paused "$ddenc" "$work/orig" -o "$work/s-old.ddm" -q --force --preset high
  wait_for "$work/.s-old.ddm.tmp-*"; finish "$sig"
  [ "$(fingerprint "$work/s-old.ddm")" = "$(fingerprint "$work/a.ddm")" ] || fail "ddenc killed by $sig changed the old output"
  # dddec, a new folder and over an old one.
  run_paused "$dddec" "$work/a.ddm" -o "$work/s-dec" -q
  wait_for "$work/.s-dec.tmp-$pid/s-dec"; finish "$sig"
  [ ! -e "$work/s-dec" ] || fail "dddec killed by $sig left $work/s-dec"
  run_paused "$dddec" "$work/b.ddm" -o "$work/old-dec" -q --force
  wait_for "$work/.old-dec.tmp-$pid/old-dec"; finish "$sig"
  [ "$(fingerprint "$work/old-dec")" = "$old_dec" ] || fail "dddec killed by $sig changed the old output"
  # ddgen and ddmeshinfo share dddec's folder writer.
  run_paused "$ddgen" "$work/s-gen" --frames 3
  wait_for "$work/.s-gen.tmp-$pid/s-gen"; finish "$sig"
  [ ! -e "$work/s-gen" ] || fail "ddgen killed by $sig left $work/s-gen"
  run_paused "$ddmeshinfo" "$work/orig" --write "$work/s-info"
  wait_for "$work/.s-info.tmp-$pid/s-info"; finish "$sig"
  [ ! -e "$work/s-info" ] || fail "ddmeshinfo killed by $sig left $work/s-info"
  no_temporaries "$work"
done
# SIGKILL cannot be caught: the temporary stays, but the output path never holds a partial
# file or folder; the old output is intact.
cp "$work/a.ddm" "$work/k.ddm"
run_paused "$ddenc" "$work/orig" -o "$work/k.ddm" -q --force --preset high
wait_for "$work/.k.ddm.tmp-*"; finish KILL
[ "$(fingerprint "$work/k.ddm")" = "$(fingerprint "$work/a.ddm")" ] || fail "SIGKILLed ddenc changed the old output"
run_paused "$ddenc" "$work/orig" -o "$work/k-new.ddm" -q
wait_for "$work/.k-new.ddm.tmp-*"; finish KILL
[ ! -e "$work/k-new.ddm" ] || fail "SIGKILLed ddenc left a partial $work/k-new.ddm"
run_paused "$dddec" "$work/b.ddm" -o "$work/old-dec" -q --force
wait_for "$work/.old-dec.tmp-$pid/old-dec"; finish KILL
[ "$(fingerprint "$work/old-dec")" = "$old_dec" ] || fail "SIGKILLed dddec changed the old output"
find "$work" -maxdepth 1 -name '.*.tmp-*' -exec rm -rf {} +  # what SIGKILL leaves: hidden temporaries

# --- Determinism of the tools: identical bytes across runs and thread counts.
"$ddenc" "$work/orig" -o "$work/t1.ddm" -q --threads 1
"$ddenc" "$work/orig" -o "$work/t2.ddm" -q --threads 2
cmp -s "$work/a.ddm" "$work/t1.ddm" || fail "ddenc --threads 1 differs from the first run"
cmp -s "$work/t1.ddm" "$work/t2.ddm" || fail "ddenc --threads 1 and 2 differ"
"$dddec" "$work/a.ddm" -o "$work/d1" -q --threads 1
"$dddec" "$work/a.ddm" -o "$work/d2" -q --threads 2
diff -r "$work/d1" "$work/d2" > /dev/null || fail "dddec --threads 1 and 2 differ"
diff -r "$work/d1" "$work/empty-dec" > /dev/null || fail "two dddec runs differ"
echo "no data loss: OK"
