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


def doc_signature(params):
    """The parameters of inspect.signature as python.md may write them, one
    set of spellings each: the name; `*` before the keyword-only ones;
    `**name`; `name=default` where a positional one has a default (required)
    or a keyword-only one (optional)."""
    import inspect
    out, star = [], False
    for p in params.values():
        if p.kind == p.KEYWORD_ONLY and not star:
            out.append({"*"})
            star = True
        default = f"{p.name}={p.default!r}".replace("'", '"')
        if p.kind == p.VAR_KEYWORD:
            out.append({"**" + p.name})
        elif p.default is inspect.Parameter.empty:
            out.append({p.name})
        elif p.kind == p.KEYWORD_ONLY:
            out.append({p.name, default})
        else:
            out.append({default})
    return out


def test_python_md_signatures_are_the_functions():
    import inspect
    import base_roughness as br
    text = open(os.path.join(DOCS, "python.md")).read()
    table = text[text.index("## Functions"):]
    table = table[:table.index("\n\n", table.index("|---|"))]
    checked = 0
    for row in table.splitlines():
        if not row.startswith("| `"):
            continue
        first = row.split("|")[1]
        for name, args in re.findall(r"`([a-z_0-9]+)\(([^`]*)\)`", first):
            written = [a.strip() for a in args.split(",") if a.strip()]
            actual = doc_signature(inspect.signature(getattr(br, name)).parameters)
            ok = len(written) == len(actual) and all(w in a for w, a in zip(written, actual))
            assert ok, f"python.md: {name}({', '.join(written)}), the function: {name}{inspect.signature(getattr(br, name))}"
            checked += 1
    assert checked >= 10, checked


def test_python_md_quotes_the_numbers_its_example_gives():
    """The first example of python.md run as written; the values its comment quotes."""
    import warnings
    text = open(os.path.join(DOCS, "python.md")).read()
    block = text[text.index("```python") + len("```python"):]
    block = block[:block.index("```")]
    lines = block.strip().splitlines()
    at = next(i for i, l in enumerate(lines) if l.startswith("r.Ra, r.Rp, r.cls"))
    quoted = lines[at].split("#", 1)[1].strip()
    scope = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        exec("\n".join(l.split("#", 1)[0] for l in lines[:at]), scope)
    r = scope["r"]
    # A pour is chaotic: the round-off of another instruction set (AVX2's
    # FMA against SSE2) gives another realisation, within 0.01 here.
    ra, rp, cls = [q.strip().strip("'") for q in quoted.split("(")[0].split(",")]
    assert abs(r.Ra - float(ra)) <= 0.01 and abs(r.Rp - float(rp)) <= 0.01 and r.cls == cls, (r.Ra, r.Rp, r.cls, quoted)
