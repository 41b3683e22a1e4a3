#!/usr/bin/env python3
"""The friction the base exerts on a chute flow over time, from the flow's
momentum balance alone: per unit base area the base carries the flow's
weight normal to the slope and, less what accelerates the flow, its
stream-wise part, so its effective friction is

    mu_b(t) = tan(theta) - a(t) / (g cos(theta)),

with a(t) the stream-wise acceleration of the flow's mean velocity (the
least-squares slope of `timeseries.csv`'s `mean_vx_m_s` over a window of
`--window` seconds centred on t; every flow particle, trapped ones too,
has the same mass). In a steady flow mu_b = tan(theta), which is also the
bulk `mu` there; in a flow accelerating as a whole it is the stress ratio
at every depth. Each run's summary gives theta, g and the tilt; over the
measurement window the engine's own basal traction (contact forces,
`rheology.basal_traction.ratio`) is the same quantity measured directly:
the table prints both where the summary has it.

    python3 paper/rheology/basal_friction.py [--window S] [--every S] OUT_DIR NAME=RUN_DIR ...

writes OUT_DIR/basal_friction.csv (run, t after the tilt, a, mu_b) and
OUT_DIR/basal_friction.svg (mu_b against time, tan(theta) dashed), and
prints a Markdown table of the runs.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))  # figure_files
import figure_files  # noqa: E402


def slope(ts, vs):
    """Least-squares slope of vs against ts."""
    n = len(ts)
    mt, mv = sum(ts) / n, sum(vs) / n
    stt = sum((t - mt) ** 2 for t in ts)
    return sum((t - mt) * (v - mv) for t, v in zip(ts, vs)) / stt if stt > 0 else float("nan")


def run_series(run_dir):
    """(summary, [(t after the tilt, mean v_x)]) of one chute run, after its tilt."""
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    tilt = s["tilt_time"]
    with open(os.path.join(run_dir, "timeseries.csv")) as f:
        rows = [(float(r["time_s"]) - tilt, float(r["mean_vx_m_s"])) for r in csv.DictReader(f)
                if r["phase"] != "settling" and float(r["time_s"]) >= tilt]
    return s, rows


def acceleration(rows, t0, t1):
    """The slope of mean v_x over the samples with t0 <= t <= t1 (nan if fewer than 3)."""
    inside = [(t, v) for t, v in rows if t0 <= t <= t1]
    if len(inside) < 3:
        return float("nan")
    return slope([t for t, _ in inside], [v for _, v in inside])


def mu_basal(s, a):
    """tan(theta) - a / (g cos(theta)) for the run of summary s."""
    theta = math.radians(s["inputs"]["theta_deg"])
    return math.tan(theta) - a / (s["inputs"]["g"] * math.cos(theta))


def curve(s, rows, window, every):
    """[(t, a, mu_b)] every `every` s, each over the window centred on t."""
    out = []
    if not rows:
        return out
    t, end = window / 2.0, rows[-1][0] - window / 2.0
    while t <= end + 1e-9:
        a = acceleration(rows, t - window / 2.0, t + window / 2.0)
        out.append((t, a, mu_basal(s, a)))
        t += every
    return out


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--window", type=float, default=1.0, help="s over which a(t) is fitted (default 1)")
    p.add_argument("--every", type=float, default=0.25, help="s between the curve's points (default 0.25)")
    p.add_argument("out")
    p.add_argument("runs", nargs="+", help="NAME=RUN_DIR")
    args = p.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    runs = []
    for spec in args.runs:
        name, _, path = spec.partition("=")
        if not path:
            p.error("expected NAME=RUN_DIR, got '%s'" % spec)
        s, rows = run_series(path)
        runs.append((name, s, rows, curve(s, rows, args.window, args.every)))

    tmp = os.path.join(args.out, "basal_friction.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["run", "theta_deg", "t_after_tilt_s", "acceleration_m_s2", "mu_basal"])
        for name, s, _, c in runs:
            for t, a, mu in c:
                w.writerow([name, s["inputs"]["theta_deg"], "%.4f" % t, "%.6g" % a, "%.6g" % mu])
    os.replace(tmp, os.path.join(args.out, "basal_friction.csv"))

    # The table: mu_b at whole seconds, and over the measurement window
    # against the basal traction the engine measured there.
    print("| run | theta | tan theta | mu_b at 2, 5, 10 s | measurement window (s after the tilt) | "
          "mu_b there (momentum balance) | basal traction ratio (contacts) |")
    print("|---|---|---|---|---|---|---|")
    for name, s, rows, c in runs:
        theta = s["inputs"]["theta_deg"]
        at = []
        for T in (2, 5, 10):
            near = [x for x in c if abs(x[0] - T) < 1e-6]
            at.append("%.3f" % near[0][2] if near else "-")
        window, mu_w, basal = "-", "-", "-"
        if s.get("steady") and s.get("measure_window"):
            w0, w1 = (x - s["tilt_time"] for x in s["measure_window"])
            window = "%.2f-%.2f" % (w0, w1)
            mu_w = "%.4f" % mu_basal(s, acceleration(rows, w0, w1))
            b = (s.get("rheology") or {}).get("basal_traction")
            basal = "%.4f" % b["ratio"] if b else "- (no contact forces)"
        print("| %s | %g | %.4f | %s | %s | %s | %s |" % (name, theta, math.tan(math.radians(theta)), ", ".join(at),
                                                          window, mu_w, basal))

    lines = figure_files.header("paper/rheology/basal_friction.py")
    lines += figure_files.svg("basal_friction.svg", [
        "set datafile separator ','",
        "set xlabel 't after the tilt (s)'", "set ylabel 'mu_b = tan(theta) - a / (g cos(theta))'",
        "plot " + ", ".join(
            "'basal_friction.csv' using (strcol(1) eq '%s' ? $3 : 1/0):5 with lines lw 2 lc %d title '%s' noenhanced, "
            "%.6f with lines dt 2 lc %d notitle" % (name, k + 1, name, math.tan(math.radians(s["inputs"]["theta_deg"])), k + 1)
            for k, (name, s, _, _) in enumerate(runs))])
    figure_files.write(args.out, lines)


if __name__ == "__main__":
    main(sys.argv[1:])
