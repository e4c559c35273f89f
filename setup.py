"""setuptools glue for `pip install .`: the extension hnav._hnav is the CMake target hnav_python.

The checkout is configured once in build/pip (Release, no tests or benchmarks, the interpreter running pip),
only the module and the libraries it links are built, and the module is copied where setuptools packs it.
Environment: HNAV_JOBS (parallel jobs, default: all cores), HNAV_CMAKE_ARGS (extra configure arguments, split
on spaces), CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache) as CMake reads it. HNAV_BUILD_DIR: a build tree already
configured with the Python module (e.g. build/release): its hnav_python target is brought up to date and packed,
with no configure and no second build of the libraries (what the ctest entry python.pip_wheel does).
"""

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    """An extension built by CMake's target `target`, not by setuptools' compiler."""

    def __init__(self, name, target):
        super().__init__(name, sources=[])
        self.target = target


class CMakeBuild(build_ext):
    """Configures and builds the CMake target of each CMakeExtension and copies its module into place."""

    def build_extension(self, ext):
        existing = os.environ.get("HNAV_BUILD_DIR")
        build_dir = Path(existing).resolve() if existing else ROOT / "build" / "pip"
        if existing and not (build_dir / "CMakeCache.txt").is_file():
            raise RuntimeError(f"HNAV_BUILD_DIR={existing}: not a configured CMake build tree (no CMakeCache.txt)")
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DHNAV_BUILD_TESTS=OFF",
            "-DHNAV_BUILD_BENCH=OFF",
            "-DHNAV_WITH_PYTHON=ON",
            f"-DPython3_EXECUTABLE={sys.executable}",
            *os.environ.get("HNAV_CMAKE_ARGS", "").split(),
        ]
        if not existing:
            subprocess.run(configure, check=True)
        jobs = os.environ.get("HNAV_JOBS", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", ext.target, "-j", jobs], check=True)
        built = sorted((build_dir / "python" / "hnav").glob("_hnav*.so"))
        if existing:
            # A tree configured for another interpreter holds a module this one cannot import.
            built = [path for path in built if path.name == "_hnav" + sysconfig.get_config_var("EXT_SUFFIX")]
        if not built:
            raise RuntimeError(f"CMake built no hnav module for {sys.executable} in {build_dir / 'python' / 'hnav'} "
                               "(is pybind11-dev, python3-dev and python3-numpy installed? see the configure output)")
        destination = Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], destination)


setup(ext_modules=[CMakeExtension("hnav._hnav", "hnav_python")], cmdclass={"build_ext": CMakeBuild})
