#!/usr/bin/env python3
"""Compares the runs of validation/lammps/run.sh: this engine against
LAMMPS on the same flows from the same settled state. Prints Markdown.

  python3 validation/lammps/compare.py data/results/lammps_validation
"""
import csv
import json
import math
import os
import statistics
import sys

root = sys.argv[1]


def load(name):
    d = os.path.join(root, name)
    if not os.path.exists(os.path.join(d, "summary.json")):
        return None
    s = json.load(open(os.path.join(d, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(d, "timeseries.csv"))))
    prof = list(csv.DictReader(open(os.path.join(d, "profile.csv"))))
    wall = None
    if os.path.exists(os.path.join(d, "wall_seconds")):
        wall = float(open(os.path.join(d, "wall_seconds")).read())
    return {"s": s, "rows": rows, "prof": prof, "wall": wall, "dir": d}


def series(run, key):
    t0 = run["s"]["tilt_time"]
    return [(float(r["time_s"]) - t0, float(r[key])) for r in run["rows"] if float(r["time_s"]) >= t0 - 1e-12]


def at(ser, t):
    for (ta, a), (tb, b) in zip(ser, ser[1:]):
        if ta <= t <= tb:
            return a + (b - a) * (t - ta) / (tb - ta) if tb > ta else a
    if ser and abs(t - ser[-1][0]) < 1e-3:  # the last sample, to round-off
        return ser[-1][1]
    return float("nan")


def profile_at(run, y_dp, key="vx_m_s"):
    p = run["prof"]
    ys = [float(r["y_over_dp"]) for r in p]
    vs = [float(r[key]) for r in p]
    return at(list(zip(ys, vs)), y_dp)


def num(v, f):
    """A number in format `f`, or "-" for a missing one."""
    return format(v, f) if isinstance(v, (int, float)) else "-"


def profile_kind(r):
    """What a run's profile.csv is: its measurement window's average where
    steady, else the instantaneous profile of its last state."""
    s = r["s"]
    if s.get("steady") and s.get("measure_window"):
        w0, w1 = (x - s["tilt_time"] for x in s["measure_window"])
        return f"averaged over its measurement window, {w0:.2f}-{w1:.2f} s"
    return f"of its last state (instantaneous) at {float(r['rows'][-1]['time_s']) - s['tilt_time']:.3f} s"


def compare_transient(a_name, b_name, title, every=0.1):
    """Mean velocity and kinetic energy of two runs every `every` s after
    the tilt, and their velocity profiles (profile_kind)."""
    a, b = load(a_name), load(b_name)
    if not a or not b:
        print(f"### {title}\n\nnot run yet ({a_name}, {b_name})\n")
        return
    print(f"### {title}\n")
    print(f"`{a_name}` ({a['s']['engine']}) against `{b_name}` ({b['s']['engine']}), "
          f"{a['s']['n_flow']} flow particles; times after the tilt.\n")
    print("| t (s) | mean v_x A (m/s) | B | B/A - 1 | kinetic energy A (J) | B | B/A - 1 |")
    print("|---|---|---|---|---|---|---|")
    va, vb = series(a, "mean_vx_m_s"), series(b, "mean_vx_m_s")
    ea, eb = series(a, "kinetic_energy_J"), series(b, "kinetic_energy_J")
    worst = 0.0
    t_end = min(va[-1][0], vb[-1][0])
    for k in range(1, int(t_end / every + 1e-3) + 1):
        t = k * every
        x, y, p, q = at(va, t), at(vb, t), at(ea, t), at(eb, t)
        dv, de = y / x - 1, q / p - 1
        worst = max(worst, abs(dv), abs(de))
        print(f"| {t:.1f} | {x:.4f} | {y:.4f} | {100*dv:+.2f} % | {p:.4g} | {q:.4g} | {100*de:+.2f} % |")
    print(f"\nLargest difference {100*worst:.2f} % (target: 3 %).\n")
    print(f"Velocity profile (kernel 0.5 d_p), A {profile_kind(a)}, B {profile_kind(b)}:\n")
    print("| y/d_p | u_x A (m/s) | B | B/A - 1 |")
    print("|---|---|---|---|")
    for y in (0.5, 2, 5, 10, 20, 30):
        x, z = profile_at(a, y), profile_at(b, y)
        if math.isfinite(x) and math.isfinite(z) and x != 0:
            print(f"| {y} | {x:.4f} | {z:.4f} | {100*(z/x-1):+.2f} % |")
    for r in (a, b):
        if r["wall"]:
            print(f"\n`{os.path.basename(r['dir'])}`: {r['wall']:.0f} s wall (settling by this engine included)", end="")
        t = os.path.join(r["dir"], "lammps_timing.txt")
        if os.path.exists(t):
            print("; LAMMPS: " + "; ".join(l.strip() for l in open(t) if l.startswith("Loop time")), end="")
    print("\n")


