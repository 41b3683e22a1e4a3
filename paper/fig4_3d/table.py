#!/usr/bin/env python3
"""Fig. 4 in 3D from the cases of paper/fig4_3d/run.sh: v_xb/v_xs against
H_b/d (Fig. 4a), against the packing density of the base surface eta_s
(Fig. 4b) and against R_a (Fig. 11a), every angle run in one figure each.
Writes, in DIR (data/results/fig4_3d): bases.csv (one row a flow),
table.md (the Markdown table), figures.gp and the SVGs gnuplot makes from it.

  python3 paper/fig4_3d/table.py DIR

Reads DIR/theta*/cases/*/summary.json (the poured bases of Set 10; eta_s
and H_b/d from the summary's `base`; for a case run before chute wrote it,
from its base.json, `dem3d base --json` of its base, made again where its
R_a was the flow's when the case was kept, or, without one, from
data/results/fig14_bases/bases.csv, the same recipe: Phi, H_b and base
seed; a poured base is a DEM pouring, whose realisation a program's
round-off may change: where that base's R_a is not the flow's, its H_b/d
and eta_s stand in, said so on stderr) and, where paper/sets789_3d/run.sh
has run, the random layers of Set 7 (data/results/sets789_3d/set7/cases/*/:
summary.json, H_b/d and the eta_s of the top layer as for the others). The
R_a of each base.json is checked against its flow's. A flow that did not become steady enters by its last
state, drawn open and marked in the table.
"""
import csv
import glob
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))  # figure_files
import figure_files  # noqa: E402

out = sys.argv[1]
LIMITS = figure_files.slip_thresholds()
PAPER_PHI2 = 0.7  # the paper's Fig. 4: "considerable slip (~0.7) regardless of H_b and eta_s" at Phi = 2

bases = {}
with open(os.path.join(figure_files.DATA, "results", "fig14_bases", "bases.csv")) as f:
    for r in csv.DictReader(f):
        bases[(float(r["phi"]), float(r["hb_target"]), int(r["seed"]))] = r



def flow_row(j, base, theta, phi, hb_over_d, eta_s):
    """One row of the table from a case's summary."""
    return dict({"base": base, "theta_deg": theta, "Phi": phi, "Hb_over_d": hb_over_d, "eta_s": eta_s,
                 "Ra": j["Ra"], "Rp": j["Rp"], "predicted_class": j["predicted_class"]}, **figure_files.flow(j))


# Two R_a closer than this are of the same base (another pouring of the same
# recipe differed by 0.0009-0.0022 where seen: data/results/README.md, Fig. 4).
SAME_RA = 1e-4


def same_ra(case, a, b):
    if abs(a - b) > SAME_RA:
        sys.exit("paper/fig4_3d/table.py: %s: the base's R_a %.6f is not the flow's %.6f" % (case, a, b))


def base_report(case_dir, j):
    """H_b/d and the eta of the top particle layer: from the case's summary
    (its `base`, summary format 2), else from its
    base.json (its R_a checked against the flow's), else None."""
    if j.get("base") and j["base"]["eta"]:
        return j["base"]["Hb_over_d"], j["base"]["eta"][-1]
    path = os.path.join(case_dir, "base.json")
    if not os.path.exists(path):
        return None
    b = json.load(open(path))
    same_ra(os.path.basename(case_dir), b["Ra"], j["Ra"])
    top = [layer for layer in b["roughness"]["layers"] if layer["kind"] == "particles"][-1]
    return b["Hb_over_d"], top["eta"]


rows = []
for path in sorted(glob.glob(os.path.join(out, "theta*", "cases", "*", "summary.json"))):
    case = os.path.basename(os.path.dirname(path))
    m = re.match(r"phi-([0-9.]+)_hb-([0-9.]+)_theta-([0-9.]+)_seed([0-9]+)$", case)
    if not m:
        continue
    phi, hb, theta = float(m.group(1)), float(m.group(2)), float(m.group(3))
    command = open(os.path.join(os.path.dirname(path), "command.txt")).read()
    seed = re.search(r"--base-seed ([0-9]+)", command)
    seed = int(seed.group(1)) if seed else 1
    j = json.load(open(path))
    report = base_report(os.path.dirname(path), j)
    if report is None:
        base = bases.get((phi, hb, seed))
        if base is None:
            sys.exit("paper/fig4_3d/table.py: %s: no base.json and no base of fig14_bases/bases.csv with Phi %g, "
                     "H_b %g, seed %d" % (case, phi, hb, seed))
        if abs(float(base["Ra"]) - j["Ra"]) > SAME_RA:  # another pouring of the same recipe
            print("paper/fig4_3d/table.py: %s: H_b/d and eta_s of fig14_bases' base of the same recipe (R_a %.4f; "
                  "the flow's base: %.4f)" % (case, float(base["Ra"]), j["Ra"]), file=sys.stderr)
        report = float(base["Hb_over_d"]), float(base["eta_s"])
    rows.append(flow_row(j, "poured", theta, phi, *report))
set7 = os.path.join(figure_files.DATA, "results", "sets789_3d", "set7", "cases")
for path in sorted(glob.glob(os.path.join(set7, "*", "summary.json"))):
    case = os.path.basename(os.path.dirname(path))
    j = json.load(open(path))
    report = base_report(os.path.dirname(path), j)
    if report is None:
        continue
    kind = "two-layer" if case.startswith("base-type-two-layer") else "layer"
    rows.append(flow_row(j, kind, j["inputs"]["theta_deg"], j["phi"], *report))
if not rows:
    sys.exit("paper/fig4_3d/table.py: no finished case under " + out)
rows.sort(key=lambda r: (r["base"] != "poured", r["base"], r["theta_deg"], r["Phi"], r["Hb_over_d"], r["eta_s"]))

