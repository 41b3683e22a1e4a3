"""`sweep`: the cases written as resumable commands (`--emit commands`, run
with xargs -P 2) and as a Slurm job array (`--emit slurm`, its tasks run
one by one with SLURM_ARRAY_TASK_ID set), each then `--collect`ed into the
in-process sweep's results; a sweep stopped by SIGTERM or SIGKILL stops its
cases with their checkpoints and resumes; one sweep a folder."""
import csv
import os
import signal
import subprocess
import time

import pytest

from conftest import described, expect_error, expect_ok, program

SWEEP = ["sweep", "--set", "11", "--vary", "phi=1", "--vary", "eps=0.4,0.8", "--seeds", "1,2", "--height", "3",
         "--time", "0.3", "--settle-time", "0.1", "--settle-tolerance", "1e-3", "--snapshot-interval", "0",
         "--steady-window", "2", "--measure-window", "1", "--no-plots"]
LONG = ["sweep", "--set", "11", "--vary", "phi=1", "--vary", "eps=0.4,0.8", "--height", "3", "--time", "2",
        "--settle-time", "0.1", "--settle-tolerance", "1e-3", "--snapshot-interval", "0", "--checkpoint-interval", "100",
        "--no-plots", "--jobs", "2"]


@pytest.mark.parametrize("args,words", [
    (["--jobs", 0], "--jobs must be at least 1, got 0"),
    (["--emit", "make"], "--emit: expected commands | slurm, got 'make'"),
    (["--slurm-time", "01:00:00"], "--slurm-time is for --emit slurm"),
    (["--emit", "commands", "--slurm-mem", "8G"], "--slurm-mem is for --emit slurm"),
    (["--emit", "slurm", "--slurm-cpus", 0], "--slurm-cpus must be at least 1"),
    (["--emit", "slurm", "--slurm-array-max", -1], "--slurm-array-max must be at least 1"),
    (["--emit", "commands", "--jobs", 2], "--jobs is for a sweep run here"),
    (["--emit", "slurm", "--collect"], "--collect is for a sweep's own folder"),
], ids=["no job", "unknown emit", "slurm time without slurm", "slurm mem with commands", "no cpu",
        "negative array", "jobs with emit", "collect with emit"])
def test_a_sweep_option_it_does_not_take_is_refused_before_anything_is_written(tmp_path, args, words):
    out = tmp_path / "never"
    expect_error(2, words, *SWEEP, *args, "--out", out)
    assert not out.exists()


def test_a_set_below_1_is_refused():
    expect_error(2, "--set must be at least 1, got 0", "sweep", "--set", 0, "--list")


def rows(path):
    return list(csv.DictReader(open(path)))


@pytest.fixture(scope="module")
def in_process(tmp_path_factory):
    out = tmp_path_factory.mktemp("inproc")
    expect_ok(2, *SWEEP, "--out", out, "--jobs", 2)
    return rows(out / "results.csv")


def same_results(a, b):
    """Equal but for the run time."""
    assert len(a) == len(b) == 4, (len(a), len(b))
    for x, y in zip(a, b):
        assert all(k == "run_time" or x[k] == y[k] for k in x), (x, y)
    assert any(r["flow_state"] for r in a)


def test_emit_commands_run_by_xargs_then_collect(tmp_path, in_process):
    out = tmp_path / "xargs"
    expect_ok(2, *SWEEP, "--out", out, "--emit", "commands")
    lines = (out / "cases.txt").read_text().splitlines()
    assert len(lines) == 4 and not (out / "sweep.sbatch").exists()
    xargs = ["xargs", "-P", "2", "-I{}", "sh", "-c", "{}"]
    subprocess.run(xargs, stdin=open(out / "cases.txt"), cwd=tmp_path, check=True)
    summary = out / "cases" / "phi-1_eps-0.4_seed1" / "summary.json"
    before = summary.stat().st_mtime_ns
    subprocess.run(xargs, stdin=open(out / "cases.txt"), cwd=tmp_path, check=True)
    assert summary.stat().st_mtime_ns == before  # resumable: a done case is not run again
    expect_ok(2, *SWEEP, "--out", out, "--collect")
    same_results(in_process, rows(out / "results.csv"))


