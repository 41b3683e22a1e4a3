#!/usr/bin/env bash
# Reproduces data/results/: the 2D Set 11 sweep at 25 deg (Fig. 11b) in full
# and at Phi = 1 for five inclinations (Fig. 12), and the 3D subset at the
# paper's size (Phi = 0.5, 1, 2 with H_b = 1.0 d and
# 1.8 d; the dense hexagonal base in both orientations, Fig. 16), then copies
# the results, figures and each case's summary, profile and plots (not the
# snapshots and checkpoints) into data/results/.
#
#   bash paper/all.sh [work_dir]     # resumable: rerun to continue
#
# Wall time on the 2-core development machine: Set 11, 35 cases, about 45
# min with one job; each 3D case about 40 min on one core (see
# data/results/README.md for the measured times).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}"
pin_programs "$work"
mkdir -p "$work"

"$dem2d" sweep --set 11 --time 15 --snapshot-interval 0 --out "$work/set11_2d" || true
# The one Set 11 case that blows up at dt = 1e-5 s (2.5 mm base discs), at 5e-6 s.
[ -s "$work/set11_rerun/phi-2_eps-0.4_seed1_dt5e-6/summary.json" ] ||
  "$dem2d" chute --set 11 --phi 2 --eps 0.4 --dt 5e-6 --time 15 --snapshot-interval 0 --quiet \
    --out "$work/set11_rerun/phi-2_eps-0.4_seed1_dt5e-6"
"$dem3d" sweep --set 4 --vary phi=1,0.5 --vary hb=1.8,1.0 --time 6 --snapshot-interval 0.5 \
  --out "$work/subset_3d" || true
# Phi = 2: 2.5 mm base spheres, run at dt = 5e-6 s (flow-notes), 4 s after the tilt.
"$dem3d" sweep --set 4 --vary phi=2 --vary hb=1.8,1.0 --dt 5e-6 --time 4 --snapshot-interval 0.5 \
  --out "$work/subset_3d_phi2" || true
# Fig. 12 in 2D: Set 11 at Phi = 1 at the five inclinations of Set 10.
"$dem2d" sweep --set 11 --vary phi=1 --vary theta=20,22,25,26,28 --time 15 --snapshot-interval 0 \
  --retry-dt 1 --out "$work/theta_2d" || true
"$dem3d" sweep --set 8 --only base-type-hex --time 3 --snapshot-interval 0.5 \
  --out "$work/hex_3d" || true

copy() {  # copy SWEEP_DIR DEST: the tables, figures and per-case results
  local from=$1 to=$2
  mkdir -p "$to"
  cp "$from"/results.csv "$to"/ 2>/dev/null || true
  cp "$from"/*.svg "$from"/figures.gp "$to"/ 2>/dev/null || true
  for c in "$from"/cases/*/; do
    local name
    name=$(basename "$c")
    [ -s "$c/summary.json" ] || continue
    mkdir -p "$to/cases/$name"
    cp "$c"/summary.json "$c"/profile.csv "$c"/command.txt "$to/cases/$name/"
    cp "$c"/*.svg "$to/cases/$name/" 2>/dev/null || true
  done
}
copy "$work/set11_2d" "$root/data/results/set11_2d"
mkdir -p "$root/data/results/set11_2d_dt5e-6/cases"
cp -r "$work/set11_rerun/phi-2_eps-0.4_seed1_dt5e-6" "$root/data/results/set11_2d_dt5e-6/cases/"
rm -rf "$root/data/results/set11_2d_dt5e-6/cases/phi-2_eps-0.4_seed1_dt5e-6/"{snapshots,checkpoint.bin,timeseries.csv,chute.pvd}
copy "$work/subset_3d" "$root/data/results/subset_3d"
copy "$work/subset_3d_phi2" "$root/data/results/subset_3d_phi2"
copy "$work/theta_2d" "$root/data/results/theta_2d"
copy "$work/hex_3d" "$root/data/results/hex_3d"
# Fig. 15 in 2D: Set 11 at three mu-base and three e-base (its own script; copies into data/results/fig15_2d).
bash "$root/paper/fig15/run_2d.sh" "$work"
echo "data/results updated from $work"
