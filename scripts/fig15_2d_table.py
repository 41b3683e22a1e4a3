#!/usr/bin/env python3
"""Fig. 15 in 2D from the four sweeps of scripts/fig15_2d.sh: sigma_mu and
sigma_e (the paper's Eq. 12-13, computed by `sweep` into each results.csv)
per base against R_a, with the flow states at the ends of each range.
Writes, in DIR (data/results/fig15_2d): bases.csv (one row a base),
table.md (the Markdown table), figures.gp and the SVG gnuplot makes from it.

  python3 scripts/fig15_2d_table.py DIR

Reads DIR/{flat_mu-base,flat_e-base,mu-base,e-base}/results.csv. A base's
sigma is empty where one of its three flows arrested (no ratio); a flow
that accelerated for the whole run enters by its last state, as in the
sweeps (the table says which).
"""
import csv
import os
import sys

import figure_files

out = sys.argv[1]
LIMITS = figure_files.slip_thresholds()


def read(name):
    path = os.path.join(out, name, "results.csv")
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def key(r):
    return (r.get("base-type") or "line", float(r["Phi"]), float(r["eps"] or 0.0))


bases = {}
for axis, names, column in (("mu", ("flat_mu-base", "mu-base"), "mu_base"),
                            ("e", ("flat_e-base", "e-base"), "e_base")):
    for name in names:
        for r in read(name):
            b = bases.setdefault(key(r), {"Ra": float(r["Ra"])})
            b["sigma_" + axis] = r["sigma_" + axis]
            state = r["flow_state"]
            ratio = r["ratio"] or (r["last_state_ratio"] if state != "arrested" else "")
            b["%s%s" % (axis, r[column])] = (state, ratio)
if not bases:
    sys.exit("fig15_2d_table.py: no results.csv under " + out)


def short(cell):
    if cell is None:
        return "-"
    state, ratio = cell
    mark = {"steady": "", "accelerating": " (acc.)", "arrested": "arrested", "unsteady": " (unst.)"}.get(state, state)
    return ("%.3f" % float(ratio) + mark) if ratio else mark


rows = sorted(bases.items(), key=lambda kv: (kv[1]["Ra"], kv[0]))
fields = ["base_type", "Phi", "eps", "Ra", "sigma_mu", "sigma_e"] + [
    "%s_%s_%s" % (a, v, w) for a in ("mu", "e") for v in ("0.1", "0.5", "1") for w in ("state", "ratio")]
with open(os.path.join(out, "bases.csv.tmp"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(fields)
    for (btype, phi, eps), b in rows:
        line = [btype, "%g" % phi, "%g" % eps, "%.6g" % b["Ra"], b.get("sigma_mu", ""), b.get("sigma_e", "")]
        for a in ("mu", "e"):
            for v in ("0.1", "0.5", "1"):
                state, ratio = b.get(a + v, ("", ""))
                line += [state, ratio]
        w.writerow(line)
os.replace(os.path.join(out, "bases.csv.tmp"), os.path.join(out, "bases.csv"))

md = ["| base | R_a | sigma_mu | mu-base 0.1 / 0.5 / 1 | sigma_e | e-base 0.1 / 0.5 / 1 |",
      "|---|---|---|---|---|---|"]
for (btype, phi, eps), b in rows:
    name = "flat" if btype == "flat" else "Phi %g, eps %g" % (phi, eps)
    fmt = lambda s: ("%.3f" % float(s)) if s else "-"
    md.append("| %s | %.3f | %s | %s | %s | %s |" % (
        name, b["Ra"], fmt(b.get("sigma_mu", "")), " / ".join(short(b.get("mu" + v)) for v in ("0.1", "0.5", "1")),
        fmt(b.get("sigma_e", "")), " / ".join(short(b.get("e" + v)) for v in ("0.1", "0.5", "1"))))
with open(os.path.join(out, "table.md.tmp"), "w") as f:
    f.write("\n".join(md) + "\n")
os.replace(os.path.join(out, "table.md.tmp"), os.path.join(out, "table.md"))

gp = figure_files.header("fig15_2d_table.py", size="720,520")
for axis in ("mu", "e"):
    gp.append("$%s << EOD" % axis.upper())
    gp += ["%.6g %s" % (b["Ra"], b["sigma_" + axis]) for _, b in rows if b.get("sigma_" + axis)]
    gp.append("EOD")
gp += figure_files.svg("sigma_mu_e_vs_Ra.svg", [
       "set title '2D, Set 11 and the flat plane at 25°: σ_μ and σ_e against R_a (Fig. 15)'",
       "set xlabel 'R_a'", "set ylabel 'standard deviation of v_{xb}/v_{xs}'", "set xrange [-0.03:1.03]",
       "set arrow from %(Ra_slip_below)g, graph 0 to %(Ra_slip_below)g, graph 1 nohead dt 3 lc rgb 'gray40'" % LIMITS,
       "set arrow from %(Ra_non_slip_from)g, graph 0 to %(Ra_non_slip_from)g, graph 1 nohead dt 2 lc rgb 'gray40'"
       % LIMITS,
       "plot $MU using 1:2 with points pt 7 lc rgb '#c0392b' title 'σ_μ (μ-base 0.1, 0.5, 1)', "
       "$E using 1:2 with points pt 6 lc rgb '#2a5f9f' title 'σ_e (e-base 0.1, 0.5, 1)'"])
figure_files.write(out, gp)
print("\n".join(md))
