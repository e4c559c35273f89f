"""`pip install .` checked in seconds (ctest python.pip_wheel): pip builds the wheel of this checkout's package
with setup.py's HNAV_BUILD_DIR pointing at the build tree the tests run in (so only its hnav_python target is
brought up to date, nothing is configured or compiled again), installs it into an empty directory, and a fresh
interpreter imports hnav from there and solves a tour. Nothing is downloaded (--no-index).

Usage: pip_wheel_check.py SOURCE_DIR BUILD_DIR SCRATCH_DIR
"""

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

# What the installed package must do: come from the installed directory, not the build tree, and work.
CHECK = """
import pathlib, sys
import hnav
site = pathlib.Path(sys.argv[1]).resolve()
assert pathlib.Path(hnav.__file__).resolve().is_relative_to(site), hnav.__file__
tour = hnav.tsp.solve(points=[(0, 0), (3, 0), (3, 4)])
assert abs(tour.length - 12.0) < 1e-9, tour.length
print("hnav", hnav.__version__, "from", hnav.__file__, "systems", hnav.systems)
"""


def run(command, **kwargs):
    """Runs a command, echoing it; its failure fails the check with its output."""
    print("+", " ".join(str(part) for part in command), flush=True)
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        sys.exit(f"pip_wheel_check: exit {result.returncode}\n{result.stdout}\n{result.stderr}")
    return result.stdout


def main(source, build, scratch):
    shutil.rmtree(scratch, ignore_errors=True)
    tree, wheels, site = scratch / "src", scratch / "wheels", scratch / "site"
    # The files pyproject.toml packs, copied so that setuptools' build/ and egg-info land here, not in the checkout.
    (tree / "docs").mkdir(parents=True)
    for name in ("pyproject.toml", "setup.py", "LICENSE", "docs/python.md"):
        shutil.copyfile(source / name, tree / name)
    shutil.copytree(source / "python" / "hnav", tree / "python" / "hnav", ignore=shutil.ignore_patterns("__pycache__"))
    env = dict(os.environ, HNAV_BUILD_DIR=str(build), PIP_DISABLE_PIP_VERSION_CHECK="1", PYTHONDONTWRITEBYTECODE="1")
    env.pop("PYTHONPATH", None)
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-w", wheels, tree],
        env=env)
    built = sorted(wheels.glob("hnav-*.whl"))
    if len(built) != 1:
        sys.exit(f"pip_wheel_check: expected one hnav wheel in {wheels}, found {[p.name for p in built]}")
    names = zipfile.ZipFile(built[0]).namelist()
    if "hnav/__init__.py" not in names or not any(n.startswith("hnav/_hnav") and n.endswith(".so") for n in names):
        sys.exit(f"pip_wheel_check: {built[0].name} lacks hnav/__init__.py or the extension: {names}")
    run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "--target", site, built[0]], env=env)
    print(run([sys.executable, "-c", CHECK, site], cwd=scratch, env=dict(env, PYTHONPATH=str(site))), end="")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve())
