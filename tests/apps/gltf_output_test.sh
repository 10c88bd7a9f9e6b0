#!/usr/bin/env bash
# dddec -o x.glb: ddgen -> ddenc -> dddec writes a binary glTF that the Khronos glTF-Validator
# (npm package gltf-validator, installed into VALIDATOR_DIR when missing) finds without
# errors (its warnings are printed); refused outputs (existing file without --force, missing
# folder, too many frames) write nothing. Exits 77 (skipped) after the other checks when the
# validator cannot be installed (no npm, no network).
# Usage: gltf_output_test.sh BIN_DIR VALIDATOR_DIR WORK_DIR   (BIN_DIR: ddgen, ddenc, dddec)
set -euo pipefail
bin="$1"; validator_dir="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
ddgen="$bin/ddgen"; ddenc="$bin/ddenc"; dddec="$bin/dddec"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$here/cli_test_lib.sh"

"$ddgen" "$work/orig" --kind cloth --frames 20 --resolution 12 --seed 5 > /dev/null
"$ddenc" "$work/orig" -o "$work/a.ddm" -q
"$dddec" "$work/a.ddm" -o "$work/a.glb" -q
"$dddec" "$work/a.ddm" -o "$work/b.bin" --format glb --fps 24 -q
"$dddec" "$work/a.ddm" -o "$work/one.GLB" --frames 3 -q
for f in a.glb b.bin one.GLB; do
  [ "$(head -c 4 "$work/$f")" = "glTF" ] || fail "$f is not a binary glTF"
done
cmp -s "$work/a.glb" "$work/b.bin" && fail "--fps 24 gave the same file as the default 30"

# Refusals: nothing written, the old file untouched.
cp "$work/a.glb" "$work/a.orig"
expect 4 "a.glb exists" "$dddec" "$work/a.ddm" -o "$work/a.glb" --fps 24
cmp -s "$work/a.glb" "$work/a.orig" || fail "a refused dddec changed a.glb"
"$dddec" "$work/a.ddm" -o "$work/a.glb" --fps 24 --force -q
cmp -s "$work/a.glb" "$work/b.bin" || fail "--force did not replace a.glb"
expect 4 "no-such-folder" "$dddec" "$work/a.ddm" -o "$work/no-such-folder/x.glb"
[ ! -e "$work/no-such-folder" ] || fail "a failed dddec created no-such-folder"
expect 1 "names a glTF file" "$dddec" "$work/a.ddm" -o "$work/c.glb" --format obj
expect 1 "fps" "$dddec" "$work/a.ddm" -o "$work/c.glb" --fps 0
expect 1 "fps" "$dddec" "$work/a.ddm" -o "$work/c.glb" --fps -3
"$ddgen" "$work/long" --kind tube --frames 2049 --resolution 4 > /dev/null
"$ddenc" "$work/long" -o "$work/long.ddm" -q
expect 1 "at most 2048 frames" "$dddec" "$work/long.ddm" -o "$work/long.glb"
"$dddec" "$work/long.ddm" -o "$work/long.glb" --frames 1:2049 -q
[ ! -e "$work/c.glb" ] || fail "a refused dddec wrote c.glb"
no_temporaries "$work"

# The Khronos validator: installed once into the build folder (never into the sources).
if [ ! -d "$validator_dir/node_modules/gltf-validator" ]; then
  if ! command -v npm > /dev/null || ! command -v node > /dev/null; then
    echo "SKIP: npm or node not found: glTF-Validator not run"; exit 77
  fi
  mkdir -p "$validator_dir"
  if ! timeout 300 npm install --prefix "$validator_dir" --no-save --no-package-lock \
      --no-audit --no-fund gltf-validator > "$work/npm.log" 2>&1; then
    cat "$work/npm.log"
    echo "SKIP: npm install gltf-validator failed (network?): glTF-Validator not run"; exit 77
  fi
fi
for f in a.glb one.GLB long.glb; do
  NODE_PATH="$validator_dir/node_modules" node "$here/validate_gltf.js" "$work/$f" ||
    fail "glTF-Validator found errors in $f"
done
echo "PASS"
