"""Shared fixtures of the Python module's tests: the programs to compare
with (DEM2D, DEM3D, set by ctest) and the data directory."""
import json
import os
import subprocess

import pytest


def program(dim):
    path = os.environ.get(f"DEM{dim}D")
    if not path:
        pytest.skip(f"DEM{dim}D (the program to compare with) is not set: run through ctest")
    return path


def run_json(dim, *args):
    """Runs dem2d|dem3d with args and returns its JSON output."""
    out = subprocess.run([program(dim), *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


@pytest.fixture
def data_dir():
    return os.environ.get("DEM_DATA_DIR") or os.path.join(os.path.dirname(__file__), "..", "..", "data")
