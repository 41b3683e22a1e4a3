#!/usr/bin/env bash
# Fig. 14 (R_p against R_a, with the spread of the local roughness) and the
# geometric check of Set 6, from `dem3d base` alone (no flow): the poured
# bases of Sets 1-6 (Phi = 0.4, 0.5, 0.67, 1, 1.25, 2) at every H_b of the
# paper's Table I (1.0, 1.2, 1.4, 1.6, 1.7, 1.8, 1.9, 2.0 d), base seeds 1-3,
# and seeds 4-5 more for Phi = 2 (Set 6 over five seeds). One JSON report per
# base in the work directory (written atomically; rerun to continue), then
# paper/fig14/table.py collects them into data/results/fig14_bases.
#
#   bash paper/fig14/run.sh [work_dir]
#
# Each pour runs on one thread (docs/commands.md): these are the bases the
# chute pours for the same recipe with the same program.
#
# Wall time on the 2-core development machine, shared with other runs:
# 1-4 min a base at Phi = 1-2, seconds at Phi <= 0.67.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root/scripts/setup.sh"
work="${1:-$build/fig14_bases}"
mkdir -p "$work"
hbs=(1.0 1.2 1.4 1.6 1.7 1.8 1.9 2.0)
one() {  # one PHI HB SEED
  local f="$work/phi$1_hb$2_seed$3.json"
  [ -s "$f" ] && return 0
  if ! "$build/dem3d" base --type poured --phi "$1" --hb "$2" --base-seed "$3" --json \
    > "$f.tmp" 2> "$f.log"; then
    echo "phi $1, H_b $2 d, seed $3 FAILED: $(tail -1 "$f.log")"
    return 0
  fi
  echo "base --type poured --phi $1 --hb $2 --base-seed $3 --json" > "${f%.json}.command.txt"
  mv "$f.tmp" "$f"
  echo "phi $1, H_b $2 d, seed $3 done"
}
for seed in 1 2 3; do
  for phi in 0.4 0.5 0.67 1 1.25 2; do
    for hb in "${hbs[@]}"; do one "$phi" "$hb" "$seed"; done
  done
done
for seed in 4 5; do
  for hb in "${hbs[@]}"; do one 2 "$hb" "$seed"; done
done
"${PYTHON:-python3}" "$root/paper/fig14/table.py" "$work" "$root/data/results/fig14_bases"
