"""Fig. 4 in 3D at the paper's size under the turning base (--base-spin
free, data/results/paper_3d/turning_base/fig4, paper/discrepancies_3d/run_turning_base.sh)
beside the default protocol's runs of the same bases (the base held whole,
data/results/fig4_3d/theta30): one row a base, R_a, then v_xb/v_xs at 1, 2,
3, 4 and 6 s after the tilt under the turning base (the means of v_xb and
v_xs within 0.1 s of each time, as paper/discrepancies_3d/table_screen.py reads them)
and the last state's ratio under each protocol, with the paper's reading
of the base (Phi = 2: about 0.7 whatever H_b; Phi = 1: least slip at 1.8 d,
considerable elsewhere).

    python3 paper/discrepancies_3d/table_turning_base.py TURNING_DIR DEFAULT_DIR   # writes TURNING_DIR/table.md
"""
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table_screen import TIMES, num, ratios_at  # noqa: E402

NAME = re.compile(r"phi-([0-9.]+)_hb-([0-9.]+)_theta-30_seed([0-9]+)$")


def cases(root, seed=1):
    """{(phi, hb): (case folder, summary)} of the finished cases of `seed` of a sweep folder."""
    out = {}
    d = os.path.join(root, "cases")
    for name in sorted(os.listdir(d)) if os.path.isdir(d) else []:
        m = NAME.match(name)
        path = os.path.join(d, name, "summary.json")
        if m and int(m.group(3)) == seed and os.path.isfile(path):
            with open(path) as f:
                out[(float(m.group(1)), float(m.group(2)))] = (os.path.join(d, name), json.load(f))
    return out


def last_ratio(summary):
    """The steady ratio, else the last state's."""
    if summary.get("ratio") is not None:
        return summary["ratio"]
    return (summary.get("last_state") or {}).get("ratio")


def in_repo(path):
    """`path` relative to the repository when it lies in it (for the tables' "Written by" lines)."""
    root = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    full = os.path.abspath(path)
    return os.path.relpath(full, root) if full.startswith(root + os.sep) else path


def main(turning_dir, default_dir):
    turning, default = cases(turning_dir), cases(default_dir)
    lines = ["# Fig. 4 in 3D at the paper's size: the turning base beside the held one", "",
             "Written by `python3 paper/discrepancies_3d/table_turning_base.py %s %s` (30 x 10 d_p, 40 d_p of flow, 30 deg, 6 s "
             "after the tilt). `turning, t s`: v_xb/v_xs under `--base-spin free` at t s after the tilt; `last`: the "
             "steady ratio, else the last state's, under each protocol; `state`: the turning-base run's flow state."
             % (in_repo(turning_dir), in_repo(default_dir)),
             "",
             "| Phi | H_b/d | R_a | " + " | ".join("turning, %g s" % t for t in TIMES) + " | turning, last | held, last | state |",
             "|---|---|---|" + "---|" * (len(TIMES) + 3)]
    for key in sorted(turning, key=lambda k: (-k[0], k[1])):
        folder, s = turning[key]
        r = ratios_at(folder, s["tilt_time"])
        held = default.get(key)
        lines.append("| %g | %.1f | %s | %s | %s | %s | %s |" % (
            key[0], key[1], num(s.get("Ra")), " | ".join(num(r[t]) for t in TIMES), num(last_ratio(s)),
            num(last_ratio(held[1])) if held else "-", s.get("flow_state")))
    lines.append("")
    text = "\n".join(lines)
    with open(os.path.join(turning_dir, "table.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
