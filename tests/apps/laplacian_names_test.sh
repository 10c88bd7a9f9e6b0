#!/usr/bin/env bash
# One vocabulary for operators (ddcodec/laplacian_kind.h): ddenc --laplacian and ddmesh
# --laplacian read the same names. Every name is accepted by at least one of the two; a name a
# tool cannot use is refused as such (not as unknown), listing exactly the names that tool
# accepts, which its --help also lists; an unknown name is unknown to both.
# Usage: laplacian_names_test.sh DDGEN DDENC DDMESH WORK_DIR
set -euo pipefail
ddgen="$1"; ddenc="$2"; ddmesh="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
# shellcheck source=tests/apps/cli_test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

"$ddgen" "$work/anim" --kind tube --frames 6 --resolution 6 --seed 3 --format obj > /dev/null
mesh="$(ls "$work/anim"/*.obj | head -1)"

names="dd dd-asym mv-average cotan-average tutte kirchhoff cotan cotan-area sym-cotan mean-value"
aliases="dd-symmetric dd-asymmetric"
enc() { "$ddenc" "$work/anim" -o "$work/x.ddm" --force -q --laplacian "$1"; }
msh() { "$ddmesh" curvature "$mesh" -o "$work/h.csv" --force --laplacian "$1"; }

# check TOOL NAME: prints "yes" when TOOL accepts NAME; otherwise the valid list it gave.
check() {
  local err status=0
  err="$("$1" "$2" 2>&1 >/dev/null)" || status=$?
  if [ "$status" -eq 0 ]; then echo yes; return; fi
  grep -q "unknown Laplacian kind" <<<"$err" && fail "$1 calls '$2' unknown: $err"
  grep -q "Laplacian kind '$2' cannot be used here (valid: " <<<"$err" ||
    fail "$1 --laplacian $2 failed otherwise: $err"
  sed -n 's/.*cannot be used here (valid: \([^)]*\)).*/\1/p' <<<"$err" | head -1
}

enc_accepts=""; msh_accepts=""; enc_valid=""; msh_valid=""
for name in $names $aliases; do
  e="$(check enc "$name")"; m="$(check msh "$name")"
  [ "$e" = yes ] || [ "$m" = yes ] || fail "neither tool accepts '$name'"
  if [ "$e" = yes ]; then
    case " $aliases " in *" $name "*) ;; *) enc_accepts="${enc_accepts:+$enc_accepts, }$name" ;; esac
  else
    [ -z "$enc_valid" ] || [ "$enc_valid" = "$e" ] || fail "ddenc lists '$e', earlier '$enc_valid'"
    enc_valid="$e"
  fi
  if [ "$m" = yes ]; then
    case " $aliases " in *" $name "*) ;; *) msh_accepts="${msh_accepts:+$msh_accepts, }$name" ;; esac
  else
    [ -z "$msh_valid" ] || [ "$msh_valid" = "$m" ] || fail "ddmesh lists '$m', earlier '$msh_valid'"
    msh_valid="$m"
  fi
done

# The refusals list exactly what each tool accepted, in the table's order, and so does --help.
[ "$enc_accepts" = "dd, dd-asym, mv-average, cotan-average, tutte, kirchhoff" ] ||
  fail "ddenc accepts: $enc_accepts"
[ "$enc_valid" = "$enc_accepts" ] || fail "ddenc refuses listing '$enc_valid', accepts '$enc_accepts'"
[ "$msh_valid" = "$msh_accepts" ] || fail "ddmesh refuses listing '$msh_valid', accepts '$msh_accepts'"
grep -qF -- "$enc_accepts" <<<"$("$ddenc" --help)" || fail "ddenc --help does not list $enc_accepts"
"$ddmesh" curvature --help | output_has -F -- "$msh_accepts" ||
  fail "ddmesh --help does not list $msh_accepts"
for tool in enc msh; do
  for name in dd dd-asym tutte kirchhoff $aliases; do
    [ "$(check $tool "$name")" = yes ] || fail "$tool does not accept the shared name $name"
  done
done

expect 1 "unknown Laplacian kind 'umbrella' (valid: $enc_accepts)" enc umbrella
status=0; err="$(msh umbrella 2>&1)" || status=$?
[ "$status" -ne 0 ] || fail "ddmesh accepted 'umbrella'"
grep -qF "unknown Laplacian kind 'umbrella' (valid: $msh_accepts)" <<<"$err" ||
  fail "ddmesh on 'umbrella': $err"
echo "laplacian names: ddenc and ddmesh agree"
