#!/usr/bin/env python3
"""Fig. 15 from the four sweeps of paper/fig15/run_2d.sh or paper/fig15/run_3d.sh:
sigma_mu and sigma_e (the paper's Eq. 12-13, computed by `sweep` into each
results.csv) per base against R_a, with the flow states at the ends of each
range. Writes, in DIR (data/results/fig15_2d, data/results/fig15_3d/theta30):
bases.csv (one row a base), table.md (the Markdown table), cases.md (one
row a flow: its state, ratios, surface velocity, order parameter (q6 in
3D, psi6 in 2D), time step and wall time, from the case's summary.json
where the sweep kept it, else from results.csv), figures.gp and the SVG
gnuplot makes from it (sigma_mu_e_vs_Ra.svg).

  python3 paper/fig15/table.py [--dim 2|3] [--flat FLAT_DIR] DIR

Reads DIR/{flat_mu-base,flat_e-base,mu-base,e-base}/results.csv (those
there; the flat plane's from FLAT_DIR instead where given: the turning
base's table, data/results/paper_3d/turning_base/fig15, takes
fig15_3d/theta30's, as a flat plane has no particle to turn). A base is the sweep's configuration less the axis: its type, Phi,
and eps (2D lines) or H_b (3D poured bases). A base's sigma is empty where
one of its three flows arrested (no ratio) or is not run yet; a flow that
accelerated for the whole run enters by its last state, as in the sweeps
(the table says which).
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))  # figure_files
import figure_files  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("--dim", type=int, choices=(2, 3), default=2, help="the bases' dimension (the figure's title)")
parser.add_argument("--flat", help="the folder of the flat plane's sweeps (default: DIR)")
parser.add_argument("dir")
args = parser.parse_args()
out = args.dir


def sweep_dir(name):
    """The folder of sweep `name`: the flat plane's under --flat where given."""
    return os.path.join(args.flat if args.flat and name.startswith("flat_") else out, name)
LIMITS = figure_files.slip_thresholds()
VALUES = ("0.1", "0.5", "1")


def read(name):
    path = os.path.join(sweep_dir(name), "results.csv")
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def number(r, column):
    return float(r[column]) if r.get(column) else 0.0


def key(r):
    """The base of a row: its type (the sweep's base-type, else Set 10's poured bases where H_b varies, else
    Set 11's lines), Phi, eps, H_b/d; the flat sweeps' rows are the flat plane's."""
    btype = r.get("base-type") or ("poured" if r.get("hb") else "line")
    return (btype, float(r["Phi"]), number(r, "eps"), number(r, "hb"))


