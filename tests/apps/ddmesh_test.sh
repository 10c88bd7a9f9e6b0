#!/usr/bin/env bash
# ddmesh: every subcommand on procedural meshes from ddgen, with known answers where there are
# some (curvature of a sphere ~1/R, no flipped triangle for mean-value and Tutte on a disk,
# unmoved handles and t = 0/1 morphs return the input), and clean failures on bad usage.
# Usage: ddmesh_test.sh DDGEN DDMESHINFO DDMESH WORK_DIR
set -euo pipefail
ddgen="$1"; info="$2"; ddmesh="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
rms_vs() {  # rms_vs WHAT OUTPUT_TEXT -> the RMS distance printed for "vs WHAT"
  sed -n "s/^  vs $1: .*RMS distance \([^ ]*\) .*/\1/p" <<<"$2"
}
small() { awk -v x="$1" -v lim="$2" 'BEGIN { exit !(x + 0 < lim + 0) }'; }

"$ddgen" sphere --kind sphere --frames 2 --seed 3 --format obj > /dev/null
"$ddgen" cloth --kind cloth --frames 3 --resolution 12 --format ply > /dev/null
"$ddgen" tube --kind tube --frames 2 --resolution 8 --format off > /dev/null

# curvature: PLY property and CSV; the (lobed, unit-ish) sphere's mean curvature is near 1.
out="$("$ddmesh" curvature sphere/0000.obj -o h.ply --laplacian cotan-area)"
grep -q "property float mean_curvature" h.ply || fail "no curvature property in h.ply"
grep -q "vertices *642" <<<"$("$info" h.ply)" || fail "h.ply does not read back"
"$ddmesh" curvature sphere -o h.csv --frame 1 --laplacian dd --dd-frames sphere > /dev/null
[ "$(wc -l < h.csv)" = 643 ] || fail "h.csv should have a header and 642 rows"
mean="$(awk -F, 'NR > 1 { s += $2; n++ } END { print s / n }' h.csv)"
awk -v m="$mean" 'BEGIN { exit !(m > 0.5 && m < 2) }' || fail "sphere mean curvature $mean"
for kind in kirchhoff tutte cotan cotan-area sym-cotan mean-value dd dd-asym; do
  "$ddmesh" curvature sphere/0000.obj -o "h-$kind.csv" --laplacian "$kind" > /dev/null
done

# smooth: a file, and a folder (all frames, one operator) into a folder.
"$ddmesh" smooth sphere/0000.obj -o s.obj --method implicit --laplacian cotan-area --dt 1e-3 > /dev/null
"$ddmesh" smooth cloth -o smoothed --laplacian dd --format obj > /dev/null
grep -q "frames *3 " <<<"$("$info" smoothed)" || fail "smoothed folder"
"$ddmesh" smooth tube/0000.off -o t.ply --method taubin --iterations 5 --laplacian mean-value > /dev/null

# param: no flipped triangle for Tutte and mean value on the cloth (a disk).
for kind in tutte mean-value; do
  out="$("$ddmesh" param cloth/0000.ply -o "flat-$kind.obj" --laplacian "$kind" --uv "uv-$kind.csv")"
  grep -q " 0 flipped triangles" <<<"$out" || fail "param $kind: $out"
done
[ "$(head -1 uv-tutte.csv)" = "vertex,u,v" ] || fail "uv csv header"

# edit: unmoved handles return the input; a moved handle moves the mesh.
out="$("$ddmesh" edit cloth/0000.ply -o e0.obj --handles 80-82 --fixed 0-12 --soft 150)"
small "$(rms_vs input "$out")" 1e-6 || fail "edit with unmoved handles: $out"
out="$("$ddmesh" edit cloth/0000.ply -o e1.obj --handles 80-82 --translate 0,0,0.3 --fixed 0-12)"
small 1e-3 "$(rms_vs input "$out")" || fail "edit did not move: $out"
printf 'index,x,y,z\n81,0,0,1\n' > handles.csv
"$ddmesh" edit cloth/0000.ply -o e2.obj --handle-file handles.csv --fixed 0-12 --laplacian dd > /dev/null

# morph: t = 0 and 1 return the inputs; a sequence; a partial morph.
out="$("$ddmesh" morph sphere/0000.obj sphere/0001.obj -o m0.obj --t 0)"
small "$(rms_vs source "$out")" 1e-6 || fail "morph t=0: $out"
out="$("$ddmesh" morph sphere/0000.obj sphere/0001.obj -o m1.obj --t 1 --laplacian dd)"
small "$(rms_vs target "$out")" 1e-6 || fail "morph t=1: $out"
"$ddmesh" morph sphere/0000.obj sphere/0001.obj -o mseq --frames 5 --interpolation linear > /dev/null
grep -q "frames *5 " <<<"$("$info" mseq)" || fail "morph sequence"
awk -F, 'NR > 1 { print $1 "," ($1 % 2) }' h.csv | sed '1i vertex,t' > t.csv
"$ddmesh" morph sphere/0000.obj sphere/0001.obj -o mp.obj --vertex-t t.csv > /dev/null

# lsmesh: more controls, closer to the input.
a="$(rms_vs input "$("$ddmesh" lsmesh sphere/0000.obj -o ls1.obj --controls 20)")"
b="$("$ddmesh" lsmesh sphere/0000.obj -o ls2.obj --controls 200 --laplacian cotan)"
small "$(rms_vs input "$b")" "$a" || fail "lsmesh: 200 controls not closer than 20 ($a): $b"

expect_failure() {  # expect_failure PATTERN COMMAND...
  local pattern="$1"; shift
  local out status=0
  out="$("$@" 2>&1)" || status=$?
  [ "$status" -ne 0 ] || fail "'$*' succeeded"
  grep -q -- "$pattern" <<<"$out" || fail "'$*' said: $out"
}
expect_failure "unknown Laplacian kind" "$ddmesh" smooth s.obj -o x.obj --laplacian umbrella
expect_failure "not a topological disk" "$ddmesh" param sphere/0000.obj -o x.obj
expect_failure "exists" "$ddmesh" smooth sphere/0000.obj -o s.obj
expect_failure "not an index" "$ddmesh" edit cloth/0000.ply -o x.obj --handles 3,x
expect_failure "out of range" "$ddmesh" edit cloth/0000.ply -o x.obj --handles 100000
expect_failure "frame 7 out of range" "$ddmesh" curvature sphere -o x.csv --frame 7
expect_failure "cannot tell the output format" "$ddmesh" lsmesh sphere/0000.obj -o x.stl
expect_failure "triangle lists differ\|vertex counts differ" "$ddmesh" morph sphere/0000.obj cloth/0000.ply -o x.obj
expect_failure "" "$ddmesh" bogus
[ ! -e x.obj ] || fail "a failed run left x.obj"
"$ddmesh" smooth sphere/0000.obj -o s.obj --force > /dev/null
grep -q "Examples" <<<"$("$ddmesh" --help)" || fail "--help has no examples"
grep -q "translate" <<<"$("$ddmesh" edit --help)" || fail "edit --help"
echo "ddmesh: OK"