def test_emit_slurm_tasks_one_by_one_then_collect(tmp_path, in_process):
    out = tmp_path / "slurm"
    expect_ok(2, *SWEEP, "--out", out, "--emit", "slurm", "--slurm-array-max", 2, "--slurm-time", "01:00:00")
    sbatch = (out / "sweep.sbatch").read_text().splitlines()
    assert "#SBATCH --array=1-4%2" in sbatch and "#SBATCH --time=01:00:00" in sbatch
    for task in range(1, 5):
        subprocess.run(["bash", str(out / "sweep.sbatch")], env=dict(os.environ, SLURM_ARRAY_TASK_ID=str(task)),
                       check=True, capture_output=True)
    expect_ok(2, *SWEEP, "--out", out, "--collect")
    same_results(in_process, rows(out / "results.csv"))
    p = subprocess.run(["bash", str(out / "sweep.sbatch")], env=dict(os.environ, SLURM_ARRAY_TASK_ID="9"),
                       capture_output=True, text=True)
    assert p.returncode == 2 and "no case 9" in p.stderr, p.stderr


@pytest.mark.parametrize("form,n", [(["--threads=2"], 2), (["--threads", "3"], 3)])
def test_a_slurm_task_asks_for_the_cases_threads(tmp_path, form, n):
    expect_ok(2, *SWEEP, *form, "--out", tmp_path / "s", "--emit", "slurm")
    assert "#SBATCH --cpus-per-task=%d" % n in (tmp_path / "s" / "sweep.sbatch").read_text().splitlines()


def test_an_unknown_emit_is_refused(tmp_path):
    p = subprocess.run([program(2), *SWEEP, "--out", str(tmp_path / "bad"), "--emit", "pbs"], capture_output=True,
                       text=True)
    assert p.returncode == 2 and "--emit" in p.stderr, described(p)


def started(out, case="phi-1_eps-0.8_seed1"):
    for _ in range(50):
        if (out / "cases" / case / ".lock").exists():
            break
        time.sleep(0.1)
    time.sleep(0.5)


