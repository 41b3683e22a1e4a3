"""`chute --engine lammps`: a few hundred steps of a small 2D case on LAMMPS
(serial and on 2 MPI ranks), the deck accepted, the dumps analysed into the
usual outputs with their contact stress; the dumped contact forces balance
what LAMMPS integrates; the deck's law gives this engine's restitution on
LAMMPS itself; --dry-run; a LAMMPS that stalls, fails or is missing; the
options LAMMPS cannot take refused."""
import collections
import glob
import gzip
import json
import math
import os
import re
import shutil
import subprocess
import time

import pytest

from conftest import described, expect_ok, program, run


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    """The case's options (a line base, 6 d_p of flow, 0.06 s after the tilt)."""
    assert shutil.which("lmp"), "lmp not found (scripts/setup.sh installs Debian's lammps)"
    work = tmp_path_factory.mktemp("lammps")
    expect_ok(2, "base", "--type", "line", "--eps", 0.4, "--out", work / "base.csv")
    return ["--base", str(work / "base.csv"), "--phi", "1", "--height", "6", "--settle-time", "0.2", "--time", "0.06",
            "--dump-interval", "0.005", "--steady-window", "2", "--measure-window", "1", "--quiet", "--no-plots"]


@pytest.fixture(scope="module")
def one(case, tmp_path_factory):
    """The case run on LAMMPS, serial."""
    out = tmp_path_factory.mktemp("one") / "out"
    expect_ok(2, "chute", *case, "--engine", "lammps", "--out", out, timeout=900)
    return out


def summary(folder):
    return json.load(open(os.path.join(folder, "summary.json")))


def dry_run(case, out, *args):
    """The deck of the case with `args`, written and not run: its text."""
    expect_ok(2, "chute", *case, *args, "--engine", "lammps", "--dry-run", "--out", out)
    return (out / "lammps" / "in.chute").read_text()


@pytest.fixture(scope="module")
def deck_of(case, tmp_path_factory):
    """deck_of(*args): the deck of the case with `args`, each written once."""
    decks = {}

    def deck(*args):
        key = tuple(map(str, args))
        if key not in decks:
            decks[key] = dry_run(case, tmp_path_factory.mktemp("deck"), *args)
        return decks[key]
    return deck


def test_lammps_runs_the_deck_and_its_dumps_are_analysed(one):
    s = summary(one)
    assert s["engine"].startswith("lammps"), s["engine"]
    assert s["analyzed"]["frames"] >= 10, s["analyzed"]
    assert abs(s["analyzed"]["first_time"] - s["tilt_time"]) < 1e-9, (s["analyzed"], s["tilt_time"])
    assert s["n_flow"] > 0 and "lammps/" in s["files"] and "base.csv" in s["files"], s["files"]
    base = [l for l in open(one / "base.csv") if l.strip() and not l.startswith("#")]
    assert len(base) - 1 == s["n_base"] > 0, (len(base), s["n_base"])  # a header row, then one row a particle
    for f in ("profile.csv", "timeseries.csv", "lammps/in.chute", "lammps/case.data", "lammps/log.lammps"):
        assert (one / f).stat().st_size > 0, f
    deck = (one / "lammps" / "in.chute").read_text()
    for w in ("hertz/material", "damping tsuji", "tangential mindlin NULL 0.0", "wall/gran", "enforce2d",
              "reset_timestep", "halt 100 v_vmax > 50"):  # a blow-up stops LAMMPS as it stops this engine
        assert w in deck, w
    # The flow moved down the slope on LAMMPS: the mean velocity grows after the tilt.
    rows = [l.split(",") for l in (one / "timeseries.csv").read_text().split("\n")[1:] if l]
    assert float(rows[-1][5]) > float(rows[0][5]) + 0.01, (rows[0][5], rows[-1][5])


def test_the_contact_stress_and_the_basal_traction_come_from_the_contact_dumps(one):
    r = summary(one)["rheology"]
    assert r["stress"] == "kinetic and contact", r
    assert r["basal_traction"]["normal"] > 0 and r["mu_bulk"] is not None, r


def test_the_basal_traction_is_lammps_own_force_on_the_base_at_every_step(one):
    # Averaged over every step of the window (fix ave/time), not sampled at
    # the dumps: the base carries the flow's weight to within a few per cent
    # (measured: 0.6 %), where a dozen dumps' contacts scatter by tens.
    r = summary(one)["rheology"]
    b = r["basal_traction"]
    assert b["sampled"] == "every step" and b["samples"] >= 1000, b
    assert abs(r["balance"]["normal"]) < 0.03, r["balance"]


