#!/usr/bin/env bash
# Busy vertices (issue 16): meshes whose vertices are in very many faces. 10^6 copies of one
# triangle are encoded and decoded exactly (they never finished while Draco's corner table was
# quadratic in the faces around a point); a polygon of 10^5 corners, fan-triangulated, gives one
# vertex 99999 neighbours, which the decoder's Laplacian solve cannot take (O(k^3)): ddenc
# refuses it at once, exit 2, naming the vertex. Not timed: the ctest TIMEOUT is the guard.
# Usage: busy_mesh_test.sh BIN_DIR WORK_DIR  (BIN_DIR holds ddenc, dddec)
set -euo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
ddenc="$bin/ddenc"; dddec="$bin/dddec"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

# --- 10^6 copies of 'f 1 2 3' in both frames: exit 0, and the decoded faces are the input's.
mkdir "$work/dup"
for f in 0 1; do
  awk -v f="$f" 'BEGIN { printf "v 0 0 %s\nv 1 0 0\nv 0 1 %s\n", f, f
    for (i = 0; i < 1000000; ++i) print "f 1 2 3" }' > "$work/dup/f$f.obj"
done
"$ddenc" "$work/dup" -o "$work/dup.ddm" -q || fail "ddenc on 10^6 duplicate faces exited $?"
"$dddec" "$work/dup.ddm" -o "$work/dup-dec" -q || fail "dddec of 10^6 duplicate faces exited $?"
faces() { grep '^f ' "$1" | sed 's|/[^ ]*||g'; }  # face lines without texture/normal refs
[ "$(faces "$work/dup/f0.obj" | md5sum)" = "$(faces "$work/dup-dec/f0.obj" | md5sum)" ] \
  || fail "decoded faces of the 10^6 duplicates differ from the input's"

# --- One polygon of 10^5 corners: refused before any work, exit 2, naming the vertex.
mkdir "$work/poly"
for f in 0 1; do
  awk -v n=100000 -v f="$f" 'BEGIN {
    for (i = 0; i < n; ++i) { a = 6.283185307179586 * i / n; printf "v %.7f %.7f %.7f\n", cos(a), sin(a), 0.1 * f * cos(3 * a) }
    printf "f"; for (i = 1; i <= n; ++i) printf " %d", i; printf "\n" }' > "$work/poly/f$f.obj"
done
expect 2 "INVALID_ARGUMENT: vertex 0 (0-based) has 99999 neighbours, more than the 4096" \
  "$ddenc" "$work/poly" -o "$work/poly.ddm"
[ ! -e "$work/poly.ddm" ] || fail "a refused ddenc wrote $work/poly.ddm"
no_temporaries "$work"
echo "busy_mesh_test: OK"
