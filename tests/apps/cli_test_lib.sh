# Helpers shared by the command-line tests (sourced, not run).

fail() { echo "FAIL: $*" >&2; exit 1; }

# cmd | output_has [GREP_OPTIONS] PATTERN: reads all of the output, then greps it. Not
# `cmd | grep -q`, which under pipefail fails when grep exits before cmd has written all
# (cmd gets SIGPIPE).
output_has() { local output; output="$(cat)"; grep -q "$@" <<<"$output"; }

# Numbers from --json output and their comparisons (awk: floating point).
json_number() { grep -o "\"$1\":[-0-9.eE+]*" | head -1 | cut -d: -f2; }  # first "KEY":NUMBER
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a / b - 1; exit !(d <= t && d >= -t) }'; }
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }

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
