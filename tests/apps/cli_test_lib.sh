# Helpers shared by the command-line tests (sourced, not run).

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect CODE PATTERN COMMAND...: the command exits with CODE and its stderr matches PATTERN.
expect() {
  local code="$1" pattern="$2"; shift 2
  local err status=0
  err="$("$@" 2>&1 >/dev/null)" || status=$?
  [ "$status" -eq "$code" ] || fail "'$*' exited $status, expected $code: $err"
  grep -q -- "$pattern" <<<"$err" || fail "'$*' said '$err', expected /$pattern/"
}

# No temporaries of ours (".NAME.tmp-...", files or folders) in a folder.
no_temporaries() {
  local left; left="$(find "$1" -maxdepth 1 -name '.*.tmp-*' | head -1)"
  [ -z "$left" ] || fail "temporary $left left behind"
}
