#!/usr/bin/env bash
# Flows over the Table I bases that are not poured, in 3D at the paper's
# 30 deg for its 6 s after the tilt (last states where the flow
# accelerates, said so in each results.csv): Set 7, the random layers (one
# layer at eta = 0.2-0.6, two layers at eta_s = 0.2, 0.3: Fig. 4b's other
# bases, drawn there by paper/fig4_3d/table.py), Set 8, the ordered bases
# (the dense hexagonal layer in both orientations, the optimal packings of
# one and two layers), and Set 9, the flat plane. Each case's summary
# describes its base (H_b/d, the eta of its layers: Fig. 4b's eta_s; the
# cases whose summary, of format 1, lacks it have it in a base.json beside them). Then the reproducibility check: Set 7's one layer at eta = 0.4
# with a second seed (its insertion and its base), beside the first.
# Results into data/results/sets789_3d/set7, set8, set9, set7_seeds.
#
#   [JOBS=N] bash paper/sets789_3d/run.sh [work_dir]   # resumable: rerun to continue
#
# Wall time on the 2-core development machine: 30-60 min a case on one
# core (34 min for the first Set 7 cases, two at once), 14 cases;
# checkpoints every 0.25 s of simulated time.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}"
pin_programs "$work"
opts=(--time 6 --snapshot-interval 0 --checkpoint-interval 0.25 --retry-dt 1)

# keep NAME: the sweep in $work/NAME into data/results/sets789_3d/DEST,
# DEST being NAME without its "_3d" (keep_sweep: each case with its
# base.csv);
# restore NAME: the other way, what DEST holds back into a work directory
# that lacks it (restore_sweep).
keep() {
  keep_sweep "$work/$1" "$root/data/results/sets789_3d/${1/_3d/}"
}
restore() {
  restore_sweep "$root/data/results/sets789_3d/${1/_3d/}" "$work/$1"
}

for set in 7 8 9; do
  restore "set${set}_3d"
  "$dem3d" sweep --set "$set" "${opts[@]}" --jobs "${JOBS:-1}" --out "$work/set${set}_3d" || true
  keep "set${set}_3d"
done
# The second seed beside the first.
seeds=(--set 7 --only base-type-layer_eta-0.4_ --seeds 1,2)
restore set7_seeds_3d
seed_pair "$dem3d" "$work/set7_seeds_3d" "$work/set7_3d/cases/base-type-layer_eta-0.4_seed1" "${seeds[@]}"
keep set7_seeds_3d
python3 "$root/paper/fig4_3d/table.py" "$root/data/results/fig4_3d"
echo "data/results/sets789_3d updated from $work"
