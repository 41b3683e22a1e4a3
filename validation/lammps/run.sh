#!/usr/bin/env bash
# The two engines on the same flows, checked against each other: each case
# settled by this engine, then run after the tilt by
# this engine and by LAMMPS (chute --engine lammps) from the same state, same
# law, same dt; the results collected into data/results/lammps_validation/
# and compared by validation/lammps/compare.py.
#
#   bash validation/lammps/run.sh [work_dir] [jobs] [regex]   # resumable: rerun to continue
# (regex: run only the cases whose name matches it)
#
# Cases (name: options):
#   3d_1s_{dem,lammps,lammps2}: the dense stream-wise hexagonal base, Phi = 1,
#     30 deg, 1 s after the tilt (LAMMPS on 1 and on 2 MPI ranks);
#   3d_1s_dem_t2: the same on this engine with 2 threads (other round-off,
#     another trajectory): the scatter that the engines' difference is read against;
#   2d_quick_s{1,2,3}_{dem,lammps}: the quick-start case (line eps = 0.4,
#     Phi = 1, 20 d_p, 25 deg), three seeds;
#   2d_set11_phi0.5_eps0.4_s*, 2d_set11_phi2_eps0_s* (dt = 5e-6 s): Set 11;
#   3d_6s_{dem,lammps}: the Phi = 1, H_b = 1.8 d poured base of
#     data/results/subset_3d, 6 s after the tilt;
#   3d_20s_{dem,lammps}: the same to 20 s after the tilt, where this engine's
#     flow becomes steady about 13 s after it (data/results/steady_3d/theta30):
#     does LAMMPS's, and at the same ratio?
#     LAMMPS on 2 MPI ranks, this engine on one thread (the thread count
#     of the settling that both start from):
#     `bash validation/lammps/run.sh WORK 1 3d_20s_lammps`, then
#     `bash validation/lammps/run.sh WORK 1 3d_20s_dem` (1.2 h and 24 min;
#     this engine stops once its window is measured, LAMMPS runs the whole 20 s).
# Wall time on the 2-core development machine with 2 jobs: about 2.5 h
# (LAMMPS's 6 s run alone about an hour), and more for the 20 s pair.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root/scripts/setup.sh"
work="${1:-$build/lammps_validation}"
jobs="${2:-2}"
only="${3:-.}"
mkdir -p "$work"
cases="$work/cases.txt"
: > "$cases"
add() {  # add NAME DIM OPTIONS...
  local name=$1 dim=$2
  shift 2
  echo "$name $dim $*" >> "$cases"
}
hex3d=(--base-type hex --orientation streamwise --phi 1 --theta 30 --snapshot-interval 0 --checkpoint-interval 0)
poured=(--set 4 --phi 1 --hb 1.8 --snapshot-interval 0 --checkpoint-interval 0)
# The longest first, so that two jobs finish together.
add 3d_20s_lammps 3 "${poured[@]}" --time 20 --engine lammps --dump-interval 0.05 --ranks 2
add 3d_20s_dem 3 "${poured[@]}" --time 20
add 3d_6s_lammps 3 "${poured[@]}" --time 6 --engine lammps --dump-interval 0.05
add 3d_1s_dem 3 "${hex3d[@]}" --time 1
add 3d_1s_lammps 3 "${hex3d[@]}" --time 1 --engine lammps --dump-interval 0.05
add 3d_6s_dem 3 "${poured[@]}" --time 6
# Three more realisations of the 3D first second (another insertion seed,
# each settled here and handed to both engines): the engines' means
# against the realisations' scatter.
for s in 2 3 4; do
  add "3d_1s_s${s}_lammps" 3 "${hex3d[@]}" --time 1 --seed "$s" --engine lammps --dump-interval 0.05
  add "3d_1s_s${s}_dem" 3 "${hex3d[@]}" --time 1 --seed "$s"
done
for s in 1 2 3; do
  quick=(--base-type line --eps 0.4 --phi 1 --height 20 --time 10 --seed "$s" --snapshot-interval 0 --checkpoint-interval 0)
  add "2d_quick_s${s}_dem" 2 "${quick[@]}"
  add "2d_quick_s${s}_lammps" 2 "${quick[@]}" --engine lammps
done
for s in 1 2 3; do
  a=(--set 11 --phi 0.5 --eps 0.4 --time 15 --seed "$s" --snapshot-interval 0 --checkpoint-interval 0)
  add "2d_set11_phi0.5_eps0.4_s${s}_dem" 2 "${a[@]}"
  add "2d_set11_phi0.5_eps0.4_s${s}_lammps" 2 "${a[@]}" --engine lammps
done
add 3d_1s_lammps2 3 "${hex3d[@]}" --time 1 --engine lammps --dump-interval 0.05 --ranks 2
add 3d_1s_dem_t2 3 "${hex3d[@]}" --time 1 --threads 2
# Twelve seeds: the flow crystallises on some (a plug of psi6 ~ 0.9 sliding on the line), not on others.
for s in 1 2 3 4 5 6 7 8 9 10 11 12; do
  b=(--set 11 --phi 2 --eps 0 --dt 5e-6 --time 15 --seed "$s" --snapshot-interval 0 --checkpoint-interval 0)
  add "2d_set11_phi2_eps0_s${s}_dem" 2 "${b[@]}"
  add "2d_set11_phi2_eps0_s${s}_lammps" 2 "${b[@]}" --engine lammps
done

run_case() {  # run_case NAME DIM OPTIONS...
  local name=$1 dim=$2
  shift 2
  [ -s "$work/$name/summary.json" ] && return 0
  local t0
  t0=$(date +%s.%N)
  if "$build/dem${dim}d" chute "$@" --quiet --no-plots --out "$work/$name" > "$work/$name.log" 2>&1; then
    python3 -c "import sys; print(round(float(sys.argv[2]) - float(sys.argv[1]), 1))" "$t0" "$(date +%s.%N)" > "$work/$name.wall"
  else
    echo "case $name failed (see $work/$name.log)" >&2
  fi
}
export -f run_case
export work build
{ grep -E "^[^ ]*($only)" "$cases" || true; } | xargs -r -P "$jobs" -L 1 bash -c 'run_case "$@"' _

# Collect: summary, time series, profile and the wall time of each case.
dest="$root/data/results/lammps_validation"
mkdir -p "$dest"
while read -r name _; do
  [ -s "$work/$name/summary.json" ] || continue
  mkdir -p "$dest/$name"
  cp "$work/$name"/{summary.json,timeseries.csv,profile.csv} "$dest/$name/"
  [ -s "$work/$name.wall" ] && cp "$work/$name.wall" "$dest/$name/wall_seconds"
  [ -s "$work/$name/lammps/log.lammps" ] && grep -E "^Loop time|MPI processor grid|^Total wall" "$work/$name/lammps/log.lammps" > "$dest/$name/lammps_timing.txt"
done < "$cases"
python3 "$root/validation/lammps/compare.py" "$dest" > "$dest/comparison.md"
cat "$dest/comparison.md"