def compare_steady(a_name, b_name, title):
    """Where and how each of two runs of one case became steady (the
    summary's test, the same code for both: analyze's on LAMMPS's dumps)."""
    runs = [(n, load(n)) for n in (a_name, b_name)]
    if not all(r for _, r in runs):
        print(f"### {title}\n\nnot run yet ({a_name}, {b_name})\n")
        return
    print(f"### {title}\n")
    print("| run | engine | state | steady from (s after the tilt) | v_xb/v_xs | ratio_layer | v_xs (m/s) | "
          "flow height (d_p) | phi_bulk | order |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, r in runs:
        s = r["s"]
        start = s.get("steady_time") if s.get("steady") else None
        err = f" +- {s['ratio_error']:.4f}" if isinstance(s.get("ratio_error"), (int, float)) else ""
        q = s.get("order_parameter") or {}
        print(f"| `{name}` | {s['engine']} | {s['flow_state']} | {num(start, '.2f')} | {num(s['ratio'], '.4f')}{err} | "
              f"{num(s.get('ratio_layer'), '.4f')} | {num(s['v_xs'], '.3f')} | {num(s.get('flow_height_dp'), '.1f')} | "
              f"{num(s.get('phi_bulk'), '.3f')} | {q.get('name', '')} {num(q.get('mean'), '.3f')} |")
    print()
    rheology_table({f"`{name}`": [r["s"].get("rheology") or {}] for name, r in runs}, "over each run's window")


def compare_seeds(prefix, title, seeds=(1, 2, 3)):
    rows = {}
    for engine in ("dem", "lammps"):
        runs = [load(f"{prefix}_s{s}_{engine}") for s in seeds]
        rows[engine] = [r for r in runs if r]
    if not rows["dem"] or not rows["lammps"]:
        print(f"### {title}\n\nnot run yet ({prefix}_s*)\n")
        return
    print(f"### {title}\n")
    print("| engine | seeds run | steady | v_xb/v_xs (mean +- sd) | v_xs m/s | flow height d_p | last-state ratio |")
    print("|---|---|---|---|---|---|---|")
    for engine, runs in rows.items():
        steady = [r for r in runs if r["s"]["steady"]]

        def ms(key):
            v = [r["s"][key] for r in steady if r["s"][key] is not None]
            if not v:
                return "-"
            return f"{statistics.mean(v):.4f} +- {statistics.stdev(v):.4f}" if len(v) > 1 else f"{v[0]:.4f}"
        last = [r["s"]["last_state"]["ratio"] for r in runs if r["s"]["last_state"]["ratio"] is not None]
        print(f"| {engine} | {len(runs)} | {len(steady)} | {ms('ratio')} | {ms('v_xs')} | {ms('flow_height_dp')} | "
              + ", ".join(f"{x:.3f}" for x in last) + " |")
    # Per seed: a crystallised flow (a plug of high bond order sliding on the
    # base) and a disordered one are two states of one case.
    print("\n| seed | " + " | ".join(f"{e} ratio | {e} v_xs m/s | {e} order | {e} phi_bulk" for e in rows) + " |")
    print("|---|" + "---|---|---|---|" * len(rows))
    for s in seeds:
        cells = []
        for engine in rows:
            r = load(f"{prefix}_s{s}_{engine}")
            if not r:
                cells += ["-"] * 4
                continue
            q = r["s"].get("order_parameter") or {}
            cells += [num(r["s"]["ratio"], ".4f"), num(r["s"]["v_xs"], ".3f"),
                      f"{q.get('name', '')} {num(q.get('mean'), '.2f')}", num(r["s"].get("phi_bulk"), ".3f")]
        print(f"| {s} | " + " | ".join(cells) + " |")
    print()
    compare_rheology(prefix, seeds)


def compare_rheology(prefix, seeds):
    """The contact stress and the basal traction of each engine's runs of a
    case over its seeds (mean +- sd; rheology_table)."""
    rows = {}
    for engine in ("dem", "lammps"):
        rows[engine] = [(load(f"{prefix}_s{s}_{engine}") or {}).get("s", {}).get("rheology") or {} for s in seeds]
    rheology_table(rows, "mean +- sd over the seeds")


def rheology_table(rows, how):
    """mu_bulk, I_bulk, the base's tangential over normal traction against
    tan(theta) and the normal traction against the flow's weight, of the
    summaries' `rheology` (rows: label -> list of them). Runs without a
    contact stress (LAMMPS runs analysed before the dumps had their
    contacts) are left out; nothing is printed unless two labels have some."""
    rows = {k: [r for r in v if r.get("mu_bulk") is not None] for k, v in rows.items()}
    if sum(1 for v in rows.values() if v) < 2:
        return
    tan = next(v for v in rows.values() if v)[0].get("tan_theta")
    print(f"Contact stress and basal traction (tan theta = {num(tan, '.4f')}; {how}):\n")
    print("| run | runs | mu_bulk | I_bulk | basal T/N | basal N / weight | basal traction sampled |")
    print("|---|---|---|---|---|---|---|")

    def ms(v, f=".4f"):
        v = [x for x in v if isinstance(x, (int, float))]
        if not v:
            return "-"
        return f"{statistics.mean(v):{f}} +- {statistics.stdev(v):{f}}" if len(v) > 1 else f"{v[0]:{f}}"
    for label, rh in rows.items():
        basal = [r.get("basal_traction") or {} for r in rh]
        weight = [(r.get("weight_per_area") or {}).get("normal") for r in rh]
        over_weight = [b.get("normal") / w for b, w in zip(basal, weight) if b.get("normal") and w]
        sampled = sorted({b.get("sampled", "-") for b in basal})
        print(f"| {label} | {len(rh)} | {ms([r.get('mu_bulk') for r in rh])} | "
              f"{ms([r.get('inertial_number_bulk') for r in rh])} | {ms([b.get('ratio') for b in basal])} | "
              f"{ms(over_weight)} | {', '.join(sampled)} |")
    print()


def compare_realisations(a_names, b_names, title):
    """Mean and scatter of several realisations a side at every 0.1 s: the
    engines agree where the difference of their means lies within about
    two of its standard errors."""
    a = [r for r in map(load, a_names) if r]
    b = [r for r in map(load, b_names) if r]
    if len(a) < 2 or len(b) < 2:
        print(f"### {title}\n\nnot run yet ({len(a)} and {len(b)} realisations)\n")
        return
    print(f"### {title}\n")
    print(f"{len(a)} realisations here (A), {len(b)} on LAMMPS (B); mean +- standard deviation over them; "
          "z = (B - A) / sqrt(sd_A^2/n_A + sd_B^2/n_B).\n")
    print("| t (s) | mean v_x A (m/s) | B | B/A - 1 | z | kinetic energy A (J) | B | B/A - 1 | z |")
    print("|---|---|---|---|---|---|---|---|---|")
    t_end = min(min(series(r, "mean_vx_m_s")[-1][0] for r in a), min(series(r, "mean_vx_m_s")[-1][0] for r in b))
    worst_rel, worst_z = 0.0, 0.0
    for k in range(1, int(t_end * 10 + 1e-3) + 1):
        t = k / 10
        cells = []
        for key in ("mean_vx_m_s", "kinetic_energy_J"):
            va = [at(series(r, key), t) for r in a]
            vb = [at(series(r, key), t) for r in b]
            ma, mb = statistics.mean(va), statistics.mean(vb)
            sa, sb = statistics.stdev(va), statistics.stdev(vb)
            se = math.sqrt(sa * sa / len(va) + sb * sb / len(vb))
            z = (mb - ma) / se if se > 0 else float("nan")
            worst_rel, worst_z = max(worst_rel, abs(mb / ma - 1)), max(worst_z, abs(z))
            cells += [f"{ma:.4g} +- {sa:.2g}", f"{mb:.4g} +- {sb:.2g}", f"{100*(mb/ma-1):+.2f} %", f"{z:+.2f}"]
        print(f"| {t:.1f} | " + " | ".join(cells) + " |")
    print(f"\nLargest difference of the means {100*worst_rel:.2f} %, largest |z| {worst_z:.2f}.\n")
    print("Velocity profile of the last state (instantaneous, kernel 0.5 d_p), mean over the realisations:\n")
    print("| y/d_p | u_x A (m/s) | B | B/A - 1 | z |")
    print("|---|---|---|---|---|")
    for y in (0.5, 2, 5, 10, 20, 30):
        ua = [profile_at(r, y) for r in a]
        ub = [profile_at(r, y) for r in b]
        if not all(math.isfinite(x) for x in ua + ub):
            continue
        ma, mb = statistics.mean(ua), statistics.mean(ub)
        se = math.sqrt(statistics.variance(ua) / len(ua) + statistics.variance(ub) / len(ub))
        z = (mb - ma) / se if se > 0 else float("nan")
        print(f"| {y} | {ma:.4f} +- {statistics.stdev(ua):.2g} | {mb:.4f} +- {statistics.stdev(ub):.2g} | "
              f"{100*(mb/ma-1):+.2f} % | {z:+.2f} |")
    print()


print("## This engine against LAMMPS on the same flows\n")
print("Each case is settled by this engine; at the tilt the state goes to LAMMPS as a data file "
      "(`chute --engine lammps`) and to this engine, same law (Hertz, Tsuji, Mindlin, Coulomb), same dt. "
      "A is this engine, B LAMMPS. LAMMPS's statistics come from its dumps (every 0.05 s in 3D, 0.02 s in 2D), "
      "this engine's from every sample (0.25 sqrt(d_p/g)).\n")
compare_transient("3d_1s_dem", "3d_1s_lammps", "3D, dense stream-wise base, 30 deg, first second after the tilt")
compare_transient("3d_1s_lammps", "3d_1s_lammps2", "LAMMPS on 1 (A) and 2 (B) MPI ranks, the same case")
compare_transient("3d_1s_dem", "3d_1s_dem_t2", "This engine on 1 (A) and 2 (B) threads: another round-off, another trajectory (the scatter to read the engines' difference against)")
compare_realisations(["3d_1s_dem"] + [f"3d_1s_s{s}_dem" for s in (2, 3, 4)],
                     ["3d_1s_lammps"] + [f"3d_1s_s{s}_lammps" for s in (2, 3, 4)],
                     "3D, dense stream-wise base, 30 deg, first second: four realisations a side (seeds 1-4)")
compare_seeds("2d_quick", "2D quick-start case (line eps = 0.4, Phi = 1, 20 d_p, 25 deg), three seeds")
compare_seeds("2d_set11_phi0.5_eps0.4", "2D Set 11, Phi = 0.5, eps = 0.4, three seeds")
compare_seeds("2d_set11_phi2_eps0", "2D Set 11, Phi = 2, eps = 0 (dt = 5e-6 s), up to twelve seeds", seeds=tuple(range(1, 13)))
compare_transient("3d_6s_dem", "3d_6s_lammps", "3D, Phi = 1, H_b = 1.8 d poured base (Set 4), 30 deg, 6 s")
compare_transient("3d_20s_dem", "3d_20s_lammps",
                  "3D, the same base and angle to 20 s, every second (this engine's flow becomes steady about 13 s after the tilt)",
                  every=1.0)
compare_steady("3d_20s_dem", "3d_20s_lammps", "3D, the same case to 20 s: the steady state of each engine")