def test_analyze_takes_the_runs_basal_force_and_without_it_the_contacts(one, tmp_path):
    dumps = one / "lammps" / "dumps"
    args = ["analyze", "--dump", f"{dumps}/dump.*.gz", "--base", one / "base.csv", "--contacts", f"{dumps}/contacts.*.gz",
            "--wall-contacts", f"{dumps}/wall.*.gz", "--tilt-time", summary(one)["tilt_time"], "--steady-window", 2,
            "--measure-window", 1, "--quiet", "--no-plots"]
    expect_ok(2, *args, "--basal-force", dumps / "basal.txt", "--out", tmp_path / "with")
    expect_ok(2, *args, "--out", tmp_path / "without")
    own, with_file = summary(one)["rheology"]["basal_traction"], summary(tmp_path / "with")["rheology"]["basal_traction"]
    assert all(abs(own[k] - with_file[k]) <= 1e-9 * abs(own[k]) for k in ("normal", "tangential")), (own, with_file)
    assert summary(tmp_path / "without")["rheology"]["basal_traction"]["sampled"] == "contact samples"


def test_the_base_it_keeps_is_the_base_of_the_summary(one):
    r = json.loads(expect_ok(2, "roughness", "--base", one / "base.csv", "--phi", 1, "--json").stdout)
    s = summary(one)
    assert abs(r["Ra"] - s["Ra"]) < 1e-12 and s["Ra"] > 0.1, (r["Ra"], s["Ra"])


def test_its_own_lammps_folder_of_before_manifests_is_taken_again(case, one, tmp_path):
    # Its summary has an analysed source and says the engine: chute's own.
    old = tmp_path / "one_old"
    shutil.copytree(one, old)
    (old / "manifest.json").unlink()
    expect_ok(2, "chute", *case, "--engine", "lammps", "--dry-run", "--out", old)
    assert '"made_by": "chute"' in (old / "manifest.json").read_text()


def test_analyze_refuses_a_base_of_another_box_beside_the_dumps(one, tmp_path):
    expect_ok(2, "base", "--type", "line", "--eps", 0.4, "--box-x", 0.2, "--out", tmp_path / "other_box.csv")
    p = run(2, "analyze", "--dump", f"{one}/lammps/dumps/dump.*.gz", "--base", tmp_path / "other_box.csv",
            "--out", tmp_path / "other", "--quiet", "--no-plots")
    assert p.returncode == 2 and "box along x" in p.stderr, described(p)


def test_dumps_without_their_time_take_it_from_dt_which_is_said_when_assumed(one, tmp_path):
    dumps = sorted(glob.glob(f"{one}/lammps/dumps/dump.*.gz"))
    if any("ITEM: TIME" in gzip.open(d, "rt").read() for d in dumps):
        pytest.skip("this LAMMPS writes ITEM: TIME")
    args = ["analyze", "--dump", f"{one}/lammps/dumps/dump.*.gz", "--base", one / "base.csv", "--quiet", "--no-plots"]
    assumed = expect_ok(2, *args, "--out", tmp_path / "an_nodt")
    given = expect_ok(2, *args, "--dt", "1e-5", "--out", tmp_path / "an_dt")
    assert "carry no ITEM: TIME" in assumed.stderr and "carry no ITEM: TIME" not in given.stderr


def still_running(script):
    return subprocess.run(["pgrep", "-f", str(script)], capture_output=True).returncode == 0


def test_a_lammps_that_prints_nothing_is_stopped_as_stalled(case, tmp_path):
    script = tmp_path / "stalls.sh"
    script.write_text('#!/bin/sh\necho "LAMMPS (fake) starting"\nsleep 300\n')
    script.chmod(0o755)
    start = time.time()
    p = run(2, "chute", *case, "--engine", "lammps", "--lammps-command", script, "--lammps-stall", 3,
            "--out", tmp_path / "stalled", timeout=120)
    try:
        assert p.returncode == 1 and "no thermo line for" in p.stderr and "LAMMPS (fake) starting" in p.stderr, \
            described(p)
        assert time.time() - start < 100 and not still_running(script), "nothing left running"
    finally:
        subprocess.run(["pkill", "-f", str(script)])


