#!/usr/bin/env bash
# Assimp input through ddenc (built with DDC_WITH_ASSIMP): a Collada file written here encodes
# and decodes (dddec) to the same frame and vertex counts; --fps and --input-format choose the
# sampling and the reader; garbage named x.fbx and a Collada file without animation exit 2
# naming the file and write nothing; an unknown --input-format is a usage error (exit 1).
# Usage: assimp_input_test.sh BIN_DIR WORK_DIR SHARED_GLTF_DIR
# (the Fox.glb comparison is skipped, with a note, when SHARED_GLTF_DIR is absent).
set -euo pipefail
bin="$1"; work="$2"; shared="$3"
rm -rf "$work"; mkdir -p "$work"
ddenc="$bin/ddenc"; dddec="$bin/dddec"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

dae() {  # dae WITH_ANIMATION(0|1): a quad (4 vertices, 2 triangles) on node "Lift", whose
         # matrix animation raises it by 2 in z between 0 and 1 s (3 keys: 0, 0.5, 1 s)
  cat <<XML
<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="quad" name="quad"><mesh>
      <source id="quad-positions">
        <float_array id="quad-positions-array" count="12">0 0 0 1 0 0 0 1 0 1 1 0</float_array>
        <technique_common><accessor source="#quad-positions-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="quad-vertices"><input semantic="POSITION" source="#quad-positions"/></vertices>
      <triangles count="2"><input semantic="VERTEX" source="#quad-vertices" offset="0"/>
        <p>0 1 2 2 1 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
XML
  if [ "$1" = 1 ]; then cat <<XML
  <library_animations>
    <animation id="lift">
      <source id="lift-input"><float_array id="lift-input-array" count="3">0 0.5 1</float_array>
        <technique_common><accessor source="#lift-input-array" count="3" stride="1">
          <param name="TIME" type="float"/></accessor></technique_common></source>
      <source id="lift-output"><float_array id="lift-output-array" count="48">
        1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1
        1 0 0 0 0 1 0 0 0 0 1 1 0 0 0 1
        1 0 0 0 0 1 0 0 0 0 1 2 0 0 0 1</float_array>
        <technique_common><accessor source="#lift-output-array" count="3" stride="16">
          <param name="TRANSFORM" type="float4x4"/></accessor></technique_common></source>
      <source id="lift-interpolation"><Name_array id="lift-interpolation-array" count="3">LINEAR LINEAR LINEAR</Name_array>
        <technique_common><accessor source="#lift-interpolation-array" count="3" stride="1">
          <param name="INTERPOLATION" type="name"/></accessor></technique_common></source>
      <sampler id="lift-sampler">
        <input semantic="INPUT" source="#lift-input"/>
        <input semantic="OUTPUT" source="#lift-output"/>
        <input semantic="INTERPOLATION" source="#lift-interpolation"/>
      </sampler>
      <channel source="#lift-sampler" target="Lift/transform"/>
    </animation>
  </library_animations>
XML
  fi
  cat <<XML
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="Lift" name="Lift"><matrix sid="transform">1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
        <instance_geometry url="#quad"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
XML
}

# decoded_counts STREAM DIR: "FRAMES VERTICES" of the stream decoded to OBJ files in DIR.
decoded_counts() {
  "$dddec" "$1" -o "$2" -q
  local frames first
  frames="$(find "$2" -name '*.obj' | wc -l)"
  first="$(find "$2" -name '*.obj' | sort | head -1)"
  echo "$frames $(grep -c '^v ' "$first")"
}

help="$("$ddenc" --help)"
grep -q -- "--input-format" <<<"$help" || fail "ddenc --help does not document --input-format"
grep -q "\.fbx, \.dae" <<<"$help" || fail "ddenc --help does not name the Assimp formats"

dae 1 > "$work/lift.dae"
"$ddenc" "$work/lift.dae" -o "$work/lift.ddm" -q
counts="$(decoded_counts "$work/lift.ddm" "$work/lift")"
[ "$counts" = "3 4" ] || fail "lift.dae (keys 0, 0.5, 1 s; a welded quad) decoded to '$counts', not '3 4'"
"$ddenc" "$work/lift.dae" -o "$work/lift10.ddm" -q --fps 10 --animation 0
counts="$(decoded_counts "$work/lift10.ddm" "$work/lift10")"
[ "$counts" = "11 4" ] || fail "lift.dae at --fps 10 decoded to '$counts', not '11 4'"
# The quad's corner (1, 1, 0) ends 2 higher (z), to the codec's precision.
last="$(find "$work/lift10" -name '*.obj' | sort -V | tail -1)"
awk '$1 == "v" && ($2 - 1)^2 + ($3 - 1)^2 + ($4 - 2)^2 < 1e-6 { found = 1 } END { exit !found }' \
  "$last" || fail "lift.dae's last frame is not raised by 2: $(grep '^v ' "$last" | tr '\n' ' ')"

# --input-format: the reader whatever the extension says.
cp "$work/lift.dae" "$work/lift.scene"
"$ddenc" "$work/lift.scene" --input-format assimp -o "$work/scene.ddm" -q
[ -s "$work/scene.ddm" ] || fail "--input-format assimp wrote no stream"
expect 2 "lift.dae" "$ddenc" "$work/lift.dae" --input-format gltf -o "$work/as_gltf.ddm"
expect 1 "accepted: folder, gltf, pc2, mdd, assimp" \
  "$ddenc" "$work/lift.dae" --input-format maya -o "$work/maya.ddm"
expect 1 "only for a glTF input" "$ddenc" "$work/lift" --animation 0 -o "$work/folder.ddm"
expect 1 "lift.dae is read as a scene through Assimp" "$ddenc" "$work/lift.dae" --mesh x.obj \
  -o "$work/folder.ddm"

# Bad input: exit 2, the file named, no output.
printf '\001\002garbage, not a scene\377\376' > "$work/x.fbx"
expect 2 "x.fbx: Assimp cannot read it" "$ddenc" "$work/x.fbx" -o "$work/x.ddm"
dae 0 > "$work/still.dae"
expect 2 "still.dae: no animation" "$ddenc" "$work/still.dae" -o "$work/still.ddm"
expect 2 "lift.dae: no animation named or numbered 'walk'" \
  "$ddenc" "$work/lift.dae" --animation walk -o "$work/walk.ddm"
for name in as_gltf maya folder x still walk; do
  [ ! -e "$work/$name.ddm" ] || fail "a failed ddenc wrote $name.ddm"
done
no_temporaries "$work"

if [ ! -f "$shared/Fox.glb" ]; then
  echo "SKIP: $shared/Fox.glb is absent (glTF read through Assimp not compared)"
  exit 0
fi
"$ddenc" "$shared/Fox.glb" -o "$work/fox_gltf.ddm" -q --fps 5
"$ddenc" "$shared/Fox.glb" --input-format assimp -o "$work/fox_assimp.ddm" -q --fps 5
gltf_counts="$(decoded_counts "$work/fox_gltf.ddm" "$work/fox_gltf")"
assimp_counts="$(decoded_counts "$work/fox_assimp.ddm" "$work/fox_assimp")"
[ "$gltf_counts" = "$assimp_counts" ] ||
  fail "Fox.glb: glTF reader '$gltf_counts', Assimp '$assimp_counts' (frames vertices)"
echo "assimp input: ok"
