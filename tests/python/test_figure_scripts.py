"""The figure scripts' own logic, on made-up sweep results: Fig. 13's zone
boundaries (paper/fig13/table.py) in 2D and 3D, Fig. 15's table of bases
(paper/fig15/table.py), the bases of Fig. 4 in 3D (paper/fig4_3d/table.py), the
engines' comparison (validation/lammps/compare.py), the basal friction of a
flow's momentum balance (paper/rheology/basal_friction.py, also on a kept run), the
screening table of the paper's 3D discrepancies (paper/discrepancies_3d/table_screen.py)."""
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
COLUMNS = ["case", "seed", "Phi", "theta_deg", "eps", "Ra", "flow_state", "ratio", "last_state_ratio",
           "open_fraction_s"]


def results(path, rows):
    """A results.csv of `sweep` with the columns paper/fig13/table.py reads."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
    return str(path)


def zones(out, *args):
    """Runs paper/fig13/table.py; its zones.csv as {theta: row}."""
    subprocess.run([sys.executable, os.path.join(ROOT, "paper/fig13/table.py"), *args], check=True,
                   capture_output=True, text=True)
    with open(os.path.join(out, "zones.csv")) as f:
        return {float(r["theta_deg"]): r for r in csv.DictReader(f)}


def row(case, theta, ra, state, ratio=None, last=None, phi=1, eps=0.0, seed=1, open_fraction=None):
    return {"case": case, "seed": seed, "Phi": phi, "theta_deg": theta, "eps": eps, "Ra": ra,
            "flow_state": state, "ratio": "" if ratio is None else ratio,
            "last_state_ratio": "" if last is None else last,
            "open_fraction_s": "" if open_fraction is None else open_fraction}


def test_2d_brackets_and_mixed_zones(tmp_path):
    f = results(tmp_path / "r.csv", [
        row("a", 25, 0.70, "steady", 0.02, eps=0.2),
        row("b", 25, 0.55, "steady", 0.20, eps=0.6),
        row("c", 25, 0.95, "steady", 0.50, eps=1.0),  # eps >= Phi: every gap holds a disc, left out
        row("d", 25, 0.40, "accelerating", last=0.9, eps=0.8),  # not steady: left out
        row("e", 28, 0.60, "steady", 0.05, eps=0.4),
        row("f", 28, 0.70, "steady", 0.30, eps=0.3),  # slip above a non-slip case: mixed
    ])
    z = zones(tmp_path / "z", str(tmp_path / "z"), f)
    assert z[25]["cases"] == "2" and z[25]["slip"] == "1" and z[25]["non_slip"] == "1"
    assert float(z[25]["b_nonslip"]) == 0.7 and float(z[25]["b_slip"]) == 0.55
    assert z[25]["zone_II"] == "bracket"
    assert z[28]["zone_II"] == "mixed"
    assert os.path.exists(tmp_path / "z" / "README.md")


def test_bases_that_trap_everywhere_by_their_open_fraction(tmp_path):
    """open_fraction_s = 1 leaves a base out whatever its recipe (a base file, another generator); where
    results.csv has the column, it decides over the recipe's rule."""
    f = results(tmp_path / "r.csv", [
        row("base-file_seed1", 30, 0.95, "steady", 0.08, open_fraction=1.0),  # left out by its voids
        row("base-type-optimal_seed1", 30, 0.90, "steady", 0.06, open_fraction=0.5),  # counts: half its voids
        row("base-type-poured_seed1", 30, 0.60, "steady", 0.30, open_fraction=0.0),
    ])
    z = zones(tmp_path / "z", "--dim", "3", str(tmp_path / "z"), f)
    assert z[30]["cases"] == "2" and float(z[30]["b_nonslip"]) == 0.9 and float(z[30]["b_slip"]) == 0.6
    f2 = results(tmp_path / "r2.csv", [row("a", 25, 0.95, "steady", 0.05, eps=0.3, open_fraction=1.0),
                                       row("b", 25, 0.60, "steady", 0.05, eps=0.3, open_fraction=0.0)])
    z = zones(tmp_path / "z2", str(tmp_path / "z2"), f2)
    assert z[25]["cases"] == "1" and float(z[25]["b_nonslip"]) == 0.6


