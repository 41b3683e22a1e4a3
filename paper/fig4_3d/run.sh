#!/usr/bin/env bash
# Fig. 4 in 3D: v_xb/v_xs against H_b/d (Fig. 4a), eta_s (Fig. 4b) and R_a
# (Fig. 11a) for the poured bases of Sets 1-6 (Table I's Set 10 is the same
# generation over Phi, H_b and theta) at Phi = 0.5, 1, 2 and H_b = 1.0, 1.4,
# 1.8, 2.0 d: first at 28 deg, to a steady state or 14 s after the tilt:
# the paper's flow over the Phi = 1, H_b = 1.8 d base is steady there 11.6 s
# after it (data/results/steady_3d; at 30 deg it is too, but only 13.2 s
# after, and a smoother base's flow later still), so 28 deg is the steepest
# angle whose non-slip flows settle inside the run; then at the paper's
# 30 deg for 6 s (last states where the flow accelerates, as it does on
# every base there at 6 s). Each sweep writes results.csv (with R_a, the flow
# state and both base velocities) and its figures, ratio_vs_hb.svg among
# them; they are copied to data/results/fig4_3d/, and paper/fig4_3d/table.py
# gathers every angle's cases there (table.md, bases.csv, Fig. 4a, 4b, 11a).
# Last, the reproducibility check: the paper's base (Phi = 1, H_b = 1.8 d)
# at 30 deg with a second seed (seeds_theta30/).
#
#   [JOBS=N] [ANGLES="28 30"] bash paper/fig4_3d/run.sh [work_dir]   # resumable: rerun to continue
#
# ANGLES: the angles to run, of 28 (to 14 s) and 30 (to 6 s); both by
# default, in that order; ANGLES=30 runs the cheaper sweep alone.
#
# Wall time on the 2-core development machine: about 1.5-3 h a case at
# 28 deg on one core (Phi = 2 at dt = 5e-6 s after a blow-up, --retry-dt),
# 30-60 min at 30 deg: 24 cases, several days of one core; checkpoints
# every 0.25 s of simulated time.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}"
pin_programs "$work"
axes=(--set 10 --vary phi=0.5,1,2 --vary hb=1.0,1.4,1.8,2.0)
opts=(--snapshot-interval 0 --checkpoint-interval 0.25 --retry-dt 1)
# Phi = 1, H_b = 1.8 d at 28 deg is data/results/steady_3d/theta28: the same
# configuration (Set 10 and Set 4 differ only in their axes), run to 20 s and
# steady 11.6 s after the tilt, inside 14 s: copied in, not rerun.
c="$work/fig4_3d_theta28/cases/phi-1_hb-1.8_theta-28_seed1"
if [ ! -e "$c" ]; then
  mkdir -p "$c"
  cp "$root"/data/results/steady_3d/theta28/{summary.json,profile.csv,timeseries.csv} "$c/"
  echo "dem3d chute --set 10 --phi 1 --hb 1.8 --theta 28 --seed 1 --base-seed 1 --time 14 ${opts[*]}" > "$c/command.txt"
fi
declare -A run_time=([28]=14 [30]=6)
for angle in ${ANGLES:-28 30}; do
  [ -n "${run_time[$angle]:-}" ] || { echo "paper/fig4_3d/run.sh: ANGLES: $angle is not one of 28, 30" >&2; exit 2; }
  set -- "$angle" "${run_time[$angle]}"
  out="$work/fig4_3d_theta$1"
  restore_sweep "$root/data/results/fig4_3d/theta$1" "$out"
  "$dem3d" sweep "${axes[@]}" --vary theta="$1" --time "$2" "${opts[@]}" --jobs "${JOBS:-1}" --out "$out" || true
  keep_sweep "$out" "$root/data/results/fig4_3d/theta$1"
done
# The second seed of the paper's base (Phi = 1, H_b = 1.8 d) at 30 deg,
# beside the first (into data/results/fig4_3d/seeds_theta30: not a theta*
# folder, so that paper/fig4_3d/table.py does not count the first seed twice).
if [[ " ${ANGLES:-28 30} " == *" 30 "* ]]; then
  seeds=("${axes[@]}" --vary theta=30 --time 6 --only phi-1_hb-1.8_ --seeds 1,2)
  out="$work/fig4_3d_seeds_theta30"
  restore_sweep "$root/data/results/fig4_3d/seeds_theta30" "$out"
  seed_pair "$dem3d" "$out" "$work/fig4_3d_theta30/cases/phi-1_hb-1.8_theta-30_seed1" "${seeds[@]}"
  keep_sweep "$out" "$root/data/results/fig4_3d/seeds_theta30"
fi
python3 "$root/paper/fig4_3d/table.py" "$root/data/results/fig4_3d"
echo "data/results/fig4_3d updated from $work"
