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
#   [JOBS=N] bash scripts/fig15_2d.sh [work_dir]   # resumable: rerun to continue
#
# Wall time on the 2-core development machine: 146 cases, 1-20 min each
# (flows that accelerate for the whole 15 s, at mu-base = 0.1 and e-base = 1,
# are the slow ones).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
work="${1:-$build/paper_results}"
pin_programs "$work"
opts=(--time 15 --snapshot-interval 0 --retry-dt 1)
flat=(--vary base-type=flat --vary phi=1 --vary eps=0)

# copy_default SWEEP_ARGS... -- FROM_DIR FROM_AXIS OUT AXIS: the 0.5 case of
# AXIS from the finished case of FROM_DIR (named with FROM_AXIS-0.5, or without
# it when FROM_AXIS is empty) into OUT, unless there already.
copy_default() {
  local args=()
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  shift
  local from_dir=$1 from_axis=$2 out=$3 axis=$4
  "$dem2d" sweep "${args[@]}" --vary "$axis=0.1,0.5,1" "${opts[@]}" --list | grep "_$axis-0.5_" |
    while IFS= read -r line; do
      name=${line%%: *}
      if [ -n "$from_axis" ]; then src=${name/_$axis-0.5/_$from_axis-0.5}; else src=${name/_$axis-0.5/}; fi
      from="$from_dir/$src"
      to="$out/cases/$name"
      [ -s "$from/summary.json" ] && [ ! -e "$to" ] || continue
      mkdir -p "$to"
      cp "$from/summary.json" "$from/profile.csv" "$to/"
      echo "dem2d ${line#*: } ${opts[*]}" > "$to/command.txt"
    done
}

# sweep NAME SWEEP_ARGS... AXIS: run one sweep and copy its results to data/results.
sweep() {
  local name=$1
  shift
  local axis=${*: -1}
  local args=("${@:1:$#-1}")
  local out="$work/fig15_2d_$name"
  mkdir -p "$out/cases"
  "$dem2d" sweep "${args[@]}" --vary "$axis=0.1,0.5,1" "${opts[@]}" --jobs "${JOBS:-2}" --out "$out" || true
  local dest="$root/data/results/fig15_2d/$name"
  mkdir -p "$dest"
  cp "$out"/results.csv "$out"/*.svg "$out"/figures.gp "$dest/" 2>/dev/null || true
  for c in "$out"/cases/*/; do
    [ -s "$c/summary.json" ] || continue
    mkdir -p "$dest/cases/$(basename "$c")"
    cp "$c"/summary.json "$c"/command.txt "$dest/cases/$(basename "$c")/"
  done
}

# The flat plane first (few cases, the paper's main contrast).
sweep flat_mu-base --set 11 "${flat[@]}" mu-base
mkdir -p "$work/fig15_2d_flat_e-base/cases"
copy_default --set 11 "${flat[@]}" -- "$work/fig15_2d_flat_mu-base/cases" mu-base "$work/fig15_2d_flat_e-base" e-base
sweep flat_e-base --set 11 "${flat[@]}" e-base
for axis in mu-base e-base; do
  mkdir -p "$work/fig15_2d_$axis/cases"
  copy_default --set 11 -- "$root/data/results/set11_2d/cases" "" "$work/fig15_2d_$axis" "$axis"
  sweep "$axis" --set 11 "$axis"
done
echo "data/results/fig15_2d updated from $work"
