#!/usr/bin/env bash
# Fig. 13 in 3D from the 3D runs already in data/results (no new run): the
# steady flows (steady_3d: Phi = 1, H_b = 1.8 d at 22-30 deg; fig4_3d at
# 28 deg) and the last states of the paper's 30 deg runs of 3-6 s
# (subset_3d, subset_3d_phi2, hex_3d, sets789_3d), through
# paper/fig13/table.py --dim 3 --last-states into
# data/results/fig13_zones_3d/. The case directories that have no
# results.csv of their own (steady_3d/thetaNN, fig4_3d/thetaNN/cases) get
# one from `dem3d sweep --collect` over a copy in a temporary directory
# (without their command.txt, which names the options they ran with).
#
#   bash paper/fig13/run_3d.sh    # seconds
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root/scripts/setup.sh"
results="$root/data/results"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
csvs=()

# steady_3d/thetaNN as the cases of the Set 4 sweep over theta.
mkdir -p "$tmp/steady_3d/cases"
thetas=()
for d in "$results"/steady_3d/theta*/; do
  t=$(basename "$d")
  t=${t#theta}
  thetas+=("$t")
  cp -r "$d" "$tmp/steady_3d/cases/hb-1.8_phi-1_theta-${t}_seed1"
  rm -f "$tmp/steady_3d/cases/hb-1.8_phi-1_theta-${t}_seed1/command.txt"
done
"$build/dem3d" sweep --set 4 --vary phi=1 --vary hb=1.8 --vary theta="$(IFS=,; echo "${thetas[*]}")" \
  --collect --out "$tmp/steady_3d" >/dev/null
csvs+=("$tmp/steady_3d/results.csv")

# fig4_3d: each angle's cases, collected (the sweep of paper/fig4_3d/run.sh).
for d in "$results"/fig4_3d/theta*/; do
  t=$(basename "$d")
  t=${t#theta}
  [ -d "$d/cases" ] || continue
  mkdir -p "$tmp/fig4_$t"
  cp -r "$d/cases" "$tmp/fig4_$t/"
  rm -f "$tmp/fig4_$t"/cases/*/command.txt
  "$build/dem3d" sweep --set 10 --vary phi=0.5,1,2 --vary hb=1.0,1.4,1.8,2.0 --vary theta="$t" \
    --collect --out "$tmp/fig4_$t" >/dev/null
  csvs+=("$tmp/fig4_$t/results.csv")
done

# The 30 deg sweeps with a results.csv of their own.
for f in subset_3d subset_3d_phi2 hex_3d sets789_3d/set7 sets789_3d/set8 sets789_3d/set9; do
  [ -s "$results/$f/results.csv" ] && csvs+=("$results/$f/results.csv")
done

python3 "$root/paper/fig13/table.py" --dim 3 --last-states --made-by "bash paper/fig13/run_3d.sh" \
  "$results/fig13_zones_3d" "${csvs[@]}"
