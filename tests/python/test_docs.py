"""Docs that the programs keep true: every option of every command's
`--help`, in both dimensions, is documented where that command is; the
Python page's signatures and numbers; every shell example run, or
accounted for."""
import json
import os
import re
import subprocess

import pytest

from conftest import program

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


# --- Every shell example of README.md and docs/ -------------------------------
# Each ```sh block is run here (in a fresh folder, build/dem2d and build/dem3d
# the programs under test, data/ the source tree's) and every number it quotes
# in a `# R_a = X` comment compared with what its command prints, or it is
# named below with what runs it elsewhere or why it is too long for the suite.
# A new example fails this test until it is one or the other.

RUN = "run"
SHELL_EXAMPLES = {
    ("README.md", "bash scripts/example.sh"): "the quick start itself (CI runs the test command beside it)",
    ("docs/api.md", "cmake -S P/share/base_roughness_dem/examples/cpp"): "tests/install/install_test.sh builds and runs it",
    ("docs/chute.md", "bash scripts/example.sh"): "the quick start itself",
    ("docs/chute.md", "build/dem3d analyze --dump 'run/dump.*.gz'"): "needs a run's dumps: tests/python/test_cli_analyze.py",
    ("docs/chute.md", "build/dem2d sweep --set 11 --out sweep11"): "sweeps of hours: paper/all.sh; tests/python/test_cli_sweep.py",
    ("docs/cluster.md", "# 1. packages"): "a Slurm cluster in a container: not in the suite",
    ("docs/commands.md", "build/dem3d base --type poured"): RUN,
    ("docs/definitions.md", "build/dem2d roughness --base data/examples/staggered_delta1.2.csv --phi 1 \\"): RUN,
    ("docs/install.md", "bash scripts/setup.sh"): "tests/install/install_test.sh installs into a prefix",
    ("docs/python.md", "/usr/bin/python3 -m venv --system-site-packages ~/venv"): "tests/python/test_pip_install.py",
}


def shell_blocks():
    for name in ["README.md"] + sorted("docs/" + f for f in os.listdir(DOCS) if f.endswith(".md")):
        text = open(os.path.join(ROOT, name)).read()
        for m in re.finditer(r"```(?:sh|bash)\n(.*?)```", text, re.S):
            yield name, m.group(1)


def test_every_shell_example_is_run_or_accounted_for():
    found = {(name, block.splitlines()[0].strip()[:len(first)]) for name, block in shell_blocks()
             for (doc, first) in SHELL_EXAMPLES if doc == name and block.startswith(first)}
    missing = [(name, block.splitlines()[0]) for name, block in shell_blocks()
               if not any(doc == name and block.startswith(first) for doc, first in SHELL_EXAMPLES)]
    assert not missing, "examples neither run nor accounted for in SHELL_EXAMPLES: %r" % missing
    assert len(found) == len(SHELL_EXAMPLES), "SHELL_EXAMPLES names examples the docs no longer have"


@pytest.mark.parametrize("doc,first", [k for k, v in SHELL_EXAMPLES.items() if v == RUN])
def test_a_shell_example_runs_and_prints_what_it_quotes(tmp_path, doc, first):
    block = next(b for name, b in shell_blocks() if name == doc and b.startswith(first))
    commands = [c.strip() for c in block.replace("\\\n", " ").splitlines() if c.strip()]
    for command in commands:
        line, _, comment = command.partition("#")
        quoted = re.search(r"R_a = ([0-9.]+)", comment)
        line = line.replace("build/dem2d", program(2)).replace("build/dem3d", program(3))
        line = re.sub(r"(?<![\w/])data/", os.path.join(os.path.abspath(ROOT), "data") + "/", line)
        p = subprocess.run(line, shell=True, cwd=tmp_path, capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, (command, p.stderr[-1000:])
        if quoted:
            assert "R_a = " + quoted.group(1) + " " in p.stdout, (command, p.stdout[-600:])


# --- The quick start's numbers ------------------------------------------------


def test_the_quick_start_prints_what_the_readme_says(tmp_path):
    """scripts/example.sh's base and chute commands, run as the script runs
    them: the README's R_a, predicted class and "about" ratio."""
    readme = open(os.path.join(ROOT, "README.md")).read()
    said = readme[readme.index("`scripts/example.sh` generates"):]
    said = said[:said.index("\n\n")]
    ra = re.search(r"`R_a = ([0-9.]+)`, predicted ([a-z-]+)\)", said)
    about = re.search(r"`v_xb/v_xs` \(about ([0-9.]+) here", said)
    assert ra and about, said
    script = open(os.path.join(ROOT, "scripts", "example.sh")).read()
    base = re.search(r'"\$build/dem2d" base (.*?) --out "\$out/base.csv"', script).group(1).split()
    chute = re.search(r'"\$build/dem2d" chute --base "\$out/base.csv" (.*?) --out "\$out/chute"', script).group(1).split()
    subprocess.run([program(2), "base", *base, "--out", str(tmp_path / "base.csv")], check=True, capture_output=True)
    subprocess.run([program(2), "chute", "--base", str(tmp_path / "base.csv"), *chute, "--out", str(tmp_path / "chute"),
                    "--quiet", "--no-plots", "--snapshot-interval", "0"], check=True, capture_output=True, timeout=600)
    s = json.load(open(tmp_path / "chute" / "summary.json"))
    decimals = len(ra.group(1).split(".")[1])
    assert round(s["Ra"], decimals) == float(ra.group(1)), s["Ra"]
    assert s["predicted_class"] == ra.group(2), s["predicted_class"]
    # "about": within a quarter (a realisation's scatter: 0.0655 +- 0.0027 here, 0.073 on LAMMPS).
    assert s["steady"] and abs(s["ratio"] - float(about.group(1))) <= 0.25 * float(about.group(1)), s["ratio"]