def test_3d_last_states_and_one_configuration_counted_once(tmp_path):
    steady = results(tmp_path / "steady.csv", [row("hb-1.8_phi-1_theta-30_seed1", 30, 0.84, "steady", 0.03)])
    last = results(tmp_path / "last.csv", [
        # the same configuration as above, named by another sweep: the steady state stays
        row("phi-1_hb-1.8_seed1", 30, 0.84, "accelerating", last=0.5),
        # two bases of the same R_a (the dense layer in two orientations): both count
        row("base-type-hex_orientation-streamwise_seed1", 30, 0.577, "accelerating", last=0.15),
        row("base-type-hex_orientation-spanwise_seed1", 30, 0.577, "accelerating", last=0.11),
        row("hb-1.0_phi-1_seed1", 30, 0.685, "accelerating", last=0.04),
        # an optimal packing: every void holds a flow sphere, left out
        row("base-type-optimal_layers-2_seed1", 30, 1.0, "accelerating", last=0.11),
    ])
    out = str(tmp_path / "z3")
    z = zones(out, "--dim", "3", "--last-states", "--made-by", "the test", out, steady, last)
    assert z[30]["cases"] == "4" and z[30]["last_states"] == "3"
    assert z[30]["slip"] == "2" and z[30]["non_slip"] == "2"
    assert float(z[30]["b_slip"]) == 0.577 and float(z[30]["b_nonslip"]) == 0.685
    assert "the test" in open(os.path.join(out, "README.md")).read()
    # Without --last-states only the steady case is left.
    z = zones(out, "--dim", "3", out, steady, last)
    assert z[30]["cases"] == "1" and z[30]["zone_II"] == "non-slip only"


def fig15_sweep(path, axis, rows):
    """A results.csv of one Fig. 15 sweep (`axis`: mu-base or e-base), with the columns paper/fig15/table.py reads."""
    columns = ["case", "phi", "hb", axis, "seed", "Phi", "theta_deg", "mu_base", "e_base", "Ra", "flow_state",
               "ratio", "last_state_ratio", "sigma_mu", "sigma_e"]
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in columns})


def f15(axis, value, phi, hb, ra, state, ratio="", last="", sigma=""):
    col = "mu_base" if axis == "mu-base" else "e_base"
    other = "e_base" if col == "mu_base" else "mu_base"
    return {"case": "c", "phi": phi if hb else "", "hb": hb, axis: value, "seed": 1, "Phi": phi, "theta_deg": 30,
            col: value, other: 0.5, "Ra": ra, "flow_state": state, "ratio": ratio, "last_state_ratio": last,
            "sigma_" + axis.split("-")[0]: sigma}


