"""`analyze`: the snapshots of a chute run analysed again give the run's
own measurements within the statistical errors they report (same window,
coarser sampling); its outputs and keys; bad input refused with nothing
written; a foreign base refused; no command replaces another's files."""
import hashlib
import json
import math
import os
import shutil

import pytest

from conftest import FIXTURES, expect_error, expect_ok


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """A small 2D flow to a steady state, snapshots every 0.02 s; (folder, base, summary)."""
    work = tmp_path_factory.mktemp("analyze")
    base = work / "base.csv"
    expect_ok(2, "base", "--type", "line", "--eps", 0.4, "--out", base)
    expect_ok(2, "chute", "--base", base, "--phi", 1, "--height", 10, "--time", 6, "--snapshot-interval", 0.02,
              "--checkpoint-interval", 0, "--out", work / "run", "--quiet", "--no-plots")
    summary = json.load(open(work / "run" / "summary.json"))
    assert summary["steady"], summary["flow_state"]
    return work / "run", base, summary


@pytest.fixture(scope="module")
def analysed(run, tmp_path_factory):
    """The run's snapshots analysed over its own window."""
    folder, base, s = run
    out = tmp_path_factory.mktemp("an") / "an"
    w = s["measure_window"]
    expect_ok(2, "analyze", "--dump", folder / "chute.pvd", "--base", base, "--tilt-time", repr(s["tilt_time"]),
              "--window", "%r,%r" % (w[0], w[1]), "--out", out, "--quiet", "--no-plots")
    return out, json.load(open(out / "summary.json"))


def test_the_runs_snapshots_give_its_measures_within_their_errors(run, analysed):
    folder, _, a = run
    out, b = analysed
    assert b["steady"] and b["analyzed"]["format"] == "vtk", b["analyzed"]
    assert b["sampled_every"] > 2 * a["sampled_every"]
    assert b["n_flow"] == a["n_flow"]
    assert b["files"] == ["summary.json", "profile.csv", "timeseries.csv", "base.csv", "base.vtp"]  # 2D, --no-plots
    for k in ("ratio", "v_xb", "v_xs"):
        ea, eb = a[k + "_error"], b[k + "_error"]
        assert ea > 0 and eb > 0 and abs(a[k] - b[k]) <= 3 * math.hypot(ea, eb), (k, a[k], b[k], ea, eb)
    assert abs(a["flow_height"] - b["flow_height"]) <= 0.5 * a["inputs"]["dp"]
    for f in ("summary.json", "profile.csv", "timeseries.csv"):
        assert (out / f).stat().st_size > 0


def test_the_base_as_analysed_is_kept_beside_the_results(run, analysed):
    rows = lambda p: [line for line in open(p) if not line.startswith("#")]
    assert len(rows(analysed[0] / "base.csv")) > 5 and rows(run[0] / "base.csv") == rows(analysed[0] / "base.csv")


def test_snapshots_without_contacts_give_the_kinetic_stress_only(run, analysed):
    # mu and I, of the whole stress, are not given (the kinetic part's would read as them).
    a, b = run[2]["rheology"], analysed[1]["rheology"]
    assert a["stress"] == "kinetic and contact" and b["stress"].startswith("kinetic only")
    assert a["mu_bulk"] > 0.1 and a["inertial_number_bulk"] > 0
    assert b["mu_bulk"] is None and b["inertial_number_bulk"] is None


def test_the_steady_state_search_runs_on_the_snapshots(run, tmp_path):
    folder, base, s = run
    p = expect_ok(2, "analyze", "--dump", folder / "chute.pvd", "--base", base, "--tilt-time", repr(s["tilt_time"]),
                  "--out", tmp_path / "an2", "--quiet", "--no-plots")
    assert any(line.startswith("flow: ") for line in p.stdout.splitlines())


def bad_inputs(folder, base, tmp_path):
    return [
        (2, "--dump", ["--base", base]),
        (2, "no file matches", ["--dump", tmp_path / "nothing.*", "--base", base]),
        (2, ".pvd", ["--dump", str(folder / "snapshots" / "chute_00000*.vtp"), "--base", base]),
        (3, "vx vy vz", ["--dump", os.path.join(FIXTURES, "poured_pour_frames.dump"), "--base",
                         os.path.join(FIXTURES, "poured_z.data")]),
        (2, "--window", ["--dump", folder / "chute.pvd", "--base", base, "--window", "5"]),
    ]


@pytest.mark.parametrize("case", range(5), ids=["no --dump", "nothing matches", "no .pvd", "no velocities",
                                                "bad --window"])
def test_bad_input_is_refused_with_nothing_written(run, tmp_path, case):
    folder, base, _ = run
    dim, words, args = bad_inputs(folder, base, tmp_path)[case]
    expect_error(dim, words, "analyze", *args, "--out", tmp_path / "bad")
    assert not (tmp_path / "bad" / "summary.json").exists()


def test_a_window_past_the_snapshots_is_refused(run, tmp_path):
    folder, base, s = run
    expect_error(2, "reaches outside the snapshots", "analyze", "--dump", folder / "chute.pvd", "--base", base,
                 "--tilt-time", repr(s["tilt_time"]), "--window", "%r,%r" % (s["tilt_time"], s["simulated_time"] + 1.0),
                 "--out", tmp_path / "w", "--quiet", "--no-plots")
    assert not (tmp_path / "w" / "summary.json").exists()


