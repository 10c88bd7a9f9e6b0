#!/usr/bin/env bash
# Checks `pip install .` of the repository: into a fresh virtual environment (with the system's
# site packages, for Debian's numpy), offline (--no-index: nothing may be downloaded), then
# imports the installed package from another folder and round-trips an animation with it.
#   check-pip-install.sh PYTHON [BUILD_DIR] VENV_DIR
# With BUILD_DIR, setup.py reuses that configured build's extension (DDC_CMAKE_BUILD_DIR: the
# ctest python_pip_install, seconds); without, it builds the library and module itself
# (minutes: what a user's `pip install .` does).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
python="$1"
if [ $# -ge 3 ]; then build_dir="$2"; venv="$3"; else build_dir=""; venv="$2"; fi

rm -rf "$venv"
"$python" -m venv --system-site-packages "$venv"
if [ -n "$build_dir" ]; then export DDC_CMAKE_BUILD_DIR="$build_dir"; fi
(cd "$root" && "$venv/bin/pip" install --no-index --quiet .)

cd "$(mktemp -d)"
"$venv/bin/python" - "$venv" <<'PY'
import sys
from pathlib import Path

import numpy as np

import ddcodec

venv = Path(sys.argv[1]).resolve()
assert venv in Path(ddcodec.__file__).resolve().parents, f"imported {ddcodec.__file__}"
anim = ddcodec.procedural("sphere", frames=30)
data, stats = ddcodec.encode(anim)
decoded = ddcodec.decode(data)
assert decoded.positions.shape == anim.positions.shape
errors = ddcodec.compare(anim, decoded)
print(f"pip install: ddcodec {ddcodec.__version__} from {Path(ddcodec.__file__).parent}: "
      f"{len(data)} bytes, {stats['total_bpfv']:.3f} bpfv, KG {errors['kg']:.4f}")
PY