def test_fig15_table_joins_the_sweeps_by_base(tmp_path):
    out = str(tmp_path)
    flat = [f15("mu-base", v, 1, "", 0.0, "accelerating", last=x, sigma=0.2) for v, x in ((0.1, 1.0), (0.5, 0.5), (1, 0.6))]
    fig15_sweep(os.path.join(out, "flat_mu-base"), "mu-base", flat)
    poured_mu = [f15("mu-base", v, 1, "1.8", 0.84, "steady", ratio=x, sigma=0.01) for v, x in ((0.1, 0.04), (0.5, 0.03), (1, 0.03))]
    poured_mu += [f15("mu-base", v, 2, "1.0", 0.46, "accelerating", last=x, sigma=0.05) for v, x in ((0.1, 0.3), (1, 0.2))]
    fig15_sweep(os.path.join(out, "mu-base"), "mu-base", poured_mu)
    # A base whose e = 1 flow arrested: no sigma_e (0/0 is no ratio).
    poured_e = [f15("e-base", 0.1, 1, "1.8", 0.84, "steady", ratio=0.02), f15("e-base", 1, 1, "1.8", 0.84, "arrested")]
    fig15_sweep(os.path.join(out, "e-base"), "e-base", poured_e)
    subprocess.run([sys.executable, os.path.join(ROOT, "paper/fig15/table.py"), "--dim", "3", out], check=True,
                   capture_output=True, text=True)
    with open(os.path.join(out, "bases.csv")) as f:
        bases = {(r["base_type"], r["Phi"], r["hb"]): r for r in csv.DictReader(f)}
    assert set(bases) == {("flat", "1", "0"), ("poured", "1", "1.8"), ("poured", "2", "1")}
    p = bases[("poured", "1", "1.8")]
    assert p["sigma_mu"] == "0.01" and p["sigma_e"] == ""
    assert p["mu_0.1_ratio"] == "0.04" and p["e_1_state"] == "arrested" and p["e_1_ratio"] == ""
    assert bases[("flat", "1", "0")]["mu_0.1_ratio"] == "1.0"  # the last state's ratio stands in
    assert bases[("poured", "2", "1")]["mu_0.5_state"] == ""  # not run yet
    table = open(os.path.join(out, "table.md")).read().splitlines()
    assert table[2].startswith("| flat | 0.000 | 0.200 | 1.000 (acc.) / 0.500 (acc.) / 0.600 (acc.) |")
    assert table[3].startswith("| Phi 2, H_b 1 d | 0.460 | 0.050 | 0.300 (acc.) / - / 0.200 (acc.) |")
    assert table[4] == "| Phi 1, H_b 1.8 d | 0.840 | 0.010 | 0.040 / 0.030 / 0.030 | - | 0.020 / - / arrested |"


def test_fig15_table_takes_the_flat_plane_from_another_folder(tmp_path):
    """--flat: the flat plane's sweeps from another figure's folder (the turning base's table takes the
    default protocol's flat plane), the poured bases' from DIR; the flat ones in DIR are not read."""
    flat_dir, out = str(tmp_path / "default"), str(tmp_path / "turning")
    flat = [f15("mu-base", v, 1, "", 0.0, "accelerating", last=x, sigma=0.2) for v, x in ((0.1, 1.0), (0.5, 0.5), (1, 0.6))]
    fig15_sweep(os.path.join(flat_dir, "flat_mu-base"), "mu-base", flat)
    stray = [f15("mu-base", 0.1, 1, "", 0.0, "accelerating", last=0.9, sigma=0.7)]
    fig15_sweep(os.path.join(out, "flat_mu-base"), "mu-base", stray)
    poured = [f15("mu-base", v, 2, "1.0", 0.46, "accelerating", last=x, sigma=0.05) for v, x in ((0.1, 0.3), (1, 0.2))]
    fig15_sweep(os.path.join(out, "mu-base"), "mu-base", poured)
    subprocess.run([sys.executable, os.path.join(ROOT, "paper/fig15/table.py"), "--dim", "3", "--flat", flat_dir, out],
                   check=True, capture_output=True, text=True)
    with open(os.path.join(out, "bases.csv")) as f:
        bases = {(r["base_type"], r["Phi"], r["hb"]): r for r in csv.DictReader(f)}
    assert set(bases) == {("flat", "1", "0"), ("poured", "2", "1")}
    assert bases[("flat", "1", "0")]["sigma_mu"] == "0.2" and bases[("flat", "1", "0")]["mu_0.5_ratio"] == "0.5"
    assert not os.path.exists(os.path.join(flat_dir, "table.md"))  # written into DIR only


