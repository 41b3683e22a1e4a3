"""The screening of data/results/paper_3d/screen (paper/discrepancies_3d/run_screen.sh)
as one table: every case's R_a and its v_xb/v_xs at 1, 2, 3, 4 and 6 s after
the tilt, then, per candidate, which of the paper's 3D findings it
reproduces:

(a) Phi = 2 slips at about 0.7 whatever H_b (both Phi = 2 bases in 0.5-0.9);
(b) Phi = 0.5 is non-slip (below the summary's non-slip ratio, 0.1);
(c) Phi = 1 slips least at H_b = 1.8 d, considerably (above 0.2) at 1.0 and 2.0 d;
(d) Fig. 15: the base's mu immaterial, its e decisive, on the slip base
    (sigma_e above sigma_mu, sigma the standard deviation of the ratio over
    0.1, 0.5, 1);
(e) the flat plane's plug at mu = 0.1 (ratio above 0.9).

The ratio at a time is that of the means of v_xb and v_xs over the samples
of timeseries.csv within 0.1 s of it (about 36 samples), so that one noisy
sample does not decide; the summary's `ratio_after_tilt` gives the sample
nearest each time itself.

    python3 paper/discrepancies_3d/table_screen.py data/results/paper_3d/screen   # writes table.md there
"""
import csv
import json
import math
import os
import statistics
import sys

TIMES = [1.0, 2.0, 3.0, 4.0, 6.0]
HALF_WIDTH = 0.1
BASES = ["phi2_hb1.0", "phi2_hb1.8", "phi1_hb1.0", "phi1_hb1.8", "phi1_hb2.0", "phi0.5_hb1.8", "flat"]
NON_SLIP = 0.1


def ratios_at(case_dir, tilt):
    """{t: ratio of the mean v_xb and v_xs within HALF_WIDTH of tilt + t} (None where no sample)."""
    rows = []
    with open(os.path.join(case_dir, "timeseries.csv")) as f:
        for r in csv.DictReader(f):
            try:
                rows.append((float(r["time_s"]), float(r["v_xb"]), float(r["v_xs"])))
            except (KeyError, ValueError):
                continue
    out = {}
    for t in TIMES:
        near = [(b, s) for (time, b, s) in rows
                if abs(time - tilt - t) <= HALF_WIDTH and math.isfinite(b) and math.isfinite(s)]
        vs = sum(s for _, s in near)
        out[t] = sum(b for b, _ in near) / vs if near and vs != 0 else None
    return out


def load(keep):
    cases = {}
    root = os.path.join(keep, "cases")
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        d = os.path.join(root, name)
        if name.endswith(".tmp") or not os.path.isfile(os.path.join(d, "summary.json")):
            continue
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        candidate, base = name.split("__")
        cases[name] = {"candidate": candidate, "base": base, "Ra": s.get("Ra"), "class": s.get("predicted_class"),
                       "state": s["flow_state"], "ratios": ratios_at(d, s["tilt_time"]),
                       "v_xs_last": (s.get("last_state") or {}).get("v_xs"),
                       "n_flow": s["n_flow"], "run_time_min": s["run_time"] / 60.0,
                       "warnings": len(s.get("warnings", []))}
    return cases


def num(v, digits=3):
    return "-" if v is None else ("%.*f" % (digits, v))


def final(cases, candidate, base):
    c = cases.get("%s__%s" % (candidate, base))
    return None if c is None else c["ratios"][TIMES[-1]]


