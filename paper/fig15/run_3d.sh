#!/usr/bin/env bash
# Fig. 15 in 3D (the paper's Sec. IV.B, Eq. 12-13): the flow-base friction
# mu-base = 0.1, 0.5, 1.0 (one sweep a group of bases) and restitution
# e-base = 0.1, 0.5, 1.0 (another) on the flat plane (Set 9, R_a = 0) and on
# four poured bases of Set 10 (Phi = 1, 2 at H_b = 1.0 and 1.8 d: R_a
# 0.458, 0.639, 0.684, 0.844, those of the flows, on both sides of the paper's 0.6, below which it
# finds e to matter; Phi = 0.5, R_a 0.86-0.92, left out for the cost), at
# the paper's 30 deg for 6 s (last states where the flow accelerates, as it
# does there: the angles of paper/fig4_3d/run.sh) and at 28 deg, the steepest
# angle at which the paper's flow became steady here well inside 14 s
# (data/results/steady_3d), to a steady state or 14 s after the tilt. Each
# sweep computes sigma_mu or sigma_e per base (results.csv,
# sigma_vs_Ra.svg); they are copied to data/results/fig15_3d/theta<angle>/,
# where paper/fig15/table.py joins them (table.md, bases.csv,
# sigma_mu_e_vs_Ra.svg).
# Runs of the same configuration elsewhere are copied in, not rerun: the
# poured bases' 0.5 runs are paper/fig4_3d/run.sh's of the same angle (taken
# from its work directory where they are done), the flat plane's 0.5 run at
# 30 deg is Set 9's (data/results/sets789_3d/set9), and the flat plane's
# e-base 0.5 run is its mu-base sweep's.
#
#   [JOBS=N] [ANGLES="30 28"] bash paper/fig15/run_3d.sh [work_dir]   # resumable: rerun to continue
#
# ANGLES: the angles to run, of 30 (to 6 s) and 28 (to 14 s); both by
# default, in that order. The same work_dir as paper/fig4_3d/run.sh lets this
# one take its runs.
# Wall time on the 2-core development machine, one case on each core: at
# 30 deg about 20-25 min a poured base and 45 min the flat plane; at 28 deg
# 1-4 h a case. 20 cases to run an angle (the flat plane's first, the 0.5
# runs of the poured bases last); checkpoints every 0.25 s of simulated time.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}"
pin_programs "$work"
declare -A run_time=([28]=14 [30]=6)
for angle in ${ANGLES:-30 28}; do
  [ -n "${run_time[$angle]:-}" ] || { echo "paper/fig15/run_3d.sh: ANGLES: $angle is not one of 28, 30" >&2; exit 2; }
  opts=(--time "${run_time[$angle]}" --snapshot-interval 0 --checkpoint-interval 0.25 --retry-dt 1)
  flat=(--set 9 --vary theta="$angle")
  poured=(--set 10 --vary phi=1,2 --vary hb=1.0,1.8 --vary theta="$angle")
  at="theta$angle"
  mkdir -p "$work/fig15_3d_$at"

  # The flat plane first (few cases, the paper's main contrast).
  set9="$root/data/results/sets789_3d/set9/cases/case_seed1"
  if [ "$angle" = 30 ] && [ -s "$set9/summary.json" ]; then
    # Set 9 ran at 30 deg for 6 s with mu-base = e-base = 0.5 and these
    # options: its case, copied into a folder of the name the sweep's
    # default case (without its axis) takes, stands for it.
    from="$work/fig15_3d_$at/set9/theta-30_seed1"
    mkdir -p "$from"
    cp "$set9"/{summary.json,profile.csv,timeseries.csv} "$from/"
    mkdir -p "$work/fig15_3d_$at/flat_mu-base/cases"
    copy_default dem3d "${flat[@]}" -- "$work/fig15_3d_$at/set9" "" "$work/fig15_3d_$at/flat_mu-base" mu-base
  fi
  fig15_sweep dem3d fig15_3d "$at/flat_mu-base" "${flat[@]}" mu-base
  mkdir -p "$work/fig15_3d_$at/flat_e-base/cases"
  copy_default dem3d "${flat[@]}" -- "$work/fig15_3d_$at/flat_mu-base/cases" mu-base "$work/fig15_3d_$at/flat_e-base" e-base
  fig15_sweep dem3d fig15_3d "$at/flat_e-base" "${flat[@]}" e-base
  # The poured bases' 0.1 and 1 runs first, of both axes; their 0.5 runs
  # last, taken from fig4_3d's work directory, which has them by then: a
  # base is not run twice when the two scripts run side by side.
  for axis in mu-base e-base; do
    fig15_values=0.1,1 fig15_sweep dem3d fig15_3d "$at/$axis" "${poured[@]}" "$axis"
  done
  restore_sweep "$root/data/results/fig4_3d/$at" "$work/fig4_3d_$at"
  for axis in mu-base e-base; do
    mkdir -p "$work/fig15_3d_$at/$axis/cases"
    copy_default dem3d "${poured[@]}" -- "$work/fig4_3d_$at/cases" "" "$work/fig15_3d_$at/$axis" "$axis"
    fig15_sweep dem3d fig15_3d "$at/$axis" "${poured[@]}" "$axis"
  done
  "${PYTHON:-python3}" "$root/paper/fig15/table.py" --dim 3 "$root/data/results/fig15_3d/$at" > /dev/null
done

# Reproducibility at 30 deg: the paper's base (Phi = 1, H_b = 1.8 d) with a
# second seed (its insertion and its base) on both axes, the e-base sweep
# first: 4 new cases of about 11 min, the 0.5 run that of paper/fig4_3d/run.sh's seed
# pair (seeds_theta30); into fig15_3d/theta30/seeds/, whose table.md is to
# be set beside the first seed's row of theta30/table.md.
if [[ " ${ANGLES:-30 28} " == *" 30 "* ]]; then
  opts=(--time 6 --snapshot-interval 0 --checkpoint-interval 0.25 --retry-dt 1)
  seeds=(--set 10 --vary phi=1 --vary hb=1.8 --vary theta=30 --seeds 2)
  mkdir -p "$work/fig4_3d_seeds_theta30/cases"
  restore_sweep "$root/data/results/fig4_3d/seeds_theta30" "$work/fig4_3d_seeds_theta30"
  for axis in e-base mu-base; do
    mkdir -p "$work/fig15_3d_theta30/seeds/$axis/cases"
    copy_default dem3d "${seeds[@]}" -- "$work/fig4_3d_seeds_theta30/cases" "" "$work/fig15_3d_theta30/seeds/$axis" "$axis"
    fig15_sweep dem3d fig15_3d "theta30/seeds/$axis" "${seeds[@]}" "$axis"
  done
  "${PYTHON:-python3}" "$root/paper/fig15/table.py" --dim 3 "$root/data/results/fig15_3d/theta30/seeds" > /dev/null
fi
echo "data/results/fig15_3d updated from $work"
