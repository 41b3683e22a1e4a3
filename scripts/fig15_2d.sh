#!/usr/bin/env bash
# Fig. 15 in 2D (the paper's Sec. IV.B, Eq. 12-13): the whole of Set 11 at
# 25 deg with the flow-base friction mu-base = 0.1, 0.5, 1.0 (one sweep) and
# the flow-base restitution e-base = 0.1, 0.5, 1.0 (another); each sweep
# computes sigma_mu or sigma_e per base (sensitivity.csv, sigma_vs_Ra.svg).
# The mu-base = e-base = 0.5 cases are the paper's defaults, the very runs of
# data/results/set11_2d (same configuration, a blow-up retried at dt/2 here
# where it had none there): they are copied in, not rerun, under the names
# and commands of these sweeps; a case missing there runs here.
#
#   [JOBS=N] bash scripts/fig15_2d.sh [work_dir]   # resumable: rerun to continue
#
# Wall time on the 2-core development machine: 140 cases, about 40-80 s each.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
work="${1:-$build/paper_results}"
opts=(--time 15 --snapshot-interval 0 --retry-dt 1)
for axis in mu-base e-base; do
  out="$work/fig15_2d_$axis"
  vary=(--vary "$axis=0.1,0.5,1")
  mkdir -p "$out/cases"
  "$build/dem2d" sweep --set 11 "${vary[@]}" "${opts[@]}" --list | grep "_$axis-0.5_" |
    while IFS= read -r line; do
      name=${line%%: *}
      from="$root/data/results/set11_2d/cases/${name/_$axis-0.5/}"
      to="$out/cases/$name"
      [ -s "$from/summary.json" ] && [ ! -e "$to" ] || continue
      mkdir -p "$to"
      cp "$from/summary.json" "$from/profile.csv" "$to/"
      echo "dem2d ${line#*: } ${opts[*]}" > "$to/command.txt"
    done
  "$build/dem2d" sweep --set 11 "${vary[@]}" "${opts[@]}" --jobs "${JOBS:-2}" --out "$out" || true
  dest="$root/data/results/fig15_2d/$axis"
  mkdir -p "$dest"
  cp "$out"/results.csv "$out"/*.csv "$out"/*.svg "$out"/figures.gp "$dest/" 2>/dev/null || true
  for c in "$out"/cases/*/; do
    [ -s "$c/summary.json" ] || continue
    mkdir -p "$dest/cases/$(basename "$c")"
    cp "$c"/summary.json "$c"/command.txt "$dest/cases/$(basename "$c")/"
  done
done
echo "data/results/fig15_2d updated from $work"