def test_thermo_lines_as_lammps_prints_them_keep_a_long_run_alive(case, tmp_path):
    # LAMMPS's thermo lines: right-aligned columns, a space before the
    # newline. Printed every 1.2 s (longer than the second chute waits for
    # output before it looks at the time) for 6 s, past a --lammps-stall of
    # 2 s (the limit until the first thermo line is read): not stopped as stalled.
    script = tmp_path / "prints.sh"
    script.write_text('#!/bin/sh\necho "Step Time Atoms c_flowke "\n'
                      'for k in $(seq 5); do printf "   %8d   %10.5f    14135 3.314901e-06 \\n" $k 0.5; sleep 1.2; done\n')
    script.chmod(0o755)
    p = run(2, "chute", *case, "--engine", "lammps", "--lammps-command", script, "--lammps-stall", 2,
            "--out", tmp_path / "long", timeout=120)
    assert "no thermo line" not in p.stderr, described(p)
    assert p.returncode != 0 and "dump" in p.stderr.lower(), described(p)  # no dumps written: nothing to analyse


def test_sigterm_during_the_lammps_phase_stops_lammps(case, tmp_path):
    script = tmp_path / "runs.sh"
    script.write_text('#!/bin/sh\nwhile true; do echo "1 0.5 100 0.1"; sleep 0.2; done\n')
    script.chmod(0o755)
    chute = subprocess.Popen([program(2), "chute", *case, "--engine", "lammps", "--lammps-command", str(script),
                              "--out", str(tmp_path / "signalled")], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
    try:
        end = time.time() + 30
        while not still_running(script) and time.time() < end:
            time.sleep(0.1)
        time.sleep(1)
        chute.terminate()
        _, err = chute.communicate(timeout=60)
        time.sleep(0.5)
        assert chute.returncode == 143 and "during the LAMMPS phase" in err, err
        assert not still_running(script), "LAMMPS left running"
    finally:
        subprocess.run(["pkill", "-f", str(script)])


def test_more_ranks_than_cores_are_said(case, tmp_path):
    p = expect_ok(2, "chute", *case, "--engine", "lammps", "--ranks", 64, "--dry-run", "--out", tmp_path / "ranks")
    assert re.search("--ranks 64 on .* cores", p.stderr), described(p)


def test_the_dumped_contact_forces_balance_what_lammps_integrates(case, tmp_path):
    # On every flow particle, the dumped force less the dumped pair and wall
    # contacts is its weight m g along (sin theta, -cos theta) (pair
    # granular's single() takes the velocities of the step's end, half a step
    # after the force: a few per cent per particle at the paper's step); a
    # sign or a missing part would leave a friction force (about mu m g) over.
    d = tmp_path / "fb" / "lammps"
    s = dry_run(case, tmp_path / "fb")
    assert "compute         pairf all pair/local fx fy fz p1 p2 p3 p10 p11 p12 cutoff radius" in s, s
    assert " contacts\n" in s and "dump            walls flow custom" in s, s
    s = re.sub(r"run\s+\d+\n", "run             400\n", s, count=1)
    s = s.replace(" omegax omegay omegaz radius\n", " omegax omegay omegaz radius fx fy fz\n", 1)
    for dump in ("snap flow custom", "contacts all local", "walls flow custom"):
        s = re.sub("dump            %s \\d+" % dump, "dump            %s 200" % dump, s)
    (d / "in.balance").write_text(s)
    p = subprocess.run(["lmp", "-in", "in.balance", "-log", "log.balance"], cwd=d, capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stdout[-1000:] + p.stderr[-1000:]
    g, gx, gy = map(float, re.search(r"gravity (\S+) vector (\S+) (\S+) 0", s).groups())

    def table(path):
        lines = gzip.open(path, "rt").read().split("\n")
        at = next(k for k, l in enumerate(lines) if l.startswith(("ITEM: ATOMS", "ITEM: ENTRIES")))
        return lines[at].split()[2:], [list(map(float, l.split())) for l in lines[at + 1:] if l.strip()]
    step = sorted(int(p.split(".")[-2]) for p in glob.glob(f"{d}/dumps/contacts.*.gz"))[1]
    cols, rows = table(f"{d}/dumps/dump.{step}.gz")
    c = {n: k for k, n in enumerate(cols)}
    got = collections.defaultdict(lambda: [0.0, 0.0])
    names, pairs = table(f"{d}/dumps/contacts.{step}.gz")
    assert names[:2] == ["c_pairid[1]", "c_pairid[2]"] and len(pairs) > 10, (names, len(pairs))
    for r in pairs:
        for a in range(2):
            got[int(r[0])][a] += r[2 + a] + r[5 + a]
            got[int(r[1])][a] -= r[2 + a] + r[5 + a]
    for r in table(f"{d}/dumps/wall.{step}.gz")[1]:
        if r[1]:
            for a in range(2):
                got[int(r[0])][a] += r[2 + a]
    rho = 2500.0
    for r in rows:
        m = rho * 4.0 / 3.0 * math.pi * r[c["radius"]] ** 3
        rest = [r[c["fx"]] - got[int(r[c["id"]])][0], r[c["fy"]] - got[int(r[c["id"]])][1]]
        w = [m * g * gx, m * g * gy]
        off = math.hypot(rest[0] - w[0], rest[1] - w[1]) / (m * g)
        assert off < 0.2, (r[c["id"]], rest, w, off)


def test_two_mpi_ranks(case, tmp_path):
    out = tmp_path / "two"
    expect_ok(2, "chute", *case, "--engine", "lammps", "--ranks", 2, "--out", out, timeout=900)
    assert re.search("2 MPI|1 by 2|2 by 1", (out / "lammps" / "log.lammps").read_text())
    assert (out / "summary.json").stat().st_size > 0


def test_dry_run_writes_the_deck_only(case, tmp_path):
    out = tmp_path / "dry"
    p = expect_ok(2, "chute", *case, "--engine", "lammps", "--dry-run", "--out", out)
    assert (out / "lammps" / "in.chute").stat().st_size > 0 and (out / "lammps" / "case.data").stat().st_size > 0
    assert not (out / "summary.json").exists() and "lmp -in in.chute" in p.stdout


# --- The law as the deck writes it, on LAMMPS itself ------------------------------


def impact(work, deck, target, speed, timestep):
    """One head-on impact on LAMMPS with the deck's own pair_coeff and wall
    lines: the rebound speed over the impact speed of the moving sphere
    against a free sphere, a frozen one, or the wall."""
    lines = ["units si", "dimension 3", "boundary f f f", "atom_style sphere", "atom_modify map array",
             "comm_modify vel yes", "newton off", "region box block -0.02 0.02 -0.02 0.02 -0.02 0.02",
             "create_box 2 box", "create_atoms 1 single 0 0.0050025 0"]
    if target != "wall":
        lines.append("create_atoms %d single 0 0 0" % (1 if target == "free" else 2))
    lines += ["set group all diameter 0.005", "set group all density 2500", f"set atom 1 vy -{speed}",
              "pair_style granular"]
    lines += [l for l in deck.splitlines() if l.startswith("pair_coeff")]
    lines += ["neighbor 0.001 bin", "group flow type 1", "group base type 2", "fix integrate flow nve/sphere"]
    if target == "frozen":
        lines.append("fix frozen base freeze")
    if target == "wall":
        lines += [re.sub(r"yplane .* NULL", "yplane 0.0025 NULL", l) for l in deck.splitlines() if "wall/gran" in l]
    lines += [f"timestep {timestep}", "run 20000", f"variable e equal vy[1]/{speed}", 'print "RESTITUTION ${e}"']
    path = work / f"in.impact_{target}"
    path.write_text("\n".join(lines) + "\n")
    p = subprocess.run(["lmp", "-in", path.name, "-log", "none"], cwd=work, capture_output=True, text=True, timeout=300)
    m = re.search(r"^RESTITUTION (\S+)", p.stdout, re.M)
    assert m, p.stdout[-800:] + p.stderr[-800:]
    vy = float(m.group(1))
    # Against a free sphere the mover keeps (1 - e)/2 of its speed downwards: e = 1 + 2 vy/v.
    return 1.0 + 2.0 * vy if target == "free" else vy


@pytest.mark.parametrize("law,timestep", [("hertz", 1e-8), ("linear", 1e-7)])
@pytest.mark.parametrize("target,speed", [(t, v) for t in ("free", "frozen", "wall") for v in (0.05, 0.5)])
def test_lammps_with_the_decks_law_gives_the_restitution_asked(deck_of, tmp_path, law, timestep, target, speed):
    # e = 0.5 flow-flow against a free sphere, 0.7 flow-base against a frozen
    # one and against the wall (LAMMPS's damping tsuji given e itself gives
    # 0.616 for 0.5); the linear law as hooke, its collision time about 1e-4 s.
    deck = deck_of("--law", law, "--e-flow", 0.5, "--e-base", 0.7)
    want = 0.5 if target == "free" else 0.7
    assert abs(impact(tmp_path, deck, target, speed, timestep) - want) <= 0.002


@pytest.mark.parametrize("target,speed,engine_e", [("free", 0.5, 0.0280), ("free", 1.0, 0.0849),
                                                    ("frozen", 0.5, 0.1993), ("frozen", 1.0, 0.2645)])
def test_lammps_with_the_papers_printed_damping_gives_this_engines_restitution(deck_of, tmp_path, target, speed,
                                                                              engine_e):
    # --damping paper-literal: damping mass_velocity, -ln e / dt with the
    # run's dt = 1e-5 s, at a fine step (1e-8 s; this engine's numbers held by
    # MassVelocityDampingLammps in tests/core/engine/mass_velocity_damping_test.cpp),
    # far below e and rising with the speed. LAMMPS's wall/gran contact gives
    # more (0.320 and 0.382 for this engine's wall's 0.264 and 0.328, e = 0.7
    # at 0.5 and 1 m/s; with the restitution damping both give e, so the two
    # differ in the wall contact's stiffness: open, docs/paper-discrepancies.md):
    # not compared.
    deck = deck_of("--damping", "paper-literal", "--e-flow", 0.5, "--e-base", 0.7)
    assert "damping mass_velocity" in deck
    assert abs(impact(tmp_path, deck, target, speed, 1e-8) - engine_e) <= 0.003


# --- The deck's other forms, and what LAMMPS cannot take ----------------------------


def test_a_base_free_to_turn_is_held_by_setforce_under_nve_sphere(case, tmp_path):
    deck = dry_run(case, tmp_path / "spin", "--base-spin", "free")
    assert "fix             hold base setforce 0.0 0.0 0.0" in deck and "fix             spin base nve/sphere" in deck
    assert "freeze" not in deck


def test_the_linear_laws_tsuji_reach_is_its_own(case, tmp_path):
    # e >= 0.075 for the linear law, against Hertz's 0.114.
    assert "hooke" in dry_run(case, tmp_path / "low_linear", "--law", "linear", "--e-flow", 0.1)


def test_with_skin_0_lammps_lists_its_pairs_with_this_engines_skin(tmp_path):
    # A tenth of the largest diameter (the base's 2 d_p at Phi = 0.5: 1 mm), not of d_p.
    expect_ok(2, "base", "--type", "line", "--eps", 0.4, "--d", 0.01, "--out", tmp_path / "base_big.csv")
    out = tmp_path / "skin0"
    expect_ok(2, "chute", "--base", tmp_path / "base_big.csv", "--phi", 0.5, "--height", 6, "--settle-time", 0.2,
              "--time", 0.06, "--skin", 0, "--quiet", "--no-plots", "--engine", "lammps", "--dry-run", "--out", out)
    assert re.search(r"^neighbor +0\.001 bin", (out / "lammps" / "in.chute").read_text(), re.M)


@pytest.mark.parametrize("args,words", [
    (["--rolling-friction", "0.1", "--engine", "lammps", "--dry-run"], "rolling"),
    (["--e-flow", "0.1", "--engine", "lammps", "--dry-run"], "coeff_restitution"),
    (["--ranks", "2"], "--engine lammps"),
], ids=["rolling friction", "e below tsuji's reach", "ranks without lammps"])
def test_what_lammps_cannot_take_is_refused_before_settling(case, tmp_path, args, words):
    out = tmp_path / "x"
    p = run(2, "chute", *case, *args, "--out", out)
    assert p.returncode == 2 and words in p.stderr, described(p)
    assert not (out / "lammps" / "in.chute").exists()


@pytest.mark.parametrize("command,words", [("lmp -var bad", "LAMMPS failed"), ("no-such-lmp", "not found")],
                         ids=["fails", "missing"])
def test_a_lammps_that_fails_or_is_missing_is_said_and_nothing_analysed(case, tmp_path, command, words):
    out = tmp_path / "bad"
    p = run(2, "chute", *case, "--engine", "lammps", "--lammps-command", command, "--out", out)
    assert p.returncode == 1 and words in p.stderr, described(p)
    assert not (out / "summary.json").exists()