def case_flow(name, r):
    """The flow of one case: its summary's (figure_files.flow) where kept, else results.csv's columns."""
    path = os.path.join(sweep_dir(name), "cases", r["case"], "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            return figure_files.flow(json.load(f))
    value = lambda c: float(r[c]) if r.get(c) else None
    steady = r["flow_state"] == "steady"
    return {"flow_state": r["flow_state"], "ratio": value("ratio" if steady else "last_state_ratio"),
            "ratio_layer": value("ratio_layer") if steady else None, "v_xs": value("v_xs"), "q6": value("order"),
            "run_time_h": value("run_time") / 3600.0 if r.get("run_time") else None, "dt": None}


bases = {}
thetas = set()
cases = []  # (base, R_a, axis, value, flow), in the order of the sweeps
for axis, names, column in (("mu", ("flat_mu-base", "mu-base"), "mu_base"),
                            ("e", ("flat_e-base", "e-base"), "e_base")):
    for name in names:
        for r in read(name):
            k = key(r)
            if name.startswith("flat_"):
                k = ("flat",) + k[1:]
            cases.append((k, float(r["Ra"]), axis, float(r[column]), case_flow(name, r)))
            b = bases.setdefault(k, {"Ra": float(r["Ra"])})
            b["sigma_" + axis] = r["sigma_" + axis]
            thetas.add(float(r["theta_deg"]))
            state = r["flow_state"]
            ratio = r["ratio"] or (r["last_state_ratio"] if state != "arrested" else "")
            b["%s%s" % (axis, "%g" % float(r[column]))] = (state, ratio)
if not bases:
    sys.exit("paper/fig15/table.py: no results.csv under " + out)


def short(cell):
    if cell is None:
        return "-"
    state, ratio = cell
    mark = {"steady": "", "accelerating": " (acc.)", "arrested": "arrested", "unsteady": " (unst.)"}.get(state, state)
    return ("%.3f" % float(ratio) + mark) if ratio else (mark or "-")


def label(k):
    btype, phi, eps, hb = k
    if btype == "flat":
        return "flat"
    if btype == "poured":
        return "Phi %g, H_b %g d" % (phi, hb)
    return "Phi %g, eps %g" % (phi, eps)


rows = sorted(bases.items(), key=lambda kv: (kv[1]["Ra"], kv[0]))
fields = ["base_type", "Phi", "eps", "hb", "Ra", "sigma_mu", "sigma_e"] + [
    "%s_%s_%s" % (a, v, w) for a in ("mu", "e") for v in VALUES for w in ("state", "ratio")]
with open(os.path.join(out, "bases.csv.tmp"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(fields)
    for (btype, phi, eps, hb), b in rows:
        line = [btype, "%g" % phi, "%g" % eps, "%g" % hb, "%.6g" % b["Ra"], b.get("sigma_mu", ""), b.get("sigma_e", "")]
        for a in ("mu", "e"):
            for v in VALUES:
                state, ratio = b.get(a + v, ("", ""))
                line += [state, ratio]
        w.writerow(line)
os.replace(os.path.join(out, "bases.csv.tmp"), os.path.join(out, "bases.csv"))

md = ["| base | R_a | sigma_mu | mu-base 0.1 / 0.5 / 1 | sigma_e | e-base 0.1 / 0.5 / 1 |",
      "|---|---|---|---|---|---|"]
for k, b in rows:
    fmt = lambda s: ("%.3f" % float(s)) if s else "-"
    md.append("| %s | %.3f | %s | %s | %s | %s |" % (
        label(k), b["Ra"], fmt(b.get("sigma_mu", "")), " / ".join(short(b.get("mu" + v)) for v in VALUES),
        fmt(b.get("sigma_e", "")), " / ".join(short(b.get("e" + v)) for v in VALUES)))
with open(os.path.join(out, "table.md.tmp"), "w") as f:
    f.write("\n".join(md) + "\n")
os.replace(os.path.join(out, "table.md.tmp"), os.path.join(out, "table.md"))

ORDER = "q6" if args.dim == 3 else "psi6"  # the summaries' order_parameter.name
md_cases = ["| base | R_a | varied | state | v_xb/v_xs | ratio_layer | v_xs (m/s) | %s | dt (s) | wall time |" % ORDER,
            "|---|---|---|---|---|---|---|---|---|---|"]
cell = lambda x, fmt: fmt % x if x is not None else "-"
for k, ra, axis, value, c in sorted(cases, key=lambda c: (c[1], c[0], c[2] != "mu", c[3])):
    state = "steady %.1f s after the tilt" % c["steady_time"] if c.get("steady_time") is not None else c["flow_state"]
    h = c["run_time_h"]
    wall = "-" if h is None else "%.2f h" % h if h >= 1 else "%.0f min" % (60 * h) if h >= 1 / 60 else "%.0f s" % (3600 * h)
    md_cases.append("| %s | %.3f | %s-base %g | %s | %s | %s | %s | %s | %s | %s |" % (
        label(k), ra, axis, value, state, cell(c["ratio"], "%.4f"), cell(c["ratio_layer"], "%.4f"),
        cell(c["v_xs"], "%.2f"), cell(c["q6"], "%.3f"), cell(c["dt"], "%g"), wall))
with open(os.path.join(out, "cases.md.tmp"), "w") as f:
    f.write("\n".join(md_cases) + "\n")
os.replace(os.path.join(out, "cases.md.tmp"), os.path.join(out, "cases.md"))

what = "Set 11 and the flat plane" if args.dim == 2 else "poured bases of Set 10 and the flat plane"
angles = "/".join("%g°" % t for t in sorted(thetas))
gp = figure_files.header("paper/fig15/table.py", size="720,520")
for axis in ("mu", "e"):
    gp.append("$%s << EOD" % axis.upper())
    gp += ["%.6g %s" % (b["Ra"], b["sigma_" + axis]) for _, b in rows if b.get("sigma_" + axis)]
    gp.append("EOD")
gp += figure_files.svg("sigma_mu_e_vs_Ra.svg", [
       "set title '%dD, %s at %s: σ_μ and σ_e against R_a (Fig. 15)'" % (args.dim, what, angles),
       "set xlabel 'R_a'", "set ylabel 'standard deviation of v_{xb}/v_{xs}'", "set xrange [-0.03:1.03]",
       "set arrow from %(Ra_slip_below)g, graph 0 to %(Ra_slip_below)g, graph 1 nohead dt 3 lc rgb 'gray40'" % LIMITS,
       "set arrow from %(Ra_non_slip_from)g, graph 0 to %(Ra_non_slip_from)g, graph 1 nohead dt 2 lc rgb 'gray40'"
       % LIMITS,
       "plot $MU using 1:2 with points pt 7 lc rgb '#c0392b' title 'σ_μ (μ-base 0.1, 0.5, 1)', "
       "$E using 1:2 with points pt 6 lc rgb '#2a5f9f' title 'σ_e (e-base 0.1, 0.5, 1)'"])
figure_files.write(out, gp)
print("\n".join(md))
