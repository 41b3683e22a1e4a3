#!/usr/bin/env python3
"""Collects the `dem3d base --json` reports of paper/fig14/run.sh into
the paper's Fig. 14 (R_p against R_a, horizontal bars: the standard
deviation of the local roughness R_aij of the top particle layer, Eq. 8a)
and the geometric check of Set 6 (R_a of the Phi = 2 poured bases at every
H_b over five seeds). Writes, in OUT_DIR: bases.csv (one row a base),
by_hb.csv (mean and standard deviation over the seeds), figures.gp and the
SVGs gnuplot makes from it, and README.md (the Markdown tables).

  python3 paper/fig14/table.py WORK_DIR OUT_DIR
"""
import csv
import glob
import json
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))  # figure_files
import figure_files  # noqa: E402

work, out = sys.argv[1], sys.argv[2]
LIMITS = figure_files.slip_thresholds()
SET_OF_PHI = {0.4: 1, 0.5: 2, 0.67: 3, 1.0: 4, 1.25: 5, 2.0: 6}
NAME = re.compile(r"phi([0-9.]+)_hb([0-9.]+)_seed([0-9]+)\.json$")

rows = []
for path in sorted(glob.glob(os.path.join(work, "phi*_hb*_seed*.json"))):
    m = NAME.search(path)
    if not m:
        continue
    j = json.load(open(path))
    layers = [l for l in j["roughness"]["layers"] if l["kind"] == "particles"]
    top = layers[-1]
    phi = float(m.group(1))
    rows.append({
        "set": SET_OF_PHI[phi], "phi": phi, "hb_target": float(m.group(2)),
        "seed": int(m.group(3)), "Hb_over_d": j["Hb_over_d"],
        "layers": len(layers), "eta_s": top["eta"], "Ra": j["Ra"], "Rp": j["Rp"],
        "top_Raij_mean": top["Ra_mean"], "top_Raij_std": top["Ra_std"],
        "top_Raij_min": top["Ra_min"], "top_Raij_max": top["Ra_max"],
        "class": j["class"], "particles": j["particles"],
    })
if not rows:
    sys.exit("paper/fig14/table.py: no base reports in " + work)
failed = sorted(os.path.basename(p)[:-len(".json.log")]
                for p in glob.glob(os.path.join(work, "*.json.log"))
                if not os.path.exists(p[:-len(".log")]) and os.path.getsize(p) > 0)
rows.sort(key=lambda r: (r["phi"], r["hb_target"], r["seed"]))

os.makedirs(out, exist_ok=True)


