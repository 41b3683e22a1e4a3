#!/usr/bin/env python3
"""Fig. 13's zone boundaries from sweeps of ordered 2D lines (Set 11): per
inclination, where the measured basal condition changes from slip to
non-slip along R_a. Reads results.csv files of `sweep` (columns Phi,
theta_deg, eps, Ra, flow_state, ratio) and writes, in OUT_DIR, zones.csv,
README.md (the table), figures.gp and phase_zones.svg.

  python3 scripts/fig13_zones.py OUT_DIR RESULTS.csv [RESULTS.csv ...]

Definitions (the paper draws its boundaries "based on fitted trend-lines"
and gives no procedure):
- a case is non-slip when its steady v_xb/v_xs < 0.1 (the sweeps' measured
  class), slip otherwise; arrested and unsteady flows are left out (no
  steady ratio);
- a base whose gaps are at least the most stable void, eps >= Phi
  (L_ij >= (1 + Phi) d), is left out: every gap holds a flow disc whole, so
  the flow runs over the dense line those discs make, which R_a does not
  describe (data/results/README.md, Fig. 12 in 2D);
- per inclination, b_nonslip is the smallest R_a of a non-slip case (every
  case below it slips) and b_slip the largest R_a of a slip case (every case
  above it is non-slip). Zone II spans the two: when b_slip < b_nonslip the
  data only bracket the transition there (no case inside), when
  b_slip > b_nonslip both classes occur in it (a mixed zone, as the paper's
  Zone II). With one class only, the zone is below or above every case.
A later case with the same (theta, Phi, eps) replaces an earlier one (list
the files oldest first).
"""
import csv
import os
import sys

import figure_files

# Measured class: core/chute/chute_output.hpp's non_slip_ratio (the
# summaries' non_slip_measured); the R_a thresholds from the file the
# programs read.
NON_SLIP_RATIO = 0.1
LIMITS = figure_files.slip_thresholds()
out = sys.argv[1]
cases = {}
for path in sys.argv[2:]:
    for r in csv.DictReader(open(path)):
        if r["flow_state"] != "steady" or not r["ratio"]:
            continue
        phi, eps = float(r["Phi"]), float(r["eps"])
        if eps >= phi - 1e-12:
            continue
        cases[(float(r["theta_deg"]), phi, eps)] = (float(r["Ra"]), float(r["ratio"]))
if not cases:
    sys.exit("fig13_zones.py: no steady case in " + ", ".join(sys.argv[2:]))

rows = []
for theta in sorted({k[0] for k in cases}):
    here = [v for k, v in cases.items() if k[0] == theta]
    slip = [ra for ra, ratio in here if ratio >= NON_SLIP_RATIO]
    non = [ra for ra, ratio in here if ratio < NON_SLIP_RATIO]
    b_non = min(non) if non else None
    b_slip = max(slip) if slip else None
    if b_non is None or b_slip is None:
        kind = "non-slip only" if b_slip is None else "slip only"
    else:
        kind = "mixed" if b_slip > b_non else "bracket"
    rows.append({"theta_deg": theta, "cases": len(here), "slip": len(slip), "non_slip": len(non),
                 "b_nonslip": b_non, "b_slip": b_slip, "zone_II": kind})

os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "zones.csv.tmp"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if v is None else ("%.4g" % v if isinstance(v, float) else v)) for k, v in r.items()})
os.replace(os.path.join(out, "zones.csv.tmp"), os.path.join(out, "zones.csv"))

gp = figure_files.header("fig13_zones.py", key="outside bottom center horizontal maxcols 2") + [
      "$NS << EOD"] + ["%g %g" % (v[0], k[0]) for k, v in sorted(cases.items()) if v[1] < NON_SLIP_RATIO] + [
      "EOD", "$SL << EOD"] + ["%g %g" % (v[0], k[0]) for k, v in sorted(cases.items()) if v[1] >= NON_SLIP_RATIO] + [
      "EOD", "$Z << EOD"]
for r in rows:
    if r["b_nonslip"] is not None and r["b_slip"] is not None:
        lo, hi = sorted((r["b_nonslip"], r["b_slip"]))
        gp.append("%g %g %g %g" % ((lo + hi) / 2, r["theta_deg"], lo, hi))
gp += ["EOD"] + figure_files.svg("phase_zones.svg", [
       "set title '2D: measured basal condition and zone II per inclination (Fig. 13)'",
       "set xlabel 'R_a'", "set ylabel 'θ (deg)'", "set xrange [0.3:1.02]", "set offsets 0, 0, 1, 1",
       "set arrow from %(Ra_slip_below)g, graph 0 to %(Ra_slip_below)g, graph 1 nohead dt 3 lc rgb 'gray40'" % LIMITS,
       "set arrow from %(Ra_non_slip_from)g, graph 0 to %(Ra_non_slip_from)g, graph 1 nohead dt 2 lc rgb 'gray40'" % LIMITS,
       "plot $Z using 1:2:3:4 with xerrorbars lw 6 lc rgb '#f2c14e' pt -1 title 'zone II (between b_{slip} and b_{non-slip})', "
       "$NS using 1:2 with points pt 7 lc rgb '#2a7f3f' title 'non-slip (v_{xb}/v_{xs} < %g)', " % NON_SLIP_RATIO +
       "$SL using 1:2 with points pt 6 lc rgb '#c0392b' title 'slip', "
       "NaN with lines dt 3 lc rgb 'gray40' title 'paper (3D, 30°): %(Ra_slip_below)g', "
       "NaN with lines dt 2 lc rgb 'gray40' title 'paper (3D, 30°): %(Ra_non_slip_from)g'" % LIMITS])
figure_files.write(out, gp)

fmt = lambda x: "-" if x is None else "%.3f" % x
md = ["# Fig. 13 in 2D: zone II per inclination",
      "",
      "Written by `python3 scripts/fig13_zones.py %s %s` (definitions in the" % (out, " ".join(sys.argv[2:])),
      "script: non-slip when `v_xb/v_xs < %g`; bases with `eps >= Phi`, whose" % NON_SLIP_RATIO,
      "gaps each hold a flow disc whole, left out; `b_nonslip` the smallest",
      "`R_a` of a non-slip case, `b_slip` the largest of a slip case).",
      "",
      "| theta | cases | slip / non-slip | b_nonslip | b_slip | zone II |",
      "|---|---|---|---|---|---|"]
for r in rows:
    md.append("| %g deg | %d | %d / %d | %s | %s | %s |" % (r["theta_deg"], r["cases"], r["slip"], r["non_slip"],
                                                         fmt(r["b_nonslip"]), fmt(r["b_slip"]), r["zone_II"]))
with open(os.path.join(out, "README.md.tmp"), "w") as f:
    f.write("\n".join(md) + "\n")
os.replace(os.path.join(out, "README.md.tmp"), os.path.join(out, "README.md"))
print("\n".join(md))