def test_fig15_cases_table_reads_each_kept_summary(tmp_path):
    """cases.md: one row a flow, from the case's summary.json where the sweep kept it (the last state's
    ratios and v_xs, q6, the time step a blow-up halved), else from results.csv."""
    out = str(tmp_path)
    rows = [dict(f15("mu-base", v, 2, "1.0", 0.46, "accelerating", last=x, sigma=0.3), case="c%g" % v,
                 order=0.45, run_time=1800) for v, x in ((0.1, 0.8), (1, 0.2))]
    columns = list(rows[0].keys())
    os.makedirs(os.path.join(out, "mu-base", "cases", "c0.1"))
    with open(os.path.join(out, "mu-base", "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    summary = {"flow_state": "accelerating", "steady_time": None, "ratio": None, "v_xs": None,
               "last_state": {"ratio": 0.8435, "ratio_layer": 0.8465, "v_xs": 14.48},
               "order_parameter": {"mean": 0.482}, "run_time": 5700.0, "inputs": {"dt": 5e-6}}
    with open(os.path.join(out, "mu-base", "cases", "c0.1", "summary.json"), "w") as f:
        json.dump(summary, f)
    subprocess.run([sys.executable, os.path.join(ROOT, "paper/fig15/table.py"), "--dim", "3", out], check=True,
                   capture_output=True, text=True)
    cases = open(os.path.join(out, "cases.md")).read().splitlines()
    assert len(cases) == 4
    assert cases[2] == ("| Phi 2, H_b 1 d | 0.460 | mu-base 0.1 | accelerating | 0.8435 | 0.8465 | 14.48 | 0.482 "
                        "| 5e-06 | 1.58 h |")
    assert cases[3] == "| Phi 2, H_b 1 d | 0.460 | mu-base 1 | accelerating | 0.2000 | - | - | 0.450 | - | 30 min |"


def fig4_case(out, name, base=None, base_json=None, ra=0.84):
    """A finished 3D chute case of paper/fig4_3d/run.sh, at its last state, its summary
    with `base` (the base's geometry) or not, a base.json beside it or not."""
    d = os.path.join(out, "theta30", "cases", name)
    os.makedirs(d)
    summary = {"Ra": ra, "Rp": 0.9, "predicted_class": "non-slip", "flow_state": "accelerating",
               "steady_time": None, "ratio": None, "last_state": {"ratio": 0.05, "ratio_layer": 0.04, "v_xs": 8.0},
               "v_xs": None, "order_parameter": {"mean": 0.43}, "run_time": 3600.0, "phi": 1.0}
    if base is not None:
        summary["base"] = base
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(d, "command.txt"), "w") as f:
        f.write("dem3d chute --set 10 --base-seed 1\n")
    if base_json is not None:
        with open(os.path.join(d, "base.json"), "w") as f:
            json.dump(dict(base_json, Ra=ra), f)


def test_fig4_3d_table_takes_the_base_from_the_summary_else_from_base_json(tmp_path):
    out = str(tmp_path)
    # The summary's base wins over a base.json that disagrees with it.
    fig4_case(out, "phi-1_hb-1.8_theta-30_seed1", base={"d": 0.005, "Hb_over_d": 1.777, "eta": [0.3, 0.555]},
              base_json={"Hb_over_d": 9.0, "roughness": {"layers": [{"kind": "particles", "eta": 0.9}]}})
    # A case run before the summary had it: its base.json, the top particle layer's eta.
    fig4_case(out, "phi-2_hb-1.0_theta-30_seed1", ra=0.46,
              base_json={"Hb_over_d": 1.05, "roughness": {"layers": [{"kind": "flat", "eta": 0.0},
                                                                     {"kind": "particles", "eta": 0.2},
                                                                     {"kind": "particles", "eta": 0.44}]}})
    subprocess.run([sys.executable, os.path.join(ROOT, "paper/fig4_3d/table.py"), out], check=True,
                   capture_output=True, text=True)
    with open(os.path.join(out, "bases.csv")) as f:
        rows = {(r["base"], r["Phi"]): r for r in csv.DictReader(f) if r["base"] == "poured"}
    assert set(rows) == {("poured", "1"), ("poured", "2")}
    assert rows[("poured", "1")]["Hb_over_d"] == "1.777" and rows[("poured", "1")]["eta_s"] == "0.555"
    assert rows[("poured", "2")]["Hb_over_d"] == "1.05" and rows[("poured", "2")]["eta_s"] == "0.44"


