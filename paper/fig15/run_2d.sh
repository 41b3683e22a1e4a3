#!/usr/bin/env bash
# Fig. 15 in 2D (the paper's Sec. IV.B, Eq. 12-13): the flow-base friction
# mu-base = 0.1, 0.5, 1.0 (one sweep) and the flow-base restitution
# e-base = 0.1, 0.5, 1.0 (another), each on the flat plane (R_a = 0, the
# paper's Set 9, where it finds mu to matter) and on the whole of Set 11, at
# 25 deg; each sweep computes sigma_mu or sigma_e per base (results.csv,
# sigma_vs_Ra.svg). The mu-base = e-base = 0.5 cases are the paper's
# defaults: on Set 11 the very runs of data/results/set11_2d (same
# configuration), on the flat plane the mu-base sweep's run, copied in, not
# rerun, under the names and commands of these sweeps; a case missing there
# runs here.
#
#   [JOBS=N] bash paper/fig15/run_2d.sh [work_dir]   # resumable: rerun to continue
#
# Wall time on the 2-core development machine: 146 cases, 1-20 min each,
# and 15 for the second seed at the end
# (flows that accelerate for the whole 15 s, at mu-base = 0.1 and e-base = 1,
# are the slow ones).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}"
pin_programs "$work"
opts=(--time 15 --snapshot-interval 0 --retry-dt 1)
flat=(--vary base-type=flat --vary phi=1 --vary eps=0)

# The flat plane first (few cases, the paper's main contrast).
fig15_sweep dem2d fig15_2d flat_mu-base --set 11 "${flat[@]}" mu-base
mkdir -p "$work/fig15_2d_flat_e-base/cases"
copy_default dem2d --set 11 "${flat[@]}" -- "$work/fig15_2d_flat_mu-base/cases" mu-base "$work/fig15_2d_flat_e-base" e-base
fig15_sweep dem2d fig15_2d flat_e-base --set 11 "${flat[@]}" e-base
for axis in mu-base e-base; do
  mkdir -p "$work/fig15_2d_$axis/cases"
  copy_default dem2d --set 11 -- "$root/data/results/set11_2d/cases" "" "$work/fig15_2d_$axis" "$axis"
  fig15_sweep dem2d fig15_2d "$axis" --set 11 "$axis"
done
"${PYTHON:-python3}" "$root/paper/fig15/table.py" "$root/data/results/fig15_2d" > /dev/null

# Reproducibility: three bases of Phi = 1 (eps 0, 0.2, 0.4: R_a 0.5, 0.6,
# 0.7, a slip base and the two sides of the paper's 0.6) again with a second
# seed of the insertion, on both axes (15 cases: the e-base sweep's 0.5
# runs are the mu-base sweep's, copied); fig15_2d/seeds/ holds their table,
# to be set beside the first seed's rows of fig15_2d/table.md.
seeds=(--set 11 --vary phi=1 --vary eps=0,0.2,0.4 --seeds 2)
fig15_sweep dem2d fig15_2d seeds/mu-base "${seeds[@]}" mu-base
mkdir -p "$work/fig15_2d_seeds/e-base/cases"
copy_default dem2d "${seeds[@]}" -- "$work/fig15_2d_seeds/mu-base/cases" mu-base "$work/fig15_2d_seeds/e-base" e-base
fig15_sweep dem2d fig15_2d seeds/e-base "${seeds[@]}" e-base
"${PYTHON:-python3}" "$root/paper/fig15/table.py" "$root/data/results/fig15_2d/seeds" > /dev/null
echo "data/results/fig15_2d updated from $work"
