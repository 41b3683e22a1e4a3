"""What the figure scripts of paper/ (fig4_3d/table.py, fig13/table.py,
fig14/table.py, fig15/table.py, rheology/basal_friction.py) share: the slip
thresholds the programs read, the flow of a chute case as its summary gives
it, and a gnuplot script of SVG figures, each written to NAME.tmp and
renamed when complete, run where gnuplot is installed."""
import json
import os
import shutil
import subprocess

DATA = os.environ.get("DEM_DATA_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data"))


def slip_thresholds():
    """data/slip_thresholds.json (or $DEM_DATA_DIR's): Ra_slip_below, Ra_non_slip_from, Rp_non_slip_above."""
    with open(os.path.join(DATA, "slip_thresholds.json")) as f:
        return json.load(f)


def flow(summary):
    """The flow of one chute case from its summary.json (a dict): the state, the
    steady state's values where steady, else the last state's (the summary's
    `last_state`), the order parameter q6, the time step and the wall time."""
    steady = summary["flow_state"] == "steady"
    last = summary.get("last_state") or {}
    return {"flow_state": summary["flow_state"], "steady_time": summary["steady_time"] if steady else None,
            "ratio": summary["ratio"] if steady else last.get("ratio"),
            "ratio_error": summary.get("ratio_error") if steady else None,
            "ratio_layer": summary.get("ratio_layer") if steady else last.get("ratio_layer"),
            "v_xs": summary["v_xs"] if steady else last.get("v_xs"),
            "q6": summary["order_parameter"]["mean"], "run_time_h": summary["run_time"] / 3600.0,
            "dt": summary.get("inputs", {}).get("dt")}


def header(script, size="720,560", key="outside bottom center horizontal"):
    """The opening lines of a figures.gp written by `script`."""
    return ["# gnuplot script written by %s; rerun with: gnuplot figures.gp" % script,
            "set encoding utf8", "set terminal svg size %s dynamic" % size, "set key " + key, "set grid"]


def svg(name, lines):
    """The lines of one figure, drawn into NAME.tmp and renamed NAME when complete."""
    return ["set output '%s.tmp'" % name] + lines + ["set output", "system('mv %s.tmp %s')" % (name, name)]


def write(out, lines):
    """Writes OUT/figures.gp and runs it there where gnuplot is installed."""
    with open(os.path.join(out, "figures.gp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    if shutil.which("gnuplot"):
        subprocess.run(["gnuplot", "figures.gp"], cwd=out, check=True)
