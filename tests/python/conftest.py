"""Shared fixtures of the Python tests: the programs (DEM2D, DEM3D, set by
ctest), the data directory, and the command-line harness: run a command,
expect it to succeed, to warn, or to refuse bad input with the words a
user needs."""
import json
import os
import subprocess

import pytest

FIXTURES = os.path.join(os.path.dirname(__file__), "..", "data", "bases")


def program(dim):
    path = os.environ.get(f"DEM{dim}D")
    if not path:
        pytest.skip(f"DEM{dim}D (the program to compare with) is not set: run through ctest")
    return path


def run_json(dim, *args):
    """Runs dem2d|dem3d with args and returns its JSON output."""
    out = subprocess.run([program(dim), *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def run(dim, *args, timeout=600, env=None, prefix=()):
    """Runs dem2d|dem3d (dim 2|3) with args (after `prefix`: timeout, ulimit):
    the completed process, its output as text."""
    return subprocess.run([*prefix, program(dim), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=env)


def described(p):
    return "exit %d\nstdout: %s\nstderr: %s" % (p.returncode, p.stdout[-1500:], p.stderr[-1500:])


def expect_ok(dim, *args, stdout=None, **kw):
    """Exit 0 (and `stdout` in its output); the process."""
    p = run(dim, *args, **kw)
    assert p.returncode == 0, described(p)
    if stdout is not None:
        assert stdout in p.stdout, described(p)
    return p


def expect_json(dim, *args, **kw):
    """Exit 0 and the JSON object it printed."""
    return json.loads(expect_ok(dim, *args, **kw).stdout)


def expect_warning(dim, words, *args, **kw):
    """Exit 0, a report on stdout, 'warning' and `words` (case-insensitive) on stderr."""
    p = expect_ok(dim, *args, **kw)
    assert "warning" in p.stderr and words.lower() in p.stderr.lower() and p.stdout, described(p)
    return p


def expect_error(dim, words, *args, rc=2, **kw):
    """Bad input: exit `rc` (2), nothing on stdout, a message on stderr naming
    every one of `words` ('|'-separated, case-insensitive)."""
    p = run(dim, *args, **kw)
    missing = [w for w in words.split("|") if w and w.lower() not in p.stderr.lower()]
    assert p.returncode == rc and not p.stdout and p.stderr and not missing, "missing %s; %s" % (missing, described(p))
    return p


@pytest.fixture
def data_dir():
    return os.environ.get("DEM_DATA_DIR") or os.path.join(os.path.dirname(__file__), "..", "..", "data")
