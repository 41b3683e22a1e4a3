"""`chute` on the command line: a tiny run writes every output with
consistent contents; the candidate causes of docs/paper-discrepancies.md
and the protocols as options; --print-config round-trips through --config;
bases from other codes' files; sizes checked before a run; signals, locks,
restarts and damaged or old checkpoints; bad input exits 2 with a clear
message and writes nothing; blow-ups and --retry-dt; the rheology of an
accelerating flow; the contact laws; the last message and the time-step
warning."""
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import time

import pytest

from conftest import FIXTURES, described, expect_error, expect_ok, program, run

CHECKPOINTS = os.path.join(os.path.dirname(__file__), "..", "data", "checkpoints")

# A tiny run: 3 d_p of flow over the built-in base, windows of a few sqrt(d_p/g).
TINY = ["--settle-time", "0.1", "--settle-tolerance", "1e-3", "--time", "0.15", "--steady-window", "2",
        "--measure-window", "1", "--sample-interval", "0.5", "--snapshot-interval", "0.05",
        "--checkpoint-interval", "0.05", "--quiet"]


def tiny(time=None):
    """TINY, with another --time."""
    if time is None:
        return list(TINY)
    t = list(TINY)
    t[t.index("--time") + 1] = str(time)
    return t


def summary(folder):
    return json.load(open(os.path.join(folder, "summary.json")))


def rows(path):
    return list(csv.DictReader(open(path)))


def print_config(dim, *args, timeout=600):
    return expect_ok(dim, "chute", *args, "--print-config", timeout=timeout).stdout.splitlines()


@pytest.fixture(scope="module", params=[2, 3], ids=["2D", "3D"])
def tiny_run(request, tmp_path_factory):
    dim = request.param
    out = tmp_path_factory.mktemp(f"run{dim}") / "out"
    expect_ok(dim, "chute", "--height", 3, *TINY, "--out", out)
    return dim, out


# --- A tiny run's outputs ---------------------------------------------------


def test_every_output_is_written(tiny_run):
    dim, out = tiny_run
    names = ["summary.json", "profile.csv", "timeseries.csv", "chute.pvd", "checkpoint.bin", "base.csv"]
    if shutil.which("gnuplot"):
        names += ["velocity_profile.svg", "energy.svg"]
    missing = [f for f in names if not (out / f).is_file() or (out / f).stat().st_size == 0]
    assert not missing, missing


