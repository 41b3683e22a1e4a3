"""The figure scripts' own logic, on made-up sweep results: Fig. 13's zone
boundaries (scripts/fig13_zones.py) in 2D and 3D."""
import csv
import os
import subprocess
import sys

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")
COLUMNS = ["case", "seed", "Phi", "theta_deg", "eps", "Ra", "flow_state", "ratio", "last_state_ratio"]


def results(path, rows):
    """A results.csv of `sweep` with the columns fig13_zones.py reads."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
    return str(path)


def zones(out, *args):
    """Runs fig13_zones.py; its zones.csv as {theta: row}."""
    subprocess.run([sys.executable, os.path.join(SCRIPTS, "fig13_zones.py"), *args], check=True,
                   capture_output=True, text=True)
    with open(os.path.join(out, "zones.csv")) as f:
        return {float(r["theta_deg"]): r for r in csv.DictReader(f)}


def row(case, theta, ra, state, ratio=None, last=None, phi=1, eps=0.0, seed=1):
    return {"case": case, "seed": seed, "Phi": phi, "theta_deg": theta, "eps": eps, "Ra": ra,
            "flow_state": state, "ratio": "" if ratio is None else ratio,
            "last_state_ratio": "" if last is None else last}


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


def test_3d_last_states_and_one_configuration_counted_once(tmp_path):
    steady = results(tmp_path / "steady.csv", [row("hb-1.8_phi-1_theta-30_seed1", 30, 0.84, "steady", 0.03)])
    last = results(tmp_path / "last.csv", [
        # the same configuration as above, named by another sweep: the steady state stays
        row("phi-1_hb-1.8_seed1", 30, 0.84, "accelerating", last=0.5),
        # two bases of the same R_a (the dense layer in two orientations): both count
        row("base-type-hex_orientation-streamwise_seed1", 30, 0.577, "accelerating", last=0.15),
        row("base-type-hex_orientation-spanwise_seed1", 30, 0.577, "accelerating", last=0.11),
        row("hb-1.0_phi-1_seed1", 30, 0.685, "accelerating", last=0.04),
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
