#!/usr/bin/env bash
# Serves the site that scripts/build-web.sh built (default build/web) on 127.0.0.1 for local
# viewing, until Ctrl-C:
#   scripts/serve-web.sh [DIR] [PORT]        (PORT default 8000)
# then open http://127.0.0.1:PORT/viewer/ (add ?src=URL for a stream under DIR, e.g. one copied
# there). Python's http.server sends .wasm as application/wasm (its built-in type map; checked
# with Python 3.11), so the browser compiles the decoder while it downloads; ddcodec-wasm.js would
# fall back to fetching the whole file first otherwise.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dir="${1:-$root/build/web}"
port="${2:-8000}"
if [ ! -f "$dir/ddcodec-wasm.wasm" ] || [ ! -f "$dir/viewer/index.html" ]; then
  echo "serve-web: $dir has no built site (run scripts/build-web.sh $dir)" >&2
  exit 1
fi
echo "serve-web: the viewer is at http://127.0.0.1:$port/viewer/ (Ctrl-C stops)"
exec python3 -m http.server --bind 127.0.0.1 --directory "$dir" "$port"