def verdicts(cases, candidate):
    """(a)-(e) for one candidate: 'yes', 'no' or '-' (cases missing)."""
    def yes_no(ok):
        return "-" if ok is None else ("yes" if ok else "no")
    p2 = [final(cases, candidate, b) for b in ("phi2_hb1.0", "phi2_hb1.8")]
    a = None if None in p2 else all(0.5 <= r <= 0.9 for r in p2)
    r05 = final(cases, candidate, "phi0.5_hb1.8")
    b = None if r05 is None else r05 < NON_SLIP
    p1 = [final(cases, candidate, x) for x in ("phi1_hb1.0", "phi1_hb1.8", "phi1_hb2.0")]
    c = None if None in p1 else (p1[1] < p1[0] and p1[1] < p1[2] and p1[0] > 0.2 and p1[2] > 0.2)
    mu = [final(cases, candidate + "_mu0.1", "phi2_hb1.8"), final(cases, candidate, "phi2_hb1.8"),
          final(cases, candidate + "_mu1", "phi2_hb1.8")]
    e = [final(cases, candidate + "_e0.1", "phi2_hb1.8"), final(cases, candidate, "phi2_hb1.8"),
         final(cases, candidate + "_e1", "phi2_hb1.8")]
    sigma = None
    d = None
    if None not in mu and None not in e:
        sigma = (statistics.pstdev(mu), statistics.pstdev(e))
        d = sigma[1] > sigma[0]
    plug = final(cases, candidate + "_mu0.1", "flat")
    e_ok = None if plug is None else plug > 0.9
    return [yes_no(a), yes_no(b), yes_no(c), yes_no(d), yes_no(e_ok)], sigma


def main(keep):
    cases = load(keep)
    lines = ["# The reduced-size screening (15 x 5 d_p, 30 d_p of flow, 30 deg)", "",
             "Written by `paper/discrepancies_3d/table_screen.py` from `cases/` (`paper/discrepancies_3d/run_screen.sh`). "
             "v_xb/v_xs at each time after the tilt: the ratio of the means of v_xb and v_xs over the "
             "samples within 0.1 s of it. R_a: the case's base (geometric convention, flat substrate).", "",
             "| case | R_a | class | 1 s | 2 s | 3 s | 4 s | 6 s | state at 6 s | v_xs at 6 s, m/s | min |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, c in sorted(cases.items(), key=lambda kv: (kv[1]["candidate"], BASES.index(kv[1]["base"])
                                                         if kv[1]["base"] in BASES else 99)):
        lines.append("| %s | %s | %s | %s | %s | %s | %.1f |" % (
            name, num(c["Ra"]), c["class"] or "-", " | ".join(num(c["ratios"][t]) for t in TIMES), c["state"],
            num(c["v_xs_last"], 2), c["run_time_min"]))
    lines += ["", "## What each candidate reproduces", "",
              "(a) Phi = 2 at about 0.7 whatever H_b (both in 0.5-0.9 at 6 s); (b) Phi = 0.5 non-slip (below "
              "0.1); (c) Phi = 1 least slip at 1.8 d, above 0.2 at 1.0 and 2.0 d; (d) Fig. 15: sigma_e above "
              "sigma_mu on the Phi = 2, H_b = 1.8 d base; (e) the flat plane's plug at mu = 0.1 (above 0.9). "
              "'-': not run yet.", "",
              "| candidate | (a) | (b) | (c) | (d) | (e) | sigma_mu | sigma_e | Phi = 2: 1.0 d, 1.8 d | "
              "Phi = 1: 1.0, 1.8, 2.0 d | Phi = 0.5 | flat |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    candidates = sorted({c["candidate"] for c in cases.values()
                         if not any(c["candidate"].endswith(s) for s in ("_mu0.1", "_mu1", "_e0.1", "_e1"))})
    for cand in candidates:
        v, sigma = verdicts(cases, cand)
        lines.append("| %s | %s | %s | %s | %s, %s | %s | %s | %s |" % (
            cand, " | ".join(v), num(sigma[0]) if sigma else "-", num(sigma[1]) if sigma else "-",
            num(final(cases, cand, "phi2_hb1.0")), num(final(cases, cand, "phi2_hb1.8")),
            ", ".join(num(final(cases, cand, b)) for b in ("phi1_hb1.0", "phi1_hb1.8", "phi1_hb2.0")),
            num(final(cases, cand, "phi0.5_hb1.8")), num(final(cases, cand, "flat"))))
    tmp = os.path.join(keep, "table.md.%d.tmp" % os.getpid())
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, os.path.join(keep, "table.md"))
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: paper/discrepancies_3d/table_screen.py DIR (data/results/paper_3d/screen)")
    main(sys.argv[1])
