#!/usr/bin/env bash
# Checks that every C++ file git tracks is formatted as .clang-format says, with clang-format 14
# (Debian 12's; other versions lay some constructs out differently). Lists the files that are
# not and exits 1; exits 77 (ctest: skipped) when clang-format 14 is not installed or ROOT is
# not a git checkout.
# usage: check-format.sh [ROOT]      fix: clang-format-14 -i FILE...
set -uo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root" || exit 2

format=""
for candidate in clang-format-14 clang-format; do
  if command -v "$candidate" >/dev/null && "$candidate" --version | grep -q 'version 14\.'; then
    format="$candidate"
    break
  fi
done
if [ -z "$format" ]; then
  echo "format: clang-format 14 not found (scripts/install-deps.sh installs it); not checked"
  exit 77
fi

if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "format: $root is not a git checkout (the files checked are the tracked ones); not checked"
  exit 77
fi
mapfile -t files < <(git ls-files '*.cc' '*.h' | grep -v '^tests/fuzz/corpus/')
if [ ${#files[@]} -eq 0 ]; then
  echo "format: git tracks no C++ files under $root"
  exit 1
fi
# One clang-format process for all files: with --Werror it reports each misformatted line as
# "FILE:LINE:COL: error: code should be clang-formatted".
report="$("$format" --dry-run --Werror "${files[@]}" 2>&1)"
status=$?
mapfile -t unformatted < <(sed -n \
  's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' <<<"$report" | sort -u)
if [ $status -ne 0 ] && [ ${#unformatted[@]} -eq 0 ]; then
  echo "$report" | head -20
  echo "format: $format failed (exit $status)"
  exit 1
fi
if [ ${#unformatted[@]} -gt 0 ]; then
  printf 'format: not formatted: %s\n' "${unformatted[@]}"
  echo "format: ${#unformatted[@]} of ${#files[@]} files; fix with: $format -i FILE..."
  exit 1
fi
echo "format: all ${#files[@]} C++ files formatted"