def running(out):
    return subprocess.run(["pgrep", "-f", str(out)], capture_output=True).returncode == 0


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_a_stopped_sweep_stops_its_cases_and_resumes(tmp_path, sig):
    # SIGKILL: the cases are sent SIGTERM by the kernel when their parent dies.
    out = tmp_path / "stopped"
    p = subprocess.Popen([program(2), *LONG, "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    started(out)
    p.send_signal(sig)
    said = p.communicate()[0]
    for _ in range(100):
        if not running(out):
            break
        time.sleep(0.1)
    assert not running(out), "cases left running"
    assert (out / "cases" / "phi-1_eps-0.4_seed1" / "checkpoint.bin").stat().st_size > 0
    if sig == signal.SIGTERM:
        assert p.returncode == 128 + sig and "rerun the same command" in said, said
    else:
        assert not list(out.glob("cases/*/summary.json"))
    expect_ok(2, *LONG, "--out", out)
    assert len(list(out.glob("cases/*/summary.json"))) == 2


def test_one_sweep_a_folder(tmp_path):
    locked = tmp_path / "locked"
    args = [a if a != "0.3" else "3" for a in SWEEP]
    first = subprocess.Popen([program(2), *args, "--jobs", "1", "--out", str(locked)], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    try:
        for _ in range(50):
            if (locked / ".lock").exists():
                break
            time.sleep(0.1)
        expect_error(2, "in use by another run (process %d)" % first.pid, *args, "--jobs", 1, "--out", locked)
    finally:
        first.terminate()
        first.wait()


def test_emit_does_not_replace_another_sweeps_list(tmp_path):
    emitted = tmp_path / "emitted"
    expect_ok(2, "sweep", "--set", 11, "--vary", "phi=1", "--vary", "eps=0.4", "--emit", "commands", "--out", emitted)
    expect_error(2, "another sweep's cases", "sweep", "--set", 11, "--vary", "phi=2", "--vary", "eps=0.4", "--emit",
                 "commands", "--out", emitted)
    assert "phi-1_" in (emitted / "cases.txt").read_text()


# --- In process: two cases, results.csv, resume, collect ------------------------

TWO = ["sweep", "--set", "11", "--vary", "phi=1", "--vary", "eps=0.2,0.6", "--height", "3", "--settle-time", "0.1",
       "--settle-tolerance", "1e-3", "--time", "0.15", "--steady-window", "2", "--measure-window", "1",
       "--sample-interval", "0.5", "--snapshot-interval", "0", "--checkpoint-interval", "0.05", "--no-plots",
       "--jobs", "2"]


def test_a_sweep_resumes_what_is_unfinished_and_collects_what_is_done(tmp_path):
    out = tmp_path / "sweep"
    expect_ok(2, *TWO, "--out", out)
    results = (out / "results.csv").read_text()
    assert len(results.splitlines()) == 3 and "\nphi-1_eps-0.2_seed1,1,0.2,1," in results, results
    case = out / "cases" / "phi-1_eps-0.6_seed1"
    assert (case / "summary.json").stat().st_size > 0
    assert "2 done before, 0 to run" in expect_ok(2, *TWO, "--out", out).stdout
    (case / "summary.json").unlink()
    # The resumed case keeps the sweep's --no-plots: no plot of its own.
    assert "1 done before, 1 to run" in expect_ok(2, *TWO, "--out", out).stdout
    assert (case / "summary.json").exists() and not (case / "velocity_profile.svg").exists()
    assert (out / "results.csv").read_text() == results
    (out / "results.csv").unlink()
    assert "0 to run" in expect_ok(2, *TWO, "--out", out, "--collect").stdout
    assert (out / "results.csv").read_text() == results
    # --collect as docs/chute.md writes it: the set, the values and --out alone.
    (out / "results.csv").unlink()
    expect_ok(2, "sweep", "--set", 11, "--vary", "phi=1", "--vary", "eps=0.2,0.6", "--out", out, "--collect")
    assert (out / "results.csv").read_text() == results
    expect_error(2, "another sweep", *TWO, "--theta", 27, "--out", out)


def test_quiet_is_passed_to_each_case_once(tmp_path):
    out = tmp_path / "quiet"
    expect_ok(2, "sweep", "--set", 11, "--vary", "phi=1", "--vary", "eps=0.2", "--height", 3, "--settle-time", 0.1,
              "--settle-tolerance", "1e-3", "--time", 0.1, "--steady-window", 2, "--measure-window", 1,
              "--sample-interval", 0.5, "--snapshot-interval", 0, "--no-plots", "--quiet", "--out", out)
    assert (out / "cases" / "phi-1_eps-0.2_seed1" / "summary.json").stat().st_size > 0


@pytest.mark.parametrize("dim,words,args", [
    (2, "3D set", ["--set", 4]),
    (2, "set by the sweep", ["--set", 11, "--seed", 3]),
    (2, "'-1' is not a seed", ["--set", 11, "--seeds", "1,-1", "--list"]),
    (2, "--thetta", ["--set", 11, "--thetta", 22]),
    (2, "theta", ["--set", 11, "--theta", "abc", "--emit", "commands"]),
], ids=["3D set in 2D", "seed", "negative seed", "unknown chute option", "bad chute value"])
def test_bad_sweeps_are_refused_before_a_folder_is_made(tmp_path, dim, words, args):
    out = tmp_path / "never"
    where = [] if "--list" in args else ["--out", str(out)]  # --list writes nothing anywhere
    p = subprocess.run([program(dim), "sweep", *map(str, args), *where], capture_output=True, text=True)
    assert p.returncode == 2 and words in p.stderr, described(p)
    assert not out.exists()


def test_list_shows_set_7s_eight_cases():
    p = expect_ok(3, "sweep", "--set", 7, "--list")
    assert p.stdout.startswith("8 cases") or "\n8 cases" in p.stdout, p.stdout
    assert "two-layer" in p.stdout