fields = list(rows[0].keys())
with open(os.path.join(out, "bases.csv.tmp"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(fields)
    for r in rows:
        w.writerow(["" if r[k] is None else ("%.6g" % r[k] if isinstance(r[k], float) else r[k]) for k in fields])
os.replace(os.path.join(out, "bases.csv.tmp"), os.path.join(out, "bases.csv"))


def ratio_cell(r):
    if r["flow_state"] != "steady":
        return "%.3f (%s, last state)" % (r["ratio"], r["flow_state"])
    err = " +- %.4f" % r["ratio_error"] if r["ratio_error"] is not None else ""
    return "%.4f%s" % (r["ratio"], err)


NAMES = {"poured": "poured (Set 10)", "layer": "random layer (Set 7)", "two-layer": "two layers (Set 7)"}
md = ["| base | theta | Phi | H_b/d | eta_s | R_a | R_p | state | v_xb/v_xs | ratio_layer | v_xs (m/s) | q6 | dt (s) | wall time |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    state = "steady %.1f s after the tilt" % r["steady_time"] if r["flow_state"] == "steady" else r["flow_state"]
    layer = "%.4f" % r["ratio_layer"] if r["ratio_layer"] is not None else "-"
    md.append("| %s | %g | %g | %.2f | %.3f | %.3f | %.3f | %s | %s | %s | %.2f | %.3f | %s | %.2f h |" % (
        NAMES[r["base"]], r["theta_deg"], r["Phi"], r["Hb_over_d"], r["eta_s"], r["Ra"], r["Rp"], state, ratio_cell(r),
        layer, r["v_xs"], r["q6"], "%g" % r["dt"] if r["dt"] else "-", r["run_time_h"]))
with open(os.path.join(out, "table.md.tmp"), "w") as f:
    f.write("\n".join(md) + "\n")
os.replace(os.path.join(out, "table.md.tmp"), os.path.join(out, "table.md"))

# One data block per (angle, Phi, steady or not): columns H_b/d, eta_s, R_a, ratio.
gp = figure_files.header("paper/fig4_3d/table.py", size="720,540")
series = {}
for r in rows:
    series.setdefault((r["base"], r["theta_deg"], r["Phi"], r["flow_state"] == "steady"), []).append(r)
colours = {0.5: "#2a5f9f", 1.0: "#c0392b", 2.0: "#27ae60", 0.67: "#8e44ad", 1.25: "#d35400"}
blocks = []
for n, ((kind, theta, phi, steady), rs) in enumerate(sorted(series.items())):
    name = "$S%d" % n
    gp.append("%s << EOD" % name)
    gp += ["%.6g %.6g %.6g %.6g" % (r["Hb_over_d"], r["eta_s"], r["Ra"], r["ratio"]) for r in rs]
    gp.append("EOD")
    blocks.append((name, kind, theta, phi, steady))


def plot(column):
    """The series against column 1 (H_b/d), 2 (eta_s) or 3 (R_a); a poured series' points joined in order
    of H_b against H_b only (against eta_s or R_a a line would zigzag)."""
    parts = []
    for name, kind, theta, phi, steady in blocks:
        # Filled: steady, open: last state (gnuplot's open shape is the filled one's
        # number less one). Poured: circles below 30 deg, triangles at 30; Set 7:
        # squares (one layer), diamonds (two).
        filled = {"poured": 7 if theta < 30 else 9, "layer": 5, "two-layer": 13}[kind]
        point = filled if steady else filled - 1
        title = "%sΦ = %g, %g°%s" % ("" if kind == "poured" else NAMES[kind].split(" (")[0] + ", ", phi, theta,
                                     "" if steady else " (last state)")
        style = "linespoints" if kind == "poured" and column == 1 else "points"
        parts.append("%s using %d:4 with %s pt %d ps 0.9 lc rgb '%s' title '%s'"
                     % (name, column, style, point, colours.get(phi, "black"), title))
    parts.append("%g with lines dt 2 lc rgb 'gray40' title 'paper, Φ = 2: about %g'" % (PAPER_PHI2, PAPER_PHI2))
    return "plot " + ", ".join(parts)


common = ["set ylabel 'v_{xb} / v_{xs}'", "set yrange [-0.02:1.02]"]
gp += figure_files.svg("ratio_vs_hb.svg", common + [
    "set title '3D: base velocity against H_b/d (Fig. 4a)'", "set xlabel 'H_b / d'",
    "set xrange [0.9:2.1]", "set arrow 1 from 1.8, graph 0 to 1.8, graph 1 nohead dt 3 lc rgb 'gray40'",
    plot(1), "unset arrow 1"])
gp += figure_files.svg("ratio_vs_eta_s.svg", common + [
    "set title '3D: base velocity against η_s (Fig. 4b)'", "set xlabel 'η_s'",
    "set autoscale x", "set arrow 1 from 0.2, graph 0 to 0.2, graph 1 nohead dt 3 lc rgb 'gray40'",
    plot(2), "unset arrow 1"])
gp += figure_files.svg("ratio_vs_Ra.svg", common + [
    "set title '3D: base velocity against R_a (Fig. 11a)'", "set xlabel 'R_a'",
    "set xrange [0.3:1.02]",
    "set arrow 1 from %(Ra_slip_below)g, graph 0 to %(Ra_slip_below)g, graph 1 nohead dt 3 lc rgb 'gray40'" % LIMITS,
    "set arrow 2 from %(Ra_non_slip_from)g, graph 0 to %(Ra_non_slip_from)g, graph 1 nohead dt 2 lc rgb 'gray40'"
    % LIMITS, plot(3)])
figure_files.write(out, gp)
print("\n".join(md))
