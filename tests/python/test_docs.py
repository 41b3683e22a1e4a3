"""Docs that the programs keep true: every option of every command's
`--help`, in both dimensions, is documented where that command is."""
import os
import re
import subprocess

import pytest

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
DOCS = os.path.join(ROOT, "docs")
# Each command's pages: its own section's file, and the reading options
# of base files (docs/base-files.md) that several commands share.
PAGES = {
    "roughness": ["commands.md", "base-files.md"],
    "bounds": ["commands.md"],
    "base": ["commands.md"],
    "chute": ["chute.md", "base-files.md"],
    "sweep": ["chute.md"],
    "analyze": ["chute.md", "base-files.md"],
}


def options_of(program, command):
    out = subprocess.run([program, command, "--help"], capture_output=True, text=True).stdout
    return sorted(set(re.findall(r"^  (--[a-z][a-z0-9-]*)", out, re.M)))


@pytest.mark.parametrize("command", sorted(PAGES))
def test_every_option_of_the_help_is_documented(command):
    text = "".join(open(os.path.join(DOCS, p)).read() for p in PAGES[command])
    options = set()
    for program in (os.environ["DEM2D"], os.environ["DEM3D"]):
        options.update(options_of(program, command))
    assert len(options) >= 2, options
    missing = [o for o in sorted(options) if not re.search(re.escape(o) + r"([^a-z0-9-]|$)", text)]
    assert not missing, f"{command}: not in docs/{', docs/'.join(PAGES[command])}: {missing}"


def test_chute_offers_only_the_bases_it_takes():
    def offered(command, option):
        out = subprocess.run([os.environ["DEM2D"], command, "--help"], capture_output=True, text=True).stdout
        block = out[out.index("  " + option):]
        block = block[:block.index("\n  --", 1)]
        names = block.split("arg", 1)[1].split("(")[0]
        return set(re.findall(r"[a-z-]+", names.split(":", 1)[-1]))
    assert {"triangles", "drum"} <= offered("base", "--type")
    chute = offered("chute", "--base-type")
    assert "line" in chute and not chute & {"triangles", "drum"}, chute
