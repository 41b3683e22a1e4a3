#!/usr/bin/env python3
"""Fig. 13's zone boundaries from chute sweeps: per inclination, where the
measured basal condition changes from slip to non-slip along R_a. Reads
results.csv files of `sweep` (columns case, Phi, theta_deg, Ra,
flow_state, ratio, last_state_ratio; eps for the 2D lines of Set 11) and
writes, in OUT_DIR, zones.csv, README.md (the table), figures.gp and
phase_zones.svg.

  python3 paper/fig13/table.py [--dim 3] [--last-states] [--made-by COMMAND] OUT_DIR RESULTS.csv [...]

--made-by: the command README.md names as its maker (default: this one).

Definitions (the paper draws its boundaries "based on fitted trend-lines"
and gives no procedure):
- a case is non-slip when its steady v_xb/v_xs < 0.1 (the sweeps' measured
  class), slip otherwise; arrested and unsteady flows are left out (no
  steady ratio). With --last-states, a flow still accelerating at the end
  of its run counts with the ratio of its last state (last_state_ratio),
  drawn open and counted apart in the table: the paper's 3D flows at
  30 deg, which here need 13 s to become steady (data/results/steady_3d),
  run for the paper's 6 s;
- a base every void of whose top layer traps a flow particle is left out
  (results.csv's open_fraction_s = 1: each void at least the most stable
  one, so the flow runs over the particles trapped there, which R_a does
  not describe; data/results/README.md, Fig. 12 in 2D): in 2D the lines
  with eps >= Phi (L_ij >= (1 + Phi) d), in 3D the optimal packings (one or
  two layers, R_a = 1 of the bare base). For a results.csv of format 1
  (without that column) the same bases by their recipe: eps >= Phi in
  2D, base type optimal in 3D. Every other base counts (its trapped
  particles, a part of its voids, are in its summary);
- per inclination, b_nonslip is the smallest R_a of a non-slip case (every
  case below it slips) and b_slip the largest R_a of a slip case (every case
  above it is non-slip). Zone II spans the two: when b_slip < b_nonslip the
  data only bracket the transition there (no case inside), when
  b_slip >= b_nonslip both classes occur in it (a mixed zone, as the paper's
  Zone II). With one class only, the zone is below or above every case.
A later case with the same (theta, Phi, eps) in 2D, the same theta and
the same words of its case name but the angle in 3D (one configuration:
a run copied into two sweeps counts once),
replaces an earlier one (list the files oldest first), except that a
last state does not replace a steady state.
"""
import csv
import os
import sys
import textwrap

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))  # figure_files
import figure_files  # noqa: E402

# Measured class: core/chute/chute_output.hpp's non_slip_ratio (the
# summaries' non_slip_measured); the R_a thresholds from the file the
# programs read.
NON_SLIP_RATIO = 0.1


def traps_everywhere(r, dim):
    """Every void of the base's top layer traps a flow particle (above): by open_fraction_s, else by recipe."""
    if r.get("open_fraction_s"):
        return float(r["open_fraction_s"]) >= 1.0 - 1e-12
    if dim == 2:
        return float(r["eps"]) >= float(r["Phi"]) - 1e-12
    return "base-type-optimal" in r["case"]


LIMITS = figure_files.slip_thresholds()
args = sys.argv[1:]
dim, last_states, made_by = 2, False, "python3 paper/fig13/table.py " + " ".join(sys.argv[1:])
while args and args[0].startswith("--"):
    opt = args.pop(0)
    if opt == "--last-states":
        last_states = True
    elif opt == "--made-by" and args:
        made_by = args.pop(0)
    elif opt == "--dim" and args and args[0] in ("2", "3"):
        dim = int(args.pop(0))
    else:
        sys.exit("paper/fig13/table.py: unknown option %s (--dim 2|3, --last-states, --made-by COMMAND)" % opt)
if len(args) < 2:
    sys.exit(__doc__)
out, files = args[0], args[1:]
cases = {}  # key -> (Ra, ratio, steady)
for path in files:
    for r in csv.DictReader(open(path)):
        if r["flow_state"] == "steady" and r["ratio"]:
            ratio, steady = float(r["ratio"]), True
        elif last_states and r["flow_state"] == "accelerating" and r.get("last_state_ratio"):
            ratio, steady = float(r["last_state_ratio"]), False
        else:
            continue
        if traps_everywhere(r, dim):
            continue
        if dim == 2:
            key = (float(r["theta_deg"]), float(r["Phi"]), float(r["eps"]))
        else:
            # The case name's words but its angle, in any order: Set 4's
            # hb-1.8_phi-1_seed1 is Set 10's phi-1_hb-1.8_theta-28_seed1.
            key = (float(r["theta_deg"]),
                   frozenset(w for w in r["case"].split("_") if not w.startswith("theta-")))
        if key in cases and cases[key][2] and not steady:
            continue  # a steady state outranks a last state of the same flow
        cases[key] = (float(r["Ra"]), ratio, steady)
if not cases:
    sys.exit("paper/fig13/table.py: no %scase in %s" % ("" if last_states else "steady ", ", ".join(files)))

