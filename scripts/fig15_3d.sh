#!/usr/bin/env bash
# Fig. 15 in 3D (the paper's Sec. IV.B, Eq. 12-13): the flow-base friction
# mu-base = 0.1, 0.5, 1.0 (one sweep a group of bases) and restitution
# e-base = 0.1, 0.5, 1.0 (another) on the flat plane (Set 9, R_a = 0) and on
# four poured bases of Set 10 (Phi = 1, 2 at H_b = 1.0 and 1.8 d: R_a
# 0.46, 0.65, 0.69, 0.84, on both sides of the paper's 0.6, below which it
# finds e to matter; Phi = 0.5, R_a 0.86-0.92, left out for the cost), at 28 deg, the steepest angle at which the
# paper's flow became steady here well inside 14 s (data/results/steady_3d),
# to a steady state or 14 s after the tilt. Each sweep computes sigma_mu or
# sigma_e per base (results.csv, sigma_vs_Ra.svg); they are copied to
# data/results/fig15_3d/. The 0.5 runs of the poured bases are those of
# scripts/fig4_3d.sh at 28 deg (the same configuration), copied from its
# work directory where they are done; the flat plane's e-base 0.5 run is its
# mu-base sweep's.
#
#   [JOBS=N] bash scripts/fig15_3d.sh [work_dir]   # resumable: rerun to continue
#
# The same work_dir as scripts/fig4_3d.sh lets this one take its 28 deg runs.
# Wall time on the 2-core development machine: 1-4 h a case on one core;
# 20 cases to run (the flat plane's first, the 0.5 runs of the poured bases
# last), several days of one core; checkpoints every 0.25 s of simulated time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
work="${1:-$build/paper_results}"
pin_programs "$work"
opts=(--time 14 --snapshot-interval 0 --checkpoint-interval 0.25 --retry-dt 1)
flat=(--set 9 --vary theta=28)
poured=(--set 10 --vary phi=1,2 --vary hb=1.0,1.8 --vary theta=28)

# The flat plane first (few cases, the paper's main contrast).
fig15_sweep dem3d fig15_3d flat_mu-base "${flat[@]}" mu-base
mkdir -p "$work/fig15_3d_flat_e-base/cases"
copy_default dem3d "${flat[@]}" -- "$work/fig15_3d_flat_mu-base/cases" mu-base "$work/fig15_3d_flat_e-base" e-base
fig15_sweep dem3d fig15_3d flat_e-base "${flat[@]}" e-base
# The poured bases' 0.1 and 1 runs first, of both axes; their 0.5 runs last,
# taken from fig4_3d's work directory, which has them by then: a base is not
# run twice when the two scripts run side by side.
for axis in mu-base e-base; do
  fig15_values=0.1,1 fig15_sweep dem3d fig15_3d "$axis" "${poured[@]}" "$axis"
done
for axis in mu-base e-base; do
  mkdir -p "$work/fig15_3d_$axis/cases"
  copy_default dem3d "${poured[@]}" -- "$work/fig4_3d_theta28/cases" "" "$work/fig15_3d_$axis" "$axis"
  fig15_sweep dem3d fig15_3d "$axis" "${poured[@]}" "$axis"
done
echo "data/results/fig15_3d updated from $work"
