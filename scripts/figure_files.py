"""What the figure scripts (fig4_3d_table.py, fig13_zones.py, fig14_bases.py,
fig15_table.py) share: the slip thresholds the programs read, and a
gnuplot script of SVG figures, each written to NAME.tmp and renamed when
complete, run where gnuplot is installed."""
import json
import os
import shutil
import subprocess

DATA = os.environ.get("DEM_DATA_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data"))


def slip_thresholds():
    """data/slip_thresholds.json (or $DEM_DATA_DIR's): Ra_slip_below, Ra_non_slip_from, Rp_non_slip_above."""
    with open(os.path.join(DATA, "slip_thresholds.json")) as f:
        return json.load(f)


def header(script, size="720,560", key="outside bottom center horizontal"):
    """The opening lines of a figures.gp written by `script`."""
    return ["# gnuplot script written by scripts/%s; rerun with: gnuplot figures.gp" % script,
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