def engine_run(path, engine, steady, ratio, vx_per_s):
    """A case folder of validation/lammps/run.sh: a flow accelerating at
    `vx_per_s` for 14 s after a tilt at 0.5 s, steady from 13.2 s or not."""
    os.makedirs(path)
    tilt = 0.5
    s = {"engine": engine, "n_flow": 100, "tilt_time": tilt, "steady": steady,
         "flow_state": "steady" if steady else "accelerating", "steady_time": 13.2 if steady else None,
         "ratio": ratio, "ratio_error": 0.0005 if steady else None, "ratio_layer": None, "v_xs": 10.0,
         "flow_height_dp": 30.0, "phi_bulk": 0.58, "order_parameter": {"name": "q6", "mean": 0.43}}
    with open(os.path.join(path, "summary.json"), "w") as f:
        json.dump(s, f)
    with open(os.path.join(path, "timeseries.csv"), "w") as f:
        f.write("time_s,mean_vx_m_s,kinetic_energy_J\n")
        for k in range(0, 141):
            t = k / 10
            f.write(f"{tilt + t},{vx_per_s * t + 0.01},{(vx_per_s * t + 0.01) ** 2}\n")
    with open(os.path.join(path, "profile.csv"), "w") as f:
        f.write("y_over_dp,vx_m_s\n0,0.1\n40,10\n")


def test_lammps_validation_compares_the_steady_states_and_every_second(tmp_path):
    engine_run(tmp_path / "3d_20s_dem", "dem", True, 0.0319, 1.0)
    engine_run(tmp_path / "3d_20s_lammps", "lammps: lmp", False, None, 1.02)
    out = subprocess.run([sys.executable, os.path.join(ROOT, "validation/lammps/compare.py"), str(tmp_path)],
                         check=True, capture_output=True, text=True).stdout
    steady = out.split("the steady state of each engine")[1]
    assert "| `3d_20s_dem` | dem | steady | 13.20 | 0.0319 +- 0.0005 |" in steady
    assert "| `3d_20s_lammps` | lammps: lmp | accelerating | - | - |" in steady
    every = out.split("to 20 s, every second")[1].split("###")[0]
    times = [line.split("|")[1].strip() for line in every.splitlines()
             if line.startswith("| ") and line.split("|")[1].strip()[:1].isdigit()]
    assert times[:2] == ["1.0", "2.0"] and "14.0" in times and "0.1" not in times, times
    assert "| 3.0 | 3.0100 | 3.0700 | +1.99 % |" in every
    assert "not run yet (3d_6s_dem, 3d_6s_lammps)" in out  # the other cases are absent, not an error


