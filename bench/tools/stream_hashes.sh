#!/usr/bin/env bash
# Prints the SHA-256 of the streams ddenc makes of every sequence in a folder, with each
# Laplacian kind and with rate control, so that two builds can be compared for "the same bytes"
# (a refactor must not change one). Diff the outputs of two builds:
#   bench/tools/stream_hashes.sh build /tmp/ddc-data > before.txt   (then after the change)
# SEQUENCES_DIR holds one folder of frames per sequence (../shared/datasets/unpack.sh DIR).
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 BUILD_DIR SEQUENCES_DIR" >&2
  exit 2
fi
ddenc="$1/apps/ddenc"
sequences="$2"
[ -x "$ddenc" ] || { echo "stream_hashes: no ddenc at $ddenc (build first)" >&2; exit 2; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

found=0
for sequence in "$sequences"/*/; do
  sequence="${sequence%/}"
  name="$(basename "$sequence")"
  found=1
  for laplacian in dd dd-asym mv-average tutte; do
    "$ddenc" -q -f --threads 2 --laplacian "$laplacian" -o "$scratch/s.ddm" "$sequence"
    echo "$(sha256sum < "$scratch/s.ddm" | cut -d' ' -f1)  $name --laplacian $laplacian"
  done
  "$ddenc" -q -f --threads 2 --target-bpfv 1.0 -o "$scratch/s.ddm" "$sequence"
  echo "$(sha256sum < "$scratch/s.ddm" | cut -d' ' -f1)  $name --target-bpfv 1.0"
done
[ "$found" = 1 ] || { echo "stream_hashes: no sequence folders in $sequences" >&2; exit 2; }
