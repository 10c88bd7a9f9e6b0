# SPDX-License-Identifier: Apache-2.0
"""Shared fixtures: the command-line tools of the same build (DDC_APPS_DIR, set by ctest), to
check that the module gives what the tools give, and small procedural animations."""

import os
import subprocess
from pathlib import Path

import pytest

import ddcodec


@pytest.fixture(scope="session")
def tools():
    apps = os.environ.get("DDC_APPS_DIR")
    if not apps or not (Path(apps) / "ddenc").exists():
        pytest.skip("DDC_APPS_DIR does not hold the ddenc/dddec/ddinfo/ddgen tools (set by ctest)")
    return Tools(Path(apps))


class Tools:
    def __init__(self, folder):
        self.folder = folder

    def run(self, tool, *args):
        """Runs a tool; returns its stdout. A non-zero exit fails the test with its stderr."""
        done = subprocess.run([str(self.folder / tool), *map(str, args)], capture_output=True,
                              text=True, check=False)
        assert done.returncode == 0, f"{tool} {' '.join(map(str, args))}: {done.stderr}"
        return done.stdout


@pytest.fixture(scope="session")
def cloth_folder(tmp_path_factory, tools):
    """ddgen's 24-frame cloth at resolution 12 (169 vertices), as OBJ files."""
    folder = tmp_path_factory.mktemp("cloth") / "frames"
    tools.run("ddgen", folder, "--kind", "cloth", "--frames", 24, "--resolution", 12)
    return folder


@pytest.fixture(scope="session")
def tube():
    """A 30-frame tube at resolution 8 (136 vertices), made in memory."""
    return ddcodec.procedural("tube", frames=30, resolution=8)