def chute_run(path, theta, times, vx, tilt=0.5, window=None, basal_ratio=None):
    """A chute run's folder with the summary keys and time series paper/rheology/basal_friction.py reads."""
    os.makedirs(path)
    summary = {"tilt_time": tilt, "inputs": {"theta_deg": theta, "g": 9.81}, "steady": window is not None,
               "measure_window": [tilt + w for w in window] if window else None,
               "rheology": {"basal_traction": {"ratio": basal_ratio} if basal_ratio else None}}
    with open(os.path.join(path, "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(path, "timeseries.csv"), "w") as f:
        f.write("time_s,phase,mean_vx_m_s\n0.1,settling,0\n")
        for t, v in zip(times, vx):
            f.write("%.6f,flowing,%.12g\n" % (tilt + t, v))
    return str(path)


def basal_friction(out, *runs, window=1.0):
    """Runs paper/rheology/basal_friction.py; (its table, {run: [(t, a, mu_b)]} from basal_friction.csv)."""
    table = subprocess.run([sys.executable, os.path.join(ROOT, "paper/rheology/basal_friction.py"), "--window", str(window),
                            str(out), *runs], check=True, capture_output=True, text=True).stdout
    curves = {}
    with open(os.path.join(out, "basal_friction.csv")) as f:
        for r in csv.DictReader(f):
            curves.setdefault(r["run"], []).append(
                (float(r["t_after_tilt_s"]), float(r["acceleration_m_s2"]), float(r["mu_basal"])))
    return table, curves


def test_basal_friction_is_tan_theta_less_the_acceleration(tmp_path):
    import math
    th = math.radians(30.0)
    times = [0.01 * k for k in range(1, 601)]
    # Uniform acceleration of 2 m/s^2: mu_b = tan 30 - 2 / (g cos 30) everywhere.
    uniform = chute_run(tmp_path / "uniform", 30.0, times, [1.0 + 2.0 * t for t in times])
    # An exponential approach to 5 m/s (tau = 2 s): a(t) = 2.5 exp(-t/2) to the fit's curvature.
    approach = chute_run(tmp_path / "approach", 30.0, times, [5.0 * (1 - math.exp(-t / 2.0)) for t in times],
                         window=(4.0, 5.0), basal_ratio=0.5)
    table, curves = basal_friction(tmp_path / "out", "uniform=" + uniform, "approach=" + approach)
    assert len(curves["uniform"]) > 15
    for t, a, mu in curves["uniform"]:
        # (the CSV carries six digits)
        assert abs(a - 2.0) < 1e-5 and abs(mu - (math.tan(th) - 2.0 / (9.81 * math.cos(th)))) < 1e-5, (t, a, mu)
    for t, a, mu in curves["approach"]:
        assert abs(a - 2.5 * math.exp(-t / 2.0)) < 0.01 * 2.5 * math.exp(-t / 2.0), (t, a)
    # The window's row: the momentum balance beside the (given) contacts' ratio.
    mu_w = math.tan(th) - (5.0 * (math.exp(-2.0) - math.exp(-2.5)) / 1.0) / (9.81 * math.cos(th))
    row = [line for line in table.splitlines() if line.startswith("| approach |")][0]
    cells = [c.strip() for c in row.split("|")]
    assert cells[5] == "4.00-5.00" and cells[7] == "0.5000", row
    assert abs(float(cells[6]) - mu_w) < 3e-4, (row, mu_w)  # the fit's slope against the chord's
    assert [line for line in table.splitlines() if line.startswith("| uniform |")][0].endswith("| - | - | - |")


def test_basal_friction_of_a_kept_run_is_the_basal_traction_it_measured(tmp_path):
    """The paper's 3D flow at 28 deg (data/results/steady_3d/theta28): over its
    measurement window the momentum balance of its mean velocity gives the
    friction that the base's contact forces exerted (summary: basal_traction)."""
    run = os.path.join(ROOT, "data", "results", "steady_3d", "theta28")
    with open(os.path.join(run, "summary.json")) as f:
        measured = json.load(f)["rheology"]["basal_traction"]["ratio"]
    table, _ = basal_friction(tmp_path / "out", "28=" + run)
    row = [line for line in table.splitlines() if line.startswith("| 28 |")][0]
    from_balance = float(row.split("|")[6])
    assert abs(from_balance - measured) < 0.002, (from_balance, measured)
    import math
    assert abs(from_balance - math.tan(math.radians(28.0))) > 0.005  # the flow still accelerates: not tan 28 itself


def screen_case(root, name, tilt, ratio_of_t, ra=0.5):
    """A screening case (paper/discrepancies_3d/table_screen.py's input): a summary and a
    time series whose instantaneous ratio after the tilt is ratio_of_t(t - tilt)."""
    d = os.path.join(root, "cases", name)
    os.makedirs(d)
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"tilt_time": tilt, "Ra": ra, "predicted_class": "slip", "flow_state": "accelerating",
                   "last_state": {"v_xs": 5.0}, "n_flow": 100, "run_time": 60.0, "warnings": []}, f)
    with open(os.path.join(d, "timeseries.csv"), "w") as f:
        f.write("time_s,phase,v_xb,v_xs,ratio\n")
        f.write("%.4f,settling,nan,nan,nan\n" % (tilt / 2))
        for k in range(1, 700):
            t = tilt + 0.01 * k
            r = ratio_of_t(t - tilt)
            f.write("%.4f,flowing,%.6f,2.0,%.6f\n" % (t, 2.0 * r, r))