rows = []
for theta in sorted({k[0] for k in cases}):
    here = [v for k, v in cases.items() if k[0] == theta]
    slip = [ra for ra, ratio, _ in here if ratio >= NON_SLIP_RATIO]
    non = [ra for ra, ratio, _ in here if ratio < NON_SLIP_RATIO]
    b_non = min(non) if non else None
    b_slip = max(slip) if slip else None
    if b_non is None or b_slip is None:
        kind = "non-slip only" if b_slip is None else "slip only"
    else:
        kind = "mixed" if b_slip >= b_non else "bracket"
    rows.append({"theta_deg": theta, "cases": len(here), "last_states": sum(not st for _, _, st in here),
                 "slip": len(slip), "non_slip": len(non),
                 "b_nonslip": b_non, "b_slip": b_slip, "zone_II": kind})

os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "zones.csv.tmp"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if v is None else ("%.4g" % v if isinstance(v, float) else v)) for k, v in r.items()})
os.replace(os.path.join(out, "zones.csv.tmp"), os.path.join(out, "zones.csv"))



def points(non_slip, steady):
    """The (R_a, theta) of the cases of one class, steady or last states."""
    return ["%g %g" % (v[0], k[0]) for k, v in sorted(cases.items())
            if (v[1] < NON_SLIP_RATIO) == non_slip and v[2] == steady]


gp = figure_files.header("paper/fig13/table.py", key="outside bottom center horizontal maxcols 2") + (
      ["$NS << EOD"] + points(True, True) + ["EOD", "$SL << EOD"] + points(False, True) + ["EOD"] +
      ["$NSL << EOD"] + points(True, False) + ["EOD", "$SLL << EOD"] + points(False, False) + ["EOD"] +
      ["$Z << EOD"])
for r in rows:
    if r["b_nonslip"] is not None and r["b_slip"] is not None:
        lo, hi = sorted((r["b_nonslip"], r["b_slip"]))
        gp.append("%g %g %g %g" % ((lo + hi) / 2, r["theta_deg"], lo, hi))
gp += ["EOD"] + figure_files.svg("phase_zones.svg", [
       "set title '%dD: measured basal condition and zone II per inclination (Fig. 13)'" % dim,
       "set xlabel 'R_a'", "set ylabel 'θ (deg)'", "set xrange [0.3:1.02]", "set offsets 0, 0, 1, 1",
       "set arrow from %(Ra_slip_below)g, graph 0 to %(Ra_slip_below)g, graph 1 nohead dt 3 lc rgb 'gray40'" % LIMITS,
       "set arrow from %(Ra_non_slip_from)g, graph 0 to %(Ra_non_slip_from)g, graph 1 nohead dt 2 lc rgb 'gray40'" % LIMITS,
       "plot $Z using 1:2:3:4 with xerrorbars lw 6 lc rgb '#f2c14e' pt -1 title 'zone II (between b_{slip} and b_{non-slip})', "
       "$NS using 1:2 with points pt 7 lc rgb '#2a7f3f' title 'non-slip (v_{xb}/v_{xs} < %g)', " % NON_SLIP_RATIO +
       "$SL using 1:2 with points pt 5 lc rgb '#c0392b' title 'slip', " +
       ("$NSL using 1:2 with points pt 6 lc rgb '#2a7f3f' title 'non-slip, last state (accelerating)', "
        "$SLL using 1:2 with points pt 4 lc rgb '#c0392b' title 'slip, last state (accelerating)', "
        if last_states else "") +
       "NaN with lines dt 3 lc rgb 'gray40' title 'paper (3D, 30°): %(Ra_slip_below)g', "
       "NaN with lines dt 2 lc rgb 'gray40' title 'paper (3D, 30°): %(Ra_non_slip_from)g'" % LIMITS])
figure_files.write(out, gp)

fmt = lambda x: "-" if x is None else "%.3f" % x
defs = ("Written by `%s` (definitions in paper/fig13/table.py: non-slip when `v_xb/v_xs < %g`; " %
        (made_by, NON_SLIP_RATIO) +
        "bases every void of whose top layer holds a flow particle whole left out (%s); " %
        ("`eps >= Phi`" if dim == 2 else "the optimal packings") +
        "`b_nonslip` the smallest `R_a` of a non-slip case, `b_slip` the largest of a slip case" +
        ("; flows still accelerating at the end counted with their last state" if last_states else "") + ").")
md = ["# Fig. 13 in %dD: zone II per inclination" % dim, ""] + textwrap.wrap(defs, 74) + [
      "",
      "| theta | cases (of them last states) | slip / non-slip | b_nonslip | b_slip | zone II |",
      "|---|---|---|---|---|---|"]
for r in rows:
    md.append("| %g deg | %d (%d) | %d / %d | %s | %s | %s |" % (
        r["theta_deg"], r["cases"], r["last_states"], r["slip"], r["non_slip"],
        fmt(r["b_nonslip"]), fmt(r["b_slip"]), r["zone_II"]))
with open(os.path.join(out, "README.md.tmp"), "w") as f:
    f.write("\n".join(md) + "\n")
os.replace(os.path.join(out, "README.md.tmp"), os.path.join(out, "README.md"))
print("\n".join(md))
