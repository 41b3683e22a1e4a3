"""Fig. 11a in 3D at the paper's size under the turning base (--base-spin
free) with seed error bars: the bases of Sets 3-5 (Phi = 0.67, 1, 1.25;
H_b = 1.0, 1.4, 1.8, 2.0 d) poured and filled twice (seed 1:
data/results/paper_3d/turning_base/fig4, seed 2: .../seeds, both from
paper/discrepancies_3d/run_turning_base.sh), beside the single runs of
Sets 1, 2 and 6. One row a base: R_a and v_xb/v_xs at 1, 2, 3, 4 and 6 s
after the tilt of each seed (the means of v_xb and v_xs within 0.1 s of
each time, as paper/discrepancies_3d/table_screen.py reads them), and at
6 s their mean and half their difference, the error bar of the figure.

    python3 paper/discrepancies_3d/table_seeds.py FIG4_DIR SEEDS_DIR   # writes SEEDS_DIR/table.md and SEEDS_DIR/fig11a/ (ratio_vs_Ra.svg, its data and figures.gp)
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
import figure_files  # noqa: E402
from table_screen import TIMES, num, ratios_at  # noqa: E402
from table_turning_base import cases, in_repo  # noqa: E402

LAST = TIMES[-1]


def runs(root, seed):
    """{(phi, hb, seed): (R_a, {t: ratio})} of the finished cases of `seed` of a sweep folder."""
    return {key + (seed,): (s.get("Ra"), ratios_at(folder, s["tilt_time"]))
            for key, (folder, s) in cases(root, seed).items()}


def mean_and_half_range(values):
    """The mean of the values and half their range; (None, None) when one is missing."""
    if not values or any(v is None for v in values):
        return None, None
    return sum(values) / len(values), (max(values) - min(values)) / 2.0


def main(fig4_dir, seeds_dir):
    found = runs(fig4_dir, 1)
    found.update(runs(seeds_dir, 2))
    bases = sorted({(phi, hb) for phi, hb, _ in found}, key=lambda k: (-k[0], k[1]))
    lines = ["# Fig. 11a in 3D at the paper's size under the turning base, with seed error bars", "",
             "Written by `python3 paper/discrepancies_3d/table_seeds.py %s %s` (30 x 10 d_p, 40 d_p of flow, 30 deg, "
             "`--base-spin free`). Seed 2 pours another base and inserts another flow. `s1`, `s2`: v_xb/v_xs of each "
             "seed at t s after the tilt; `6 s`: the mean of the seeds and half their difference (the error bar of "
             "`fig11a/ratio_vs_Ra.svg`); `R_a`: each seed's and the mean with half the difference." % (in_repo(fig4_dir), in_repo(seeds_dir)),
             "",
             "| Phi | H_b/d | R_a s1 | R_a s2 | R_a | " + " | ".join("s1, s2 at %g s" % t for t in TIMES)
             + " | %g s |" % LAST,
             "|---|---|---|---|---|" + "---|" * (len(TIMES) + 1)]
    points = []  # R_a, its half range, ratio, its half range, seeds
    for phi, hb in bases:
        seeds = sorted(s for p, h, s in found if (p, h) == (phi, hb))
        ra = [found[(phi, hb, s)][0] for s in seeds]
        ratio = [found[(phi, hb, s)][1][LAST] for s in seeds]
        ra_m, ra_e = mean_and_half_range(ra)
        r_m, r_e = mean_and_half_range(ratio)
        one = found.get((phi, hb, 1))
        two = found.get((phi, hb, 2))
        lines.append("| %g | %.1f | %s | %s | %s | %s | %s |" % (
            phi, hb, num(one[0]) if one else "-", num(two[0]) if two else "-",
            ("%s ± %s" % (num(ra_m), num(ra_e))) if len(seeds) > 1 and ra_m is not None else num(ra_m),
            " | ".join("%s, %s" % (num(one[1][t]) if one else "-", num(two[1][t]) if two else "-") for t in TIMES),
            ("%s ± %s" % (num(r_m), num(r_e))) if len(seeds) > 1 and r_m is not None else num(r_m)))
        if ra_m is not None and r_m is not None:
            points.append((phi, ra_m, ra_e, r_m, r_e, len(seeds)))
    lines.append("")
    text = "\n".join(lines)
    with open(os.path.join(seeds_dir, "table.md.tmp"), "w") as f:
        f.write(text)
    os.replace(os.path.join(seeds_dir, "table.md.tmp"), os.path.join(seeds_dir, "table.md"))

    # The figure: the bases with two seeds as points with error bars in R_a
    # and the ratio, the others as points; the paper's thresholds dashed.
    limits = figure_files.slip_thresholds()
    fig = os.path.join(seeds_dir, "fig11a")  # beside the sweep's own figures of the seed-2 runs
    os.makedirs(fig, exist_ok=True)
    with open(os.path.join(fig, "ratio_vs_Ra.dat.tmp"), "w") as f:
        f.write("# R_a R_a_half_range ratio_6s ratio_half_range seeds phi\n")
        for phi, ra_m, ra_e, r_m, r_e, n in points:
            f.write("%.6g %.6g %.6g %.6g %d %g\n" % (ra_m, ra_e, r_m, r_e, n, phi))
    os.replace(os.path.join(fig, "ratio_vs_Ra.dat.tmp"), os.path.join(fig, "ratio_vs_Ra.dat"))
    gp = figure_files.header("paper/discrepancies_3d/table_seeds.py")
    gp += figure_files.svg("ratio_vs_Ra.svg", [
        "set title '3D, turning base: base velocity against R_a at %g s (Fig. 11a), two seeds for Sets 3-5'" % LAST,
        "set xlabel 'R_a'", "set ylabel 'v_{xb} / v_{xs}'", "set xrange [0.3:1.02]", "set yrange [-0.02:1.05]",
        "set arrow 1 from %(Ra_slip_below)g, graph 0 to %(Ra_slip_below)g, graph 1 nohead dt 3 lc rgb 'gray40'"
        % limits,
        "set arrow 2 from %(Ra_non_slip_from)g, graph 0 to %(Ra_non_slip_from)g, graph 1 nohead dt 2 lc rgb 'gray40'"
        % limits,
        "plot 'ratio_vs_Ra.dat' using 1:($5 > 1 ? $3 : 1/0):2:4 with xyerrorbars pt 7 lc rgb 'black' "
        "title 'Sets 3-5: mean of two seeds, half their difference', "
        "'ratio_vs_Ra.dat' using 1:($5 == 1 ? $3 : 1/0) with points pt 6 lc rgb 'gray30' "
        "title 'Sets 1, 2, 6: one seed'"])
    figure_files.write(fig, gp)
    print(text)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