def test_a_window_over_the_transient_is_averaged_but_not_called_steady(run, tmp_path):
    folder, base, s = run
    expect_ok(2, "analyze", "--dump", folder / "chute.pvd", "--base", base, "--tilt-time", repr(s["tilt_time"]),
              "--window", "%r,%r" % (s["tilt_time"], s["tilt_time"] + 0.6), "--out", tmp_path / "w", "--quiet",
              "--no-plots")
    j = json.load(open(tmp_path / "w" / "summary.json"))
    assert j["flow_state"] == "forced window, not steady" and j["steady"] is False and j["ratio"] is None


def test_snapshots_that_end_inside_the_measurement_window_are_not_averaged(run, tmp_path):
    # The search finds the flow steady, but the window (1000 tu, 22.6 s) runs
    # past the last snapshot: the run is reported as the last state, not averaged.
    folder, base, s = run
    p = expect_ok(2, "analyze", "--dump", folder / "chute.pvd", "--base", base, "--tilt-time", repr(s["tilt_time"]),
                  "--measure-window", 1000, "--out", tmp_path / "w", "--quiet", "--no-plots")
    j = json.load(open(tmp_path / "w" / "summary.json"))
    assert [w for w in j["warnings"] if "into the measurement window of 22.5" in w and w.endswith("not averaged")], j
    assert "not averaged" in p.stderr
    assert j["steady"] is False and j["flow_state"] in ("accelerating", "unsteady"), j["flow_state"]
    for k in ("ratio", "v_xb", "v_xs", "flow_height", "flow_rate", "measure_window"):
        assert j[k] is None, k
    last = j["last_state"]
    assert 0 < last["v_xb"] < last["v_xs"] and math.isclose(last["ratio"], last["v_xb"] / last["v_xs"], rel_tol=1e-12)
    assert (tmp_path / "w" / "profile.csv").stat().st_size > 0


def test_a_base_shifted_down_is_refused(run, tmp_path):
    # It gave a ratio of 0; another box: tests/python/test_cli_lammps.py, with dumps that state their box.
    folder, _, _ = run
    lines = []
    for line in open(folder / "base.csv").read().splitlines():
        if line.startswith("# wall "):
            line = "# wall %r" % (float(line.split()[2]) - 0.05)
        elif line and not line.startswith("#") and not line.startswith("x"):
            f = line.split(",")
            f[1] = repr(float(f[1]) - 0.05)
            line = ",".join(f)
        lines.append(line)
    (tmp_path / "shifted.csv").write_text("\n".join(lines) + "\n")
    expect_error(2, "is not under this flow", "analyze", "--dump", folder / "chute.pvd", "--base",
                 tmp_path / "shifted.csv", "--out", tmp_path / "shifted", "--quiet", "--no-plots")
    assert not (tmp_path / "shifted" / "summary.json").exists()


def digest(folder):
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            if f != ".lock":
                p = os.path.join(root, f)
                out[os.path.relpath(p, folder)] = hashlib.md5(open(p, "rb").read()).hexdigest()
    return out


def test_analyze_never_replaces_a_chute_runs_files(run, tmp_path):
    folder, _, _ = run
    before = digest(folder)
    expect_error(2, "output folder of 'chute'", "analyze", "--dump", folder / "chute.pvd", "--base",
                 folder / "base.csv", "--out", folder, "--quiet")
    assert digest(folder) == before
    # A run written before manifests is known by its files.
    old = tmp_path / "run_old"
    shutil.copytree(folder, old)
    os.remove(old / "manifest.json")
    expect_error(2, "by its files", "analyze", "--dump", old / "chute.pvd", "--base", old / "base.csv", "--out", old,
                 "--quiet")
    assert (old / "checkpoint.bin").stat().st_size > 0 and (old / "snapshots").is_dir()


def test_chute_never_writes_into_an_analysis(run, tmp_path):
    folder, base, s = run
    an = tmp_path / "an"
    w = s["measure_window"]
    expect_ok(2, "analyze", "--dump", folder / "chute.pvd", "--base", base, "--tilt-time", repr(s["tilt_time"]),
              "--window", "%r,%r" % (w[0], w[1]), "--out", an, "--quiet", "--no-plots")
    expect_error(2, "output folder of 'analyze'", "chute", "--height", 5, "--time", 0.1, "--out", an, "--quiet")
    assert not (an / "checkpoint.bin").exists()
    # The snapshots analysed from inside the analysis folder itself are not removed by it.
    shutil.copytree(folder / "snapshots", an / "snapshots")
    shutil.copy(folder / "chute.pvd", an / "chute.pvd")
    expect_ok(2, "analyze", "--dump", an / "chute.pvd", "--base", an / "base.csv", "--out", an, "--quiet", "--no-plots")
    assert (an / "chute.pvd").stat().st_size > 0 and (an / "snapshots").is_dir()
    assert "earlier analysis: replaced" in (an / "summary.json").read_text()