@pytest.mark.skipif(not shutil.which("gnuplot"), reason="gnuplot is not installed")
def test_plots_name_columns_the_files_have_and_gnuplot_runs_without_warning(tiny_run, tmp_path):
    dim, out = tiny_run
    script = (out / "plots.gp").read_text()
    names = set(re.findall(r"column\('(\w+)'\)|using '(\w+)'|:'(\w+)'", script))
    names = {n for group in names for n in group if n}
    header = set((out / "profile.csv").read_text().splitlines()[0].split(",")) | \
        set((out / "timeseries.csv").read_text().splitlines()[0].split(","))
    assert names and not names - header, names - header
    for f in ["plots.gp", "profile.csv", "timeseries.csv"]:
        shutil.copy(out / f, tmp_path / f)
    p = subprocess.run(["gnuplot", "plots.gp"], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0 and not p.stderr.strip(), p.stderr


def test_the_outputs_agree_with_one_another(tiny_run):
    dim, out = tiny_run
    s = summary(out)
    for k in ["inputs", "Ra", "Rp", "predicted_class", "steady", "flow_state", "v_xb", "v_xs", "ratio",
              "flow_height", "flow_rate", "run_time", "particle_steps_per_second", "n_flow", "order_parameter"]:
        assert k in s, k
    assert s["dim"] == dim
    assert s["predicted_class"] in ("slip", "transition", "non-slip")
    assert s["flow_state"] in ("steady", "accelerating", "unsteady", "arrested")
    assert (s["v_xb"] is None) == (not s["steady"])
    ts = rows(out / "timeseries.csv")
    assert abs(float(ts[-1]["time_s"]) - s["simulated_time"]) < 1e-9, "the time series ends at the summary's time"
    assert ts[0]["phase"] == "settling"
    prof = rows(out / "profile.csv")
    assert len(prof) > 10 and ("psi6" if dim == 2 else "q6") in prof[0]
    assert max(float(r["phi"]) for r in prof) > 0.1
    files = re.findall(r'file="([^"]+)"', (out / "chute.pvd").read_text())
    assert len(files) >= 2 and all((out / f).exists() for f in files)
    assert not [f for f in os.listdir(out) if ".tmp" in f], "temporary files left"
    # The instantaneous v_xb, v_xs and ratio of every sample after the tilt (nan before).
    for r in ts:
        b, v, q = float(r["v_xb"]), float(r["v_xs"]), float(r["ratio"])
        if r["phase"] == "settling":
            assert math.isnan(b) and math.isnan(v) and math.isnan(q), r
        elif r["phase"] in ("flowing", "measuring"):
            assert not math.isnan(b) and not math.isnan(v), r
            assert abs(q - (b / v if v else 0.0)) <= 1e-9 * max(1.0, abs(q)), r
    assert [e["after_tilt_s"] for e in s["ratio_after_tilt"]] == [1, 2, 3, 4, 6]
    assert all(e["ratio"] is None for e in s["ratio_after_tilt"]), "the run ends 0.15 s after the tilt"
    assert s["inputs"]["damping"] == "restitution" and s["inputs"]["base_spin"] == "fixed", s["inputs"]
    assert s["format_version"] == 2, s.get("format_version")


def test_the_restitution_the_contact_table_gives_is_measured(tiny_run):
    # e at 0.01 and 0.1 m/s; at 1 m/s the paper's dt resolves a collision in
    # 4.5 steps: 0.61 flow-flow (docs/engine.md).
    m = summary(tiny_run[1])["restitution_measured"]
    assert m["speeds_m_s"] == [0.01, 0.1, 1.0], m
    assert all(abs(e[k] - 0.5) < 0.05 for e in (m["flow_flow"], m["flow_base"]) for k in (0, 1)), m
    assert all(abs(e[2] - 0.5) < 0.15 for e in (m["flow_flow"], m["flow_base"])), m


def test_restart_from_the_final_checkpoint_into_another_folder(tiny_run, tmp_path):
    dim, out = tiny_run
    if dim == 3:
        pytest.skip("the 2D run's restart stands for both")
    expect_ok(2, "chute", "--restart", out, "--out", tmp_path / "re", "--quiet")
    a, b = summary(out), summary(tmp_path / "re")
    assert a["simulated_time"] == b["simulated_time"] and a["last_state"] == b["last_state"]
    assert (tmp_path / "re" / "chute.pvd").stat().st_size > 0


def test_a_restart_refuses_a_setting_it_would_ignore(tiny_run, tmp_path):
    dim, out = tiny_run
    expect_error(dim, "--theta cannot be given with --restart", "chute", "--restart", out, "--theta", 40,
                 "--out", tmp_path / "re", "--quiet")
    assert not (tmp_path / "re").exists()


# --- The candidate causes and the protocols -----------------------------------


def test_paper_literal_damping_and_a_free_base_are_recorded_and_measured(tmp_path):
    out = tmp_path / "candidates"
    p = expect_ok(2, "chute", "--height", 3, *tiny(1.1), "--damping", "paper-literal", "--base-spin", "free",
                  "--out", out, "--no-plots")
    assert re.search("paper-literal.*restitution measured", p.stderr), described(p)
    s = summary(out)
    assert s["inputs"]["damping"] == "paper-literal" and s["inputs"]["base_spin"] == "free", s["inputs"]
    m = s["restitution_measured"]
    assert m["flow_flow"][0] == 0.0 and m["flow_base"][0] == 0.0, m  # overdamped at 0.01 m/s and dt = 1e-5 s
    one = s["ratio_after_tilt"][0]
    assert one["after_tilt_s"] == 1 and one["ratio"] is not None and s["ratio_after_tilt"][1]["ratio"] is None, one
    same = [r for r in rows(out / "timeseries.csv") if abs(float(r["time_s"]) - one["time_s"]) < 1e-9]
    assert len(same) == 1 and abs(float(same[0]["ratio"]) - one["ratio"]) < 1e-9, (same, one)
    assert abs(one["time_s"] - s["tilt_time"] - 1.0) <= s["sampled_every"], one


def test_protocol_paper_frees_the_base_and_changes_nothing_else():
    paper = print_config(2, "--height", 3, *TINY, "--protocol", "paper")
    fixed = print_config(2, "--height", 3, *TINY, "--protocol", "paper", "--base-spin", "fixed")
    none = print_config(2, "--height", 3, *TINY)
    assert "base-spin = free" in paper and "base-spin = fixed" in fixed and "base-spin = fixed" in none
    assert [l for l in paper if not l.startswith("base-spin")] == [l for l in none if not l.startswith("base-spin")]


def test_an_unknown_protocol_names_those_there_are(tmp_path):
    expect_error(2, "expected one of default, paper", "chute", "--height", 3, *TINY, "--protocol", "nope",
                 "--out", tmp_path / "bad")
    assert not (tmp_path / "bad").exists()


# --- Configuration and bases ----------------------------------------------------


def test_print_config_round_trips_through_config(tmp_path):
    cfg = expect_ok(2, "chute", "--height", 3, *TINY, "--theta", 27, "--mu-base", 0.3, "--print-config").stdout
    (tmp_path / "cfg").write_text(cfg)
    again = expect_ok(2, "chute", "--config", tmp_path / "cfg", "--print-config").stdout
    assert again == cfg and "theta = 27" in cfg and "skin = 0.3" in cfg.splitlines()


def test_a_lammps_dump_base_keeps_its_reading_options_in_the_configuration():
    lines = print_config(3, "--base", os.path.join(FIXTURES, "poured_with_flow_z.dump"), "--types", 1,
                         "--vertical", "z", "--phi", 1)
    assert "types = 1" in lines and "vertical = z" in lines


def test_a_2d_run_over_a_lammps_data_file(tmp_path):
    p = expect_ok(2, "chute", "--base", os.path.join(FIXTURES, "line2d.data"), "--phi", 1, "--height", 3, *TINY,
                  "--out", tmp_path / "lmp2d", "--no-plots")
    assert "R_a = 0.7," in p.stdout and "read as lammps-data" in p.stderr, described(p)
    assert (tmp_path / "lmp2d" / "summary.json").stat().st_size > 0


def test_what_needs_no_base_is_said_before_a_base_is_poured():
    p = run(3, "chute", "--set", 4, "--hb", 1.4, timeout=10)
    assert p.returncode == 2 and "--out DIR is required" in p.stderr, described(p)
    lines = print_config(3, "--set", 4, "--hb", 1.4, "--pour-mu", 0, timeout=10)  # at once: nothing poured
    assert "hb = 1.4" in lines and "pour-mu = 0" in lines


@pytest.mark.parametrize("args,words", [
    (["--height", "1e9"], "--max-particles"),
    (["--dt", "1e-12"], "--max-steps"),
    (["--base-type", "hex", "--length", "1e9"], "check the values"),
], ids=["height", "dt", "length"])
def test_sizes_are_checked_before_anything_runs(tmp_path, args, words):
    p = run(3, "chute", *args, "--out", tmp_path / "huge", timeout=60)
    assert p.returncode == 2 and words in p.stderr, described(p)
    assert not (tmp_path / "huge" / "summary.json").exists()


def test_presets_are_overridden_by_the_options_given():
    set4 = print_config(3, "--set", 4, "--hb", 1.4)
    assert {"base-type = poured", "hb = 1.4", "theta = 30", "phi = 1"} <= set(set4), set4
    set11 = print_config(2, "--set", 11, "--phi", 2, "--eps", 0.8)
    assert {"base-type = line", "phi = 2", "eps = 0.8", "theta = 25"} <= set(set11), set11


def test_a_generated_base_runs(tmp_path):
    p = expect_ok(2, "chute", "--base-type", "line", "--eps", 0.4, "--height", 3, *TINY, "--out", tmp_path / "gen")
    assert (tmp_path / "gen" / "summary.json").exists() and "line" in p.stdout


@pytest.fixture(scope="module")
def poured_run(tmp_path_factory):
    """A chute on a poured base, beside the base `base` pours of the same
    recipe (the run's --threads 2 notwithstanding: that the pour runs on one
    thread whatever the caller set is
    BaseGenerators.PouredBaseIsPouredOnOneThreadWhateverTheCallerSet; a base
    this small would get one thread anyway)."""
    work = tmp_path_factory.mktemp("pour")
    recipe = ["--hb", 1.4, "--base-seed", 3]
    expect_ok(3, "base", "--type", "poured", *recipe, "--box-x", 0.03, "--box-z", 0.02, "--out", work / "poured.csv")
    report = expect_ok(3, "base", "--type", "poured", *recipe, "--box-x", 0.03, "--box-z", 0.02, "--json").stdout
    expect_ok(3, "chute", "--base-type", "poured", *recipe, "--length", 6, "--width", 4, "--threads", 2,
              "--height", 3, *TINY, "--no-plots", "--out", work / "run")
    return work, json.loads(report)


def test_chute_writes_the_poured_base_that_base_pours(poured_run):
    work, _ = poured_run

    def particles(path):
        lines = [l for l in open(path) if not l.startswith("#")]
        assert len(lines) > 10, (path, len(lines))
        return lines
    assert particles(work / "poured.csv") == particles(work / "run" / "base.csv")


def test_the_summary_describes_its_base_as_base_json_does(poured_run):
    work, b = poured_run
    s = summary(work / "run")["base"]
    assert abs(s["d"] - b["d"]) < 1e-15, (s, b["d"])
    assert abs(s["Hb_over_d"] - b["Hb_over_d"]) < 1e-12 and s["Hb_over_d"] > 0.5, (s, b["Hb_over_d"])
    assert len(s["eta"]) == len(b["eta"]) >= 1 and all(abs(x - y) < 1e-12 for x, y in zip(s["eta"], b["eta"]))
    assert s["open_fraction"] == b["open_fraction"] and len(s["open_fraction"]) == len(s["eta"]), (s, b)
    assert all(0 <= f <= 1 for f in s["open_fraction"]), s
    tops = [l["open_fraction"] for l in b["roughness"]["layers"] if l["kind"] == "particles"]
    assert b["open_fraction"] == tops, (b["open_fraction"], tops)


def test_a_staggered_base_keeps_its_own_critical_model_through_a_restart(tmp_path):
    report = json.loads(expect_ok(2, "base", "--type", "staggered", "--delta", 1.2, "--json").stdout)
    expect_ok(2, "chute", "--base-type", "staggered", "--delta", 1.2, "--height", 3, *TINY, "--no-plots",
              "--out", tmp_path / "stag")
    expect_ok(2, "chute", "--restart", tmp_path / "stag", "--out", tmp_path / "stag2", "--quiet", "--no-plots")
    how = report["roughness"]
    for folder in ["stag", "stag2"]:
        j = summary(tmp_path / folder)
        assert j["critical"]["model"] == "staggered", j["critical"]
        assert abs(j["Ra"] - report["Ra"]) < 1e-12, (folder, j["Ra"], report["Ra"])
        # The summary says how R_a was read, as the base report does.
        assert (j["Ra_convention"], j["Ra_substrate"]) == (how["convention"], how["substrate"]) == ("geometric", "flat")


def test_a_trapping_base_is_warned_about_by_the_run_and_its_restart(tmp_path):
    p = expect_ok(2, "chute", "--base-type", "line", "--eps", 1, "--height", 3, *TINY, "--no-plots",
                  "--out", tmp_path / "trap")
    q = expect_ok(2, "chute", "--restart", tmp_path / "trap", "--out", tmp_path / "trap2", "--quiet", "--no-plots")
    assert "trapped" in p.stderr and "trapped" in q.stderr, (p.stderr, q.stderr)


# --- Signals, locks, checkpoints ----------------------------------------------

SIG = ["--height", 3, "--settle-time", 0.1, "--settle-tolerance", "1e-3", "--time", 3, "--snapshot-interval", 0,
       "--checkpoint-interval", 100, "--quiet", "--no-plots"]


def wait_for(path, seconds=5.0):
    end = time.time() + seconds
    while not os.path.exists(path) and time.time() < end:
        time.sleep(0.05)


@pytest.fixture(scope="module")
def unbroken(tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "out"
    expect_ok(2, "chute", *SIG, "--out", out)
    return out


@pytest.mark.parametrize("sig,rc", [(signal.SIGTERM, 143), (signal.SIGINT, 130)], ids=["SIGTERM", "SIGINT"])
def test_a_signal_writes_the_checkpoint_and_the_restart_ends_as_the_unbroken_run(tmp_path, unbroken, sig, rc):
    out = tmp_path / "sig"
    proc = subprocess.Popen([program(2), "chute", *map(str, SIG), "--out", str(out)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    wait_for(out / ".lock")
    time.sleep(0.5)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == rc and "--restart" in err and (out / "checkpoint.bin").stat().st_size > 0, err
    expect_ok(2, "chute", "--restart", out, "--quiet", "--no-plots")
    assert (out / "summary.json").stat().st_size > 0
    assert (out / "profile.csv").read_bytes() == (unbroken / "profile.csv").read_bytes()


def test_a_second_run_into_a_busy_folder_is_refused(tmp_path):
    out = tmp_path / "locked"
    first = subprocess.Popen([program(2), "chute", "--height", "3", "--settle-time", "0.1", "--settle-tolerance",
                              "1e-3", "--time", "1.5", "--snapshot-interval", "0", "--quiet", "--out", str(out)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wait_for(out / ".lock")
    p = run(2, "chute", "--height", 3, *TINY, "--out", out)
    first.wait(timeout=120)
    assert p.returncode == 2 and "in use by another run" in p.stderr, described(p)
    assert not (out / ".lock").exists(), "the lock goes with the first run"


def test_a_killed_run_restarts_to_the_unbroken_runs_profile(tmp_path):
    kill = ["--height", 6, "--settle-time", 0.3, "--settle-tolerance", "1e-3", "--time", 1.0, "--steady-window", 4,
            "--measure-window", 4, "--sample-interval", 0.5, "--snapshot-interval", 0, "--checkpoint-interval", 0.05,
            "--no-plots", "--quiet"]
    expect_ok(2, "chute", *kill, "--out", tmp_path / "whole")
    out = tmp_path / "killed"
    proc = subprocess.Popen([program(2), "chute", *map(str, kill), "--out", str(out)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    end = time.time() + 10
    while not ((out / "checkpoint.bin").exists() and (out / "checkpoint.bin").stat().st_size > 0) and time.time() < end:
        time.sleep(0.05)
    time.sleep(0.3)
    proc.kill()
    proc.wait()
    assert not (out / "summary.json").exists(), "the run ended before it was killed"
    expect_ok(2, "chute", "--restart", out, "--quiet", "--no-plots")
    assert (out / "profile.csv").read_bytes() == (tmp_path / "whole" / "profile.csv").read_bytes()


@pytest.mark.parametrize("damage,words", [
    (lambda b: b[:200], "truncated"),
    (lambda b: b[:100] + bytes([0x55]) + b[101:], "checksum"),
    (lambda b: b"garbage\n", "not a checkpoint"),
], ids=["truncated", "corrupt", "garbage"])
def test_a_damaged_checkpoint_is_refused(tmp_path, tiny_run, damage, words):
    dim, out = tiny_run
    (tmp_path / "checkpoint.bin").write_bytes(damage((out / "checkpoint.bin").read_bytes()))
    p = run(dim, "chute", "--restart", tmp_path, "--quiet")
    assert p.returncode == 2 and words in p.stderr, described(p)


def restart_old(tmp_path, name):
    """Restarts a kept checkpoint of an older format (tests/data/checkpoints/README.md)."""
    folder = tmp_path / name
    folder.mkdir()
    shutil.copy(os.path.join(CHECKPOINTS, name, "checkpoint.bin"), folder)
    expect_ok(2, "chute", "--restart", folder, "--quiet", "--no-plots")
    return folder


def test_a_format_5_checkpoint_restarts_with_its_skin_rule(tmp_path):
    # Saved inside the measurement window the run is accepted in, before the
    # window's v_xb_layer series was saved: the error of v_xb_layer, whose
    # series is incomplete, is null, not a number from the part after the restart.
    j = summary(restart_old(tmp_path, "v5_2d_measuring"))
    assert j["flow_state"] == "steady" and j["v_xb_error"] > 0 and j["v_xb_layer"] > 0, j
    assert j["v_xb_layer_error"] is None and j["ratio_layer_error"] is None and j["inputs"]["skin_dp"] == 0, j


def test_a_format_7_checkpoint_restarts_with_the_new_settings_defaults(tmp_path):
    # The configuration without the base's spin and the damping form,
    # time-series rows without their instantaneous velocities.
    folder = restart_old(tmp_path, "v7_2d_measuring")
    j = summary(folder)
    assert j["flow_state"] == "steady" and abs(j["ratio"] - 0.10945) < 5e-5, j["ratio"]
    assert j["inputs"]["damping"] == "restitution" and j["inputs"]["base_spin"] == "fixed", j["inputs"]
    after = [r for r in rows(folder / "timeseries.csv") if r["phase"] != "settling"]
    saved = [r for r in after if float(r["time_s"]) <= 3.0118]
    assert saved and all(r["v_xb"] == "nan" for r in saved), saved[-1]
    assert all(r["v_xb"] != "nan" for r in after if float(r["time_s"]) > 3.0118)


def test_a_format_8_checkpoint_restarts_to_the_unbroken_runs_ratio(tmp_path):
    # The configuration as the struct's bytes (format 9 writes key = value text).
    j = summary(restart_old(tmp_path, "v8_2d_measuring"))
    assert j["flow_state"] == "steady" and abs(j["ratio"] - 0.10945) < 5e-5, j["ratio"]
    assert j["inputs"]["dt"] == 1e-5 and j["inputs"]["base_spin"] == "fixed" and j["inputs"]["law"] == "hertz"


@pytest.mark.parametrize("version", [4, 10])
def test_a_checkpoint_of_an_unknown_format_is_refused_with_the_range_read(tmp_path, version):
    # The version is the uint32 after the 8-byte magic.
    b = bytearray(open(os.path.join(CHECKPOINTS, "v5_2d_measuring", "checkpoint.bin"), "rb").read())
    b[8] = version
    (tmp_path / "checkpoint.bin").write_bytes(bytes(b))
    p = run(2, "chute", "--restart", tmp_path, "--quiet")
    assert p.returncode == 2, described(p)
    assert f"checkpoint format version {version}, this program reads versions 5 to 9" in p.stderr, described(p)


# --- Bad input: exit 2, the option named, nothing written ---------------------


@pytest.mark.parametrize("dim,words,args", [
    (2, "--theta", ["--height", 3, "--theta", 0]),
    (3, "--theta", ["--height", 3, "--theta", 90]),
    (2, "--theta", ["--height", 3, "--theta", -5]),
    (3, "--phi", ["--height", 3, "--phi", 0]),
    (2, "--phi", ["--height", 3, "--phi", -1]),
    (2, "wider than the box", ["--height", 3, "--length", 10]),
    (3, "wider than the box", ["--height", 3, "--width", 5]),
    (2, "cannot hold one flow particle", ["--height", 0.01]),
    (2, "unrecognised", ["--height", 3, "--no-such-option", 1]),
    (2, "3D set", ["--set", 4]),
    (3, "no such", ["--set", 12]),
    (2, "not both", ["--base", "none.csv", "--base-type", "line"]),
    (2, "--law linear", ["--stiffness", "1e5"]),
    (2, "give one", ["--law", "linear", "--stiffness", "1e5", "--collision-time", "1e-4"]),
    (2, "--law", ["--law", "hooke"]),
    (2, "--engine: expected dem | lammps", ["--engine", "lmp"]),
    (2, "--ranks is for --engine lammps", ["--ranks", 2]),
    (3, "--dry-run is for --engine lammps", ["--dry-run"]),
    (2, "--dump-interval is for --engine lammps", ["--dump-interval", 0.1]),
    (2, "--ranks must be at least 1", ["--engine", "lammps", "--ranks", 0]),
    (2, "--lammps-stall must be positive", ["--engine", "lammps", "--lammps-stall", 0]),
    (2, "--lammps-damping: expected tsuji | coeff_restitution", ["--engine", "lammps", "--lammps-damping", "x"]),
    (2, "leave --lammps-damping out", ["--engine", "lammps", "--damping", "paper-literal", "--lammps-damping", "tsuji"]),
], ids=["theta 0", "theta 90", "theta -5", "phi 0", "phi -1", "base wider (2D)", "base wider (3D)",
        "height holds no particle", "unknown option", "3D set in 2D", "unknown set", "base and base-type",
        "stiffness without linear", "stiffness and collision time", "unknown law", "unknown engine",
        "ranks on this engine", "dry run on this engine", "dumps on this engine", "no rank", "no stall time",
        "unknown lammps damping", "lammps damping with the paper's damping"])
def test_bad_input_is_refused_and_nothing_written(tmp_path, dim, words, args):
    out = tmp_path / "never"
    p = run(dim, "chute", *TINY, *args, "--out", out)
    assert p.returncode == 2 and words in p.stderr, described(p)
    assert not out.exists(), "output directory written"


def test_a_missing_base_file_is_an_io_error_and_nothing_is_written(tmp_path):
    out = tmp_path / "never"
    p = run(2, "chute", "--base", tmp_path / "none.csv", "--out", out, "--quiet")
    assert p.returncode == 1 and "cannot open" in p.stderr and not out.exists(), described(p)


# --- Blow-ups -----------------------------------------------------------------


def test_a_blow_up_exits_1_naming_the_step_without_a_summary(tmp_path):
    p = run(2, "chute", "--height", 3, *TINY, "--no-plots", "--dt", "4e-5", "--out", tmp_path / "blow")
    assert p.returncode == 1 and "blow-up at step" in p.stderr, described(p)
    assert not (tmp_path / "blow" / "summary.json").exists()


def test_a_new_run_in_an_old_runs_folder_removes_the_old_outputs_first(tmp_path):
    # A failed run must not leave the old summary beside its own files.
    out = tmp_path / "stale"
    expect_ok(2, "chute", "--height", 3, *TINY, "--no-plots", "--out", out)
    p = run(2, "chute", "--height", 3, *TINY, "--no-plots", "--dt", "4e-5", "--out", out)
    assert p.returncode == 1, described(p)
    assert not [f for f in ["summary.json", "profile.csv", "checkpoint.bin"] if (out / f).exists()], os.listdir(out)


def test_retry_dt_reruns_at_half_the_step_and_keeps_the_last_attempts_snapshots(tmp_path):
    out = tmp_path / "retry"
    (out / "snapshots").mkdir(parents=True)
    (out / "snapshots" / "chute_009999.vtp").touch()  # as a longer abandoned attempt would leave
    expect_ok(2, "chute", "--height", 3, *TINY, "--no-plots", "--dt", "4e-5", "--retry-dt", 3, "--out", out)
    j = summary(out)
    dt = j["inputs"]["dt"]
    assert dt < 4e-5 and any(abs(dt - 4e-5 / 2**k) < 1e-12 for k in (1, 2, 3)), dt
    notes = [w for w in j["warnings"] if "blew up" in w and "--retry-dt" in w]
    assert len(notes) == round(math.log2(4e-5 / dt)), (dt, notes)
    # The abandoned attempts' snapshots are gone: the series on disk is the .pvd's.
    assert not (out / "snapshots" / "chute_009999.vtp").exists()
    assert len(os.listdir(out / "snapshots")) == (out / "chute.pvd").read_text().count("<DataSet")


# --- Physics of a run: an accelerating flow's rheology --------------------------


def test_an_accelerating_flows_rheology_is_of_its_final_window(tmp_path):
    # 2D, 34 deg, 10 d_p: the base still carries the weight (normal balance
    # within 2 %), and the stream-wise balance misses by the flow's measured
    # acceleration.
    out = tmp_path / "accel"
    expect_ok(2, "chute", "--base-type", "line", "--eps", 0.4, "--phi", 1, "--height", 10, "--theta", 34,
              "--time", 4, "--quiet", "--no-plots", "--snapshot-interval", 0, "--checkpoint-interval", 0,
              "--out", out)
    s = summary(out)
    r = s["rheology"]
    assert s["flow_state"] == "accelerating", s["flow_state"]
    assert r["averaged_over"] == "final window" and r["stress"] == "kinetic and contact", r
    b = r["balance"]
    assert b["acceleration"] > 0.1, b
    assert abs(b["normal"]) < 0.02, b
    assert b["shear"] < -0.03 and abs(b["shear"] - b["shear_expected_from_acceleration"]) < 0.02, b
    assert r["mu_bulk"] < r["tan_theta"], (r["mu_bulk"], r["tan_theta"])


# --- Contact laws and rolling resistance ----------------------------------------


def test_the_linear_law_and_rolling_friction_are_in_the_summary_and_kept_by_a_restart(tmp_path):
    expect_ok(2, "chute", *TINY, "--law", "linear", "--collision-time", "1e-4", "--rolling-friction", 0.05,
              "--out", tmp_path / "linear")
    expect_ok(2, "chute", "--restart", tmp_path / "linear", "--out", tmp_path / "linear_restart", "--quiet")
    for folder in ["linear", "linear_restart"]:
        i = summary(tmp_path / folder)["inputs"]
        assert i["law"] == "linear", i["law"]
        assert abs(i["collision_time_s"] - 1e-4) < 1e-9, i["collision_time_s"]
        assert i["stiffness_N_m"] > 0 and abs(i["tangential_stiffness_ratio"] - 2 / 7) < 1e-12, i
        assert i["rolling_friction_flow"] == 0.05 and i["rolling_friction_base"] == 0.05, i
        assert i["simd"] in ("scalar", "sse2", "avx2+fma", "avx512"), i["simd"]


def test_print_config_carries_the_law_and_both_rolling_frictions():
    lines = print_config(2, "--rolling-friction", 0.2, "--rolling-friction-base", 0.4)
    assert {"rolling-friction = 0.2", "rolling-friction-base = 0.4", "law = hertz"} <= set(lines), lines


# --- What a run says ----------------------------------------------------------

BARE = ["--settle-time", 0.1, "--settle-tolerance", "1e-3", "--time", 0.15, "--steady-window", 2,
        "--measure-window", 1, "--sample-interval", 0.5, "--checkpoint-interval", 0.05, "--quiet",
        "--snapshot-interval", 0, "--no-plots"]


def test_the_last_message_names_the_outputs_written_and_one_time_step_warning(tmp_path):
    p = expect_ok(2, "chute", *BARE, "--out", tmp_path / "bare")
    assert re.search("outputs in .*summary.json", p.stdout) and "chute.pvd" not in p.stdout \
        and "svg" not in p.stdout, described(p)
    # The time step: one warning, saying what to do.
    assert p.stderr.count("time step") == 1 and "--dt" in p.stderr and "--retry-dt" in p.stderr, described(p)


def test_on_the_flat_plane_the_time_step_advice_is_of_the_flow_particles(tmp_path):
    # The advice is of the moving particles: the flat plane has no base
    # particles, and the flow had none when the base's were counted.
    p = expect_ok(2, "chute", *BARE, "--base-type", "flat", "--out", tmp_path / "flat")
    assert p.stderr.count("time step") == 1 and "smallest moving particle (d = 0.005 m" in p.stderr, described(p)
