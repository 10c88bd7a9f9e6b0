# SPDX-License-Identifier: Apache-2.0
"""pip install . -- the ddcodec Python package (python/ddcodec/), its extension built by CMake
from this repository with Debian's compilers and libraries (scripts/install-deps.sh installs
them). Nothing is downloaded: there is no pyproject.toml, so pip builds with the setuptools and
wheel it has (Debian: python3-setuptools, python3-wheel) instead of fetching them.

Environment:
  DDC_CMAKE_BUILD_DIR  an existing, configured CMake build of this repository: only its
                       _ddcodec target is built and copied (no reconfiguration).
  DDC_BUILD_JOBS       parallel build jobs (default: all cores).
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
(ROOT / "build").mkdir(exist_ok=True)  # setup.cfg's egg_base must exist


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(ddcodec VERSION ([0-9.]+)", text).group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Builds ddcodec._ddcodec with CMake (a Release build of the library and the module
    only) and puts it where setuptools packs extensions."""

    def build_extension(self, ext):
        given = os.environ.get("DDC_CMAKE_BUILD_DIR")
        build_dir = Path(given).resolve() if given else Path(self.build_temp).resolve() / "cmake"
        jobs = os.environ.get("DDC_BUILD_JOBS", str(os.cpu_count() or 1))
        if not given:
            subprocess.run([
                "cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                "-DDDC_BUILD_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}",
                "-DDDC_BUILD_TESTS=OFF", "-DDDC_BUILD_APPS=OFF", "-DDDC_BUILD_BENCH=OFF",
                "-DDDC_INSTALL=OFF", "-DDDC_CHECK_LAYERS=OFF"], check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_ddcodec", "-j", jobs],
                       check=True)
        built = sorted((build_dir / "python" / "ddcodec").glob("_ddcodec*.so"))
        if not built:
            raise RuntimeError(f"no _ddcodec*.so in {build_dir}/python/ddcodec")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], target)


setup(
    name="ddcodec",
    version=project_version(),
    description="Compression of animated triangle meshes with data-dependent Laplacians",
    license="Apache-2.0",
    python_requires=">=3.8",
    install_requires=["numpy"],
    packages=["ddcodec"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("ddcodec._ddcodec")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
