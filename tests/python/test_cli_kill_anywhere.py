"""A 2D chute run killed (SIGKILL) at 20 random moments, during checkpoint
and snapshot writes among them, and resumed each time (--restart, or anew
when no checkpoint was written yet), ends as the unbroken run: profile,
time series and every snapshot byte for byte, the summary equal but for
the wall times."""
import filecmp
import json
import os
import random
import signal
import subprocess
import time

from conftest import expect_ok, program

# The run must outlast 20 kills, which come 0.02-0.16 s apart: 16 d_p of
# flow take a few seconds (8 d_p were sometimes outlasted by the kills).
RUN = ["--height", "16", "--settle-time", "0.3", "--settle-tolerance", "1e-3", "--time", "2.0", "--steady-window", "4",
       "--measure-window", "4", "--sample-interval", "0.5", "--snapshot-interval", "0.02", "--checkpoint-interval",
       "0.02", "--no-plots", "--quiet"]


def test_killed_anywhere_and_resumed_it_ends_as_the_unbroken_run(tmp_path):
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    expect_ok(2, "chute", *RUN, "--out", whole)
    kills = 0
    rng = random.Random(7)
    for _ in range(40):
        if (killed / "summary.json").exists() and (killed / "summary.json").stat().st_size > 0:
            break
        resume = (killed / "checkpoint.bin").exists() and (killed / "checkpoint.bin").stat().st_size > 0
        args = ["chute", "--restart", str(killed), "--quiet", "--no-plots"] if resume else ["chute", *RUN, "--out",
                                                                                            str(killed)]
        p = subprocess.Popen([program(2), *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if kills < 20:
            time.sleep(rng.randint(2, 16) / 100.0)
            if p.poll() is None:
                p.send_signal(signal.SIGKILL)
                kills += 1
        p.wait()
    assert kills >= 20, "only %d kills landed" % kills
    for f in ("profile.csv", "timeseries.csv", "chute.pvd"):
        assert filecmp.cmp(whole / f, killed / f, shallow=False), f + " differs"
    snaps = sorted(os.listdir(whole / "snapshots"))
    assert snaps == sorted(os.listdir(killed / "snapshots"))
    for s in snaps:
        assert filecmp.cmp(whole / "snapshots" / s, killed / "snapshots" / s, shallow=False), s
    sa, sb = (json.load(open(d / "summary.json")) for d in (whole, killed))
    for k in ("run_time", "particle_steps_per_second"):
        sa.pop(k), sb.pop(k)
    # A run killed before its first checkpoint starts anew, and says it removed what it had written.
    sb["warnings"] = [w for w in sb["warnings"] if "held the outputs of an earlier run" not in w]
    assert sa == sb, [(k, sa[k], sb.get(k)) for k in sa if sa[k] != sb.get(k)]
    assert not [f for f in os.listdir(killed) if ".tmp" in f], "temporary files left"