def write_csv(name, table):
    tmp = os.path.join(out, name + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in table:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    os.replace(tmp, os.path.join(out, name))


def mean_sd(values):
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


write_csv("bases.csv", rows)
groups = {}
for r in rows:
    groups.setdefault((r["phi"], r["hb_target"]), []).append(r)
by_hb = []
for (phi, hb), g in sorted(groups.items()):
    ra, ra_sd = mean_sd([r["Ra"] for r in g])
    rp, rp_sd = mean_sd([r["Rp"] for r in g])
    classes = [r["class"] for r in g]
    by_hb.append({
        "set": SET_OF_PHI[phi], "phi": phi, "hb_target": hb, "seeds": len(g),
        "Hb_over_d": statistics.fmean(r["Hb_over_d"] for r in g),
        "eta_s": statistics.fmean(r["eta_s"] for r in g),
        "Ra_mean": ra, "Ra_sd": ra_sd, "Rp_mean": rp, "Rp_sd": rp_sd,
        "Ra_min": min(r["Ra"] for r in g), "Ra_max": max(r["Ra"] for r in g),
        "non_slip": classes.count("non-slip"), "transition": classes.count("transition"),
        "slip": classes.count("slip"),
    })
write_csv("by_hb.csv", by_hb)

# Figures (gnuplot, as the sweeps' figures.gp).
phis = sorted({r["phi"] for r in rows})
gp = figure_files.header("paper/fig14/table.py", key="outside bottom center horizontal maxcols 3")
for i, phi in enumerate(phis):
    gp.append("$B%d << EOD" % i)
    gp += ["%.6g %.6g %.6g" % (r["Ra"], r["Rp"], r["top_Raij_std"]) for r in rows if r["phi"] == phi]
    gp.append("EOD")
    gp.append("$H%d << EOD" % i)
    gp += ["%.6g %.6g %.6g" % (g["Hb_over_d"], g["Ra_mean"], g["Ra_sd"]) for g in by_hb if g["phi"] == phi]
    gp.append("EOD")
gp += figure_files.svg("Rp_vs_Ra.svg", [
       "set title 'Fig. 14: R_p against R_a, poured bases of Sets 1-6 (bars: std of the top layer R_{aij})'",
       "set xlabel 'R_a'", "set ylabel 'R_p'", "set xrange [0.3:1.02]", "set yrange [0.3:1.02]",
       "plot " + ", ".join(
           ["$B%d using 1:2:3 with xerrorbars pt 7 ps 0.6 title 'Set %d, {/Symbol F} = %g'"
            % (i, SET_OF_PHI[phi], phi) for i, phi in enumerate(phis)]
           + ["x with lines dt 2 lc rgb 'black' title '1:1'",
              "%(Rp_non_slip_above)g with lines dt 3 lc rgb 'gray40' title 'R_p = %(Rp_non_slip_above)g (non-slip, III.F)'"
              % LIMITS])])
gp += figure_files.svg("Ra_vs_Hb.svg", [
       "set title 'R_a of the poured bases against H_b (mean and std over the seeds)'",
       "set xlabel 'H_b/d'", "set ylabel 'R_a'", "set xrange [0.95:2.05]", "set yrange [0.3:1.02]",
       "plot " + ", ".join(
           ["$H%d using 1:2:3 with yerrorlines pt 7 ps 0.6 title 'Set %d, {/Symbol F} = %g'"
            % (i, SET_OF_PHI[phi], phi) for i, phi in enumerate(phis)]
           + ["%(Ra_non_slip_from)g with lines dt 2 lc rgb 'black' title 'R_a = %(Ra_non_slip_from)g (non-slip above)'"
              % LIMITS,
              "%(Ra_slip_below)g with lines dt 3 lc rgb 'black' title 'R_a = %(Ra_slip_below)g (slip below)'" % LIMITS])])
figure_files.write(out, gp)

# Markdown tables.
md = ["# Fig. 14 and the Set 6 check: poured bases from `dem3d base` alone",
      "",
      "Written by `python3 paper/fig14/table.py` from the reports of",
      "`bash paper/fig14/run.sh`: one `dem3d base --type poured --phi PHI --hb HB",
      "--base-seed SEED --json` a base, poured on one thread (older ones with",
      "`--threads 1`, the same thing).",
      "`bases.csv`: one row a base; `by_hb.csv`: mean and standard deviation",
      "over the seeds. `top_Raij_std` is the standard deviation of the local",
      "roughness of the top particle layer (the bars of Fig. 14).",
      "",
      "| Set | Phi | H_b/d | seeds | eta_s | R_a (mean +- sd) | R_a min..max | R_p (mean +- sd) | classes (non-slip/transition/slip) |",
      "|---|---|---|---|---|---|---|---|---|"]
for g in by_hb:
    md.append("| %d | %g | %.3f | %d | %.3f | %.3f +- %.3f | %.3f..%.3f | %.3f +- %.3f | %d/%d/%d |" % (
        g["set"], g["phi"], g["Hb_over_d"], g["seeds"], g["eta_s"], g["Ra_mean"], g["Ra_sd"],
        g["Ra_min"], g["Ra_max"], g["Rp_mean"], g["Rp_sd"], g["non_slip"], g["transition"], g["slip"]))
diff = [r["Rp"] - r["Ra"] for r in rows]
inside = sum(1 for r in rows if abs(r["Rp"] - r["Ra"]) <= r["top_Raij_std"])
md += ["",
       "Over all %d bases: R_p - R_a mean %+.3f, sd %.3f, min %+.3f, max %+.3f; R_p above R_a"
       " for %d; the 1:1 line passes through the bar (|R_p - R_a| <= top-layer sd of R_aij)"
       " for %d." % (len(rows), statistics.fmean(diff), statistics.pstdev(diff), min(diff),
                     max(diff), sum(1 for x in diff if x > 0), inside)]
if failed:
    md += ["", "Failed (no report; the last line of each log):", ""]
    md += ["- %s: %s" % (name, open(os.path.join(work, name + ".json.log")).read().strip().splitlines()[-1])
           for name in failed]
with open(os.path.join(out, "README.md.tmp"), "w") as f:
    f.write("\n".join(md) + "\n")
os.replace(os.path.join(out, "README.md.tmp"), os.path.join(out, "README.md"))
print("\n".join(md))
