# SPDX-License-Identifier: Apache-2.0
"""examples/python/compress_folder.py runs as a user would run it."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

import ddcodec

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "python" / "compress_folder.py"


def test_compress_folder_example(tmp_path, tube):
    frames = tmp_path / "frames"
    ddcodec.write_animation(frames, tube)
    out = tmp_path / "tube.ddm"
    done = subprocess.run([sys.executable, str(EXAMPLE), str(frames), str(out), "--bpfv", "2",
                           "--decoded-dir", str(tmp_path / "decoded")],
                          capture_output=True, text=True, env=os.environ.copy(), check=False)
    assert done.returncode == 0, done.stderr
    assert f"30 frames x {tube.num_vertices} vertices" in done.stdout and "KG" in done.stdout
    decoded = ddcodec.read_animation(tmp_path / "decoded")
    np.testing.assert_array_equal(decoded.positions, ddcodec.decode(out.read_bytes()).positions)


def test_compress_folder_example_reports_bad_input(tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLE), str(tmp_path / "none"),
                           str(tmp_path / "x.ddm")], capture_output=True, text=True,
                          env=os.environ.copy(), check=False)
    assert done.returncode == 2 and "none" in done.stderr
    assert not (tmp_path / "x.ddm").exists()
