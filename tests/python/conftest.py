"""Shared fixtures of the Python suite: the data directory, the CLI, and hnav imported from the build tree."""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("HNAV_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def _data_dir():
    given = os.environ.get("HNAV_DATA_DIR")
    if given:
        return Path(given)
    return SOURCE_DIR.parent / "shared" / "data"


@pytest.fixture
def data_file():
    """data_file('tsplib/burma14.tsp'): the path under $HNAV_DATA_DIR, or the test is skipped."""

    def lookup(relative):
        path = _data_dir() / relative
        if not path.exists():
            pytest.skip(f"skipped: {relative} not found")
        return path

    return lookup


@pytest.fixture
def cli():
    """cli('tsp', 'solve', FILE, '--json') → the parsed JSON the CLI printed (skips when the CLI is not built)."""
    path = os.environ.get("HNAV_CLI", str(SOURCE_DIR / "build" / "release" / "bin" / "hnav"))
    if not Path(path).is_file():
        pytest.skip(f"skipped: the CLI {path} is not built")

    def run(*args, expect=0):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=240)
        assert done.returncode == expect, done.stderr
        return json.loads(done.stdout) if "--json" in args else done

    return run
