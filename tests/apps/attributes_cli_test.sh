#!/usr/bin/env bash
# Attributes through the tools (issue 19): a folder of OBJ frames with quads, a pentagon,
# texture coordinates with a seam, groups, materials and a material library goes through
# ddenc and dddec and comes back with the same vt, g, usemtl, mtllib and face lines (exact with
# --keep-order all --uv-bits 0); with the defaults the same polygons, as rotations; as PLY the
# polygons; ddinfo --verify lists what the stream holds.
# Usage: attributes_cli_test.sh BIN_DIR WORK_DIR
set -euo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work/in"
ddenc="$bin/ddenc"; dddec="$bin/dddec"; ddinfo="$bin/ddinfo"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

# A 6 x 6 grid of quads waving over 6 frames; row 0's first two cells are one hexagon
# (corners in order), the last cell a pentagon with a midpoint; the left half "skin", the
# right half "cloth"; rows in groups "top" / "bottom"; the last column's corners use their own
# texture coordinates (a seam). vt lines are written in order of first use, as the writer does.
for f in 0 1 2 3 4 5; do
  awk -v f="$f" 'BEGIN {
    n = 7
    for (j = 0; j < n; j++) for (i = 0; i < n; i++)
      printf "v %g %g %g\n", i, j, 0.1 * sin(0.9 * i + 0.5 * f) * (j + 1)
    printf "v %g %g %g\n", 6, -0.5, 0.2 * f      # midpoint under the last cell of row 0
    print "mtllib grid.mtl"
    t = 0
    for (j = 0; j < n - 1; j++) {
      printf "g %s\nusemtl %s\n", (j < 3 ? "top" : "bottom"), "skin"
      for (i = 0; i < n - 1; i++) {
        if (i == 3) print "usemtl cloth"
        if (j == 0 && i == 1) continue          # inside the hexagon
        a = j * n + i + 1; b = a + 1; c = a + n + 1; d = a + n
        if (j == 0 && i == 0) { m = 6; split(a " " b " " (b + 1) " " (c + 1) " " c " " d, cs, " ") }
        else if (j == 0 && i == n - 2) { m = 5; split(a " " n * n + 1 " " b " " c " " d, cs, " ") }
        else { m = 4; split(a " " b " " c " " d, cs, " ") }
        line = "f"
        for (k = 1; k <= m; k++) {
          v = cs[k]; key = (i == n - 2 ? "s" v : v)
          if (!(key in vt)) { vt[key] = ++nvt; u = ((v - 1) % n) / (n - 1); w = int((v - 1) / n) / (n - 1)
                              if (i == n - 2) u += 0.5; printf "vt %g %g\n", u, w }
          line = line " " v "/" vt[key]
        }
        print line
      }
    }
  }' > "$work/in/$(printf %04d "$f").obj"
done
# Faces as a user sees them, one per line: group, material, then each corner's vertex index
# and (with "uv") texture coordinate, from the smallest vertex on; in file order, or sorted.
faces() {
  awk -v with_uv="${2:-}" '$1 == "vt" { vt[++nvt] = $2 "," $3 } $1 == "g" { g = $2 }
       $1 == "usemtl" { m = $2 } $1 == "f" {
         n = NF - 1; best = 1
         for (k = 1; k <= n; k++) {
           split($(k + 1), p, "/"); v[k] = p[1] + 0; t[k] = vt[p[2] + 0]
           if (v[k] < v[best]) best = k
         }
         s = g " " m
         for (k = 0; k < n; k++) {
           i = (best - 1 + k) % n + 1; s = s " " v[i]; if (with_uv == "uv") s = s ":" t[i]
         }
         print s }' "$1"
}

[ "$(faces "$work/in/0000.obj" | wc -l)" = 35 ] || fail "the input has not 35 faces"
"$ddenc" "$work/in" -o "$work/all.ddm" -q --keep-order all --uv-bits 0
"$dddec" "$work/all.ddm" -o "$work/all" -q
for f in "$work"/in/*.obj; do
  name="$(basename "$f")"
  diff <(faces "$f" uv) <(faces "$work/all/$name" uv) > "$work/diff.txt" ||
    fail "$name: faces, labels or texture coordinates differ after --keep-order all --uv-bits 0: $(head -20 "$work/diff.txt")"
done
grep -q '^mtllib grid.mtl$' "$work/all/0003.obj" || fail "mtllib lost"

# Defaults (faces in the coder's order, 12-bit texture coordinates): the same polygons, each a
# rotation of an input polygon, with the same groups and materials.
"$ddenc" "$work/in" -o "$work/default.ddm" -q
"$dddec" "$work/default.ddm" -o "$work/default" -q
diff <(faces "$work/in/0000.obj" | LC_ALL=C sort) <(faces "$work/default/0000.obj" | LC_ALL=C sort) \
  > "$work/diff.txt" || fail "default stream: the polygons or their labels changed: $(head -20 "$work/diff.txt")"
grep -q '^mtllib grid.mtl$' "$work/default/0003.obj" || fail "mtllib lost"
[ "$(grep -c '^vt ' "$work/default/0000.obj")" = "$(grep -c '^vt ' "$work/in/0000.obj")" ] ||
  fail "the number of texture coordinates changed"

# ddinfo lists the attributes; PLY output keeps the polygons (35 faces).
"$ddinfo" "$work/default.ddm" --verify > "$work/info.txt"
grep -q "attributes: 35 polygons, [0-9]* texture coordinates, 2 groups, 2 materials, material library grid.mtl" \
  "$work/info.txt" || fail "ddinfo --verify: $(grep attributes "$work/info.txt")"
"$dddec" "$work/default.ddm" -o "$work/ply" --format ply-ascii -q
grep -q '^element face 35$' "$work/ply/0000.ply" || fail "PLY output lost the polygons"
echo "attributes_cli: ok"
