#!/usr/bin/env bash
# glTF input through ddenc: the shared Flamingo.glb (Draco + morph targets) and Fox.glb (skin,
# welded soup) encode and decode; bad glTF files (no animation, unknown --animation, missing
# buffer, truncated .glb) exit 2 naming the file and the element, and write nothing.
# Usage: gltf_input_test.sh BIN_DIR WORK_DIR SHARED_GLTF_DIR
# (the shared part is skipped, with a note, when SHARED_GLTF_DIR is absent).
set -euo pipefail
bin="$1"; work="$2"; shared="$3"
rm -rf "$work"; mkdir -p "$work"
ddenc="$bin/ddenc"; dddec="$bin/dddec"; ddinfo="$bin/ddinfo"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

# One triangle, one morph target, with or without an animation; the buffer as a data URI.
# Floats: positions (0,0,0) (1,0,0) (0,1,0), target (0,0,1) x 3, key times 0 1 (80 bytes).
z='\0\0\0\0'; o='\0\0\200\77'
buffer="$(printf "$z$z$z$o$z$z$z$o$z$z$z$o$z$z$o$z$z$o$z$o" | base64 -w0)"
gltf() {  # gltf ANIMATIONS_JSON [URI]
  local uri="${2:-data:application/octet-stream;base64,$buffer}"
  cat <<JSON
{"asset":{"version":"2.0"},"buffers":[{"byteLength":80,"uri":"$uri"}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36},
                {"buffer":0,"byteOffset":72,"byteLength":8}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
              {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},
              {"bufferView":2,"componentType":5126,"count":2,"type":"SCALAR","min":[0],"max":[1]},
              {"bufferView":2,"componentType":5126,"count":2,"type":"SCALAR"}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0},"targets":[{"POSITION":1}]}]}],
 "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0$1}
JSON
}
animation=',"animations":[{"name":"rise","samplers":[{"input":2,"output":3}],"channels":[{"sampler":0,"target":{"node":0,"path":"weights"}}]}]'
gltf "$animation" > "$work/ok.gltf"
"$ddenc" "$work/ok.gltf" -o "$work/ok.ddm" -q --fps 10
"$ddinfo" "$work/ok.ddm" | output_has "frames 11" || fail "ok.gltf at --fps 10: not 11 frames"
# The sample times travel: stored, shown by ddinfo, written back as the .glb's key times.
"$ddinfo" "$work/ok.ddm" | output_has "frame times: 0 s ... 1 s, 10 fps" ||
  fail "ok.ddm: ddinfo does not show the times 0 ... 1 s at 10 fps"
"$dddec" "$work/ok.ddm" -o "$work/ok-out.glb" -q
"$ddenc" "$work/ok-out.glb" -o "$work/ok-again.ddm" -q
"$ddinfo" "$work/ok-again.ddm" | output_has "frame times: 0 s ... 1 s, 10 fps" ||
  fail "ok.ddm -> .glb -> ddenc: the times 0 ... 1 s at 10 fps did not come back"
# A folder has no times; --fps gives them.
"$dddec" "$work/ok.ddm" -o "$work/frames" -q
"$ddenc" "$work/frames" -o "$work/frames.ddm" -q
"$ddinfo" "$work/frames.ddm" | output_has "frame times: none stored" ||
  fail "a folder's stream claims frame times"
"$ddenc" "$work/frames" -o "$work/frames24.ddm" -q --fps 24
"$ddinfo" "$work/frames24.ddm" | output_has "frame times: 0 s ... 0.416667 s, 24 fps" ||
  fail "a folder at --fps 24: ddinfo does not show 24 fps"

gltf "" > "$work/none.gltf"
expect 2 "none.gltf.*no animation" "$ddenc" "$work/none.gltf" -o "$work/none.ddm"
expect 2 "animation 'walk'" "$ddenc" "$work/ok.gltf" --animation walk -o "$work/walk.ddm"
gltf "$animation" "absent.bin" > "$work/buffer.gltf"
expect 2 "buffer.gltf.*absent.bin" "$ddenc" "$work/buffer.gltf" -o "$work/buffer.ddm"
expect 1 "only for a glTF input" "$ddenc" "$work" --animation 0 -o "$work/folder.ddm"
expect 1 "must be positive" "$ddenc" "$work" --fps 0 -o "$work/folder.ddm"
expect 1 "ok.gltf is read as a glTF animation" "$ddenc" "$work/ok.gltf" --mesh x.obj \
  -o "$work/folder.ddm"
for name in none walk buffer folder; do
  [ ! -e "$work/$name.ddm" ] || fail "a failed ddenc wrote $name.ddm"
done

if [ ! -d "$shared" ]; then
  echo "SKIP: $shared is absent (shared Flamingo.glb / Fox.glb part not run)"
  exit 0
fi
"$ddenc" "$shared/Flamingo.glb" -o "$work/flamingo.ddm" -q
"$dddec" "$work/flamingo.ddm" -o "$work/flamingo" -q
[ "$(find "$work/flamingo" -name '*.obj' | wc -l)" -gt 1 ] || fail "Flamingo decoded to no frames"
"$ddenc" "$shared/Fox.glb" -o "$work/fox.ddm" -q --fps 10
"$ddinfo" "$work/fox.ddm" | output_has "frames" || fail "ddinfo fox.ddm"
head -c 100000 "$shared/Fox.glb" > "$work/truncated.glb"
expect 2 "truncated.glb.*truncated" "$ddenc" "$work/truncated.glb" -o "$work/truncated.ddm"
[ ! -e "$work/truncated.ddm" ] || fail "a failed ddenc wrote truncated.ddm"
echo "gltf input: ok"