def test_paper_3d_table_reads_the_ratio_at_each_time_and_the_verdicts(tmp_path):
    root = str(tmp_path)
    # A candidate that reproduces (a)-(e), and one that reproduces none.
    for cand, p2, p05, p1 in (("good", 0.7, 0.05, (0.4, 0.05, 0.3)), ("bad", 0.1, 0.3, (0.05, 0.05, 0.05))):
        screen_case(root, cand + "__phi2_hb1.0", 0.4, lambda t, p=p2: p * min(1.0, t / 6.0))
        screen_case(root, cand + "__phi2_hb1.8", 0.3, lambda t, p=p2: p)
        screen_case(root, cand + "__phi0.5_hb1.8", 0.3, lambda t, p=p05: p)
        for hb, r in zip(("1.0", "1.8", "2.0"), p1):
            screen_case(root, cand + "__phi1_hb" + hb, 0.3, lambda t, r=r: r)
        # (d): mu immaterial and e decisive around the base's 0.7 (good), the reverse (bad); (e): the plug.
        mu = (0.69, 0.71) if cand == "good" else (0.01, 0.5)
        e = (0.3, 0.9) if cand == "good" else (0.09, 0.11)
        plug = 0.95 if cand == "good" else 0.5
        screen_case(root, cand + "_mu0.1__phi2_hb1.8", 0.3, lambda t, v=mu[0]: v)
        screen_case(root, cand + "_mu1__phi2_hb1.8", 0.3, lambda t, v=mu[1]: v)
        screen_case(root, cand + "_e0.1__phi2_hb1.8", 0.3, lambda t, v=e[0]: v)
        screen_case(root, cand + "_e1__phi2_hb1.8", 0.3, lambda t, v=e[1]: v)
        screen_case(root, cand + "_mu0.1__flat", 0.3, lambda t, v=plug: v)
    out = subprocess.run([sys.executable, os.path.join(ROOT, "paper/discrepancies_3d/table_screen.py"), root], check=True,
                         capture_output=True, text=True).stdout
    table = open(os.path.join(root, "table.md")).read()
    assert out.strip() == table.strip()
    # A ratio rising as 0.7 t/6 to 6 s, then 0.7: over +-0.1 s, 0.7/6 at 1 s, 0.7 (1 - 0.1/24) at 6 s.
    line = next(l for l in table.splitlines() if l.startswith("| good__phi2_hb1.0 |"))
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert abs(float(cells[3]) - 0.7 / 6) < 0.002 and abs(float(cells[7]) - 0.7 * (1 - 0.1 / 24)) < 0.002, cells
    verdicts = {l.split("|")[1].strip(): [c.strip() for c in l.strip("|").split("|")[1:6]]
                for l in table.splitlines() if l.startswith("| good |") or l.startswith("| bad |")}
    assert verdicts["good"] == ["yes"] * 5, verdicts
    assert verdicts["bad"] == ["no"] * 5, verdicts


def test_paper_3d_turning_table_sets_each_base_beside_the_held_one(tmp_path):
    turning, held = str(tmp_path / "turning"), str(tmp_path / "held")
    screen_case(turning, "phi-2_hb-1.0_theta-30_seed1", 0.4, lambda t: 0.2 + 0.1 * t)
    screen_case(turning, "phi-1_hb-1.8_theta-30_seed1", 0.3, lambda t: 0.05)
    screen_case(held, "phi-2_hb-1.0_theta-30_seed1", 0.4, lambda t: 0.1)
    for root, name, last in ((turning, "phi-2_hb-1.0_theta-30_seed1", 0.8), (turning, "phi-1_hb-1.8_theta-30_seed1", 0.05),
                             (held, "phi-2_hb-1.0_theta-30_seed1", 0.29)):
        path = os.path.join(root, "cases", name, "summary.json")
        s = json.load(open(path))
        s["last_state"]["ratio"], s["ratio"] = last, None
        json.dump(s, open(path, "w"))
    out = subprocess.run([sys.executable, os.path.join(ROOT, "paper/discrepancies_3d/table_turning_base.py"), turning, held],
                         check=True, capture_output=True, text=True).stdout
    table = open(os.path.join(turning, "table.md")).read()
    assert out.strip() == table.strip()
    rows = [[c.strip() for c in l.strip("|").split("|")] for l in table.splitlines() if l.startswith("| 2 ") or l.startswith("| 1 ")]
    assert [r[0] for r in rows] == ["2", "1"], rows  # Phi = 2 first
    p2 = rows[0]
    # 0.2 + 0.1 t, its means over +-0.1 s: 0.3 at 1 s, 0.8 at 6 s (the series ends at 6.99 s).
    assert abs(float(p2[3]) - 0.3) < 0.002 and abs(float(p2[7]) - 0.8) < 0.002, p2
    assert p2[8] == "0.800" and p2[9] == "0.290", p2
    assert rows[1][9] == "-", rows[1]  # no held run of that base
    assert p2[10] == "accelerating", p2


def test_paper_3d_seeds_table_sets_the_two_seeds_side_by_side_with_their_error_bar(tmp_path):
    fig4, seeds = str(tmp_path / "fig4"), str(tmp_path / "seeds")
    screen_case(fig4, "phi-1_hb-1.0_theta-30_seed1", 0.4, lambda t: 0.1 * t, ra=0.68)
    screen_case(seeds, "phi-1_hb-1.0_theta-30_seed2", 0.3, lambda t: 0.05 * t, ra=0.70)
    screen_case(fig4, "phi-2_hb-1.8_theta-30_seed1", 0.3, lambda t: 0.13, ra=0.64)  # one seed only
    env = {k: v for k, v in os.environ.items() if k != "DEM_DATA_DIR"}  # the thresholds found from the script's place
    out = subprocess.run([sys.executable, os.path.join(ROOT, "paper/discrepancies_3d/table_seeds.py"), fig4, seeds],
                         check=True, capture_output=True, text=True, env=env).stdout
    table = open(os.path.join(seeds, "table.md")).read()
    assert out.strip() == table.strip()
    rows = {(r[0], r[1]): r for r in ([c.strip() for c in l.strip("|").split("|")] for l in table.splitlines()
                                      if l.startswith("| 1 ") or l.startswith("| 2 "))}
    two = rows[("1", "1.0")]
    assert two[2:5] == ["0.680", "0.700", "0.690 ± 0.010"], two
    # 0.1 t and 0.05 t, their means over +-0.1 s: 0.6 and 0.3 at 6 s; mean 0.45, half the difference 0.15.
    assert two[9] == "0.600, 0.300" and two[10] == "0.450 ± 0.150", two
    one = rows[("2", "1.8")]
    assert one[3] == "-" and one[10] == "0.130", one  # no second seed: no error bar
    data = [l.split() for l in open(os.path.join(seeds, "fig11a", "ratio_vs_Ra.dat")) if not l.startswith("#")]
    got = sorted((float(r[0]), float(r[3]), int(r[4])) for r in data)
    assert [(ra, n) for ra, _, n in got] == [(0.64, 1), (0.69, 2)], data
    assert got[0][1] == 0.0 and abs(got[1][1] - 0.15) < 0.002, data  # the error bar of the ratio
