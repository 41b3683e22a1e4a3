#!/usr/bin/env bash
# Why the paper's 3D flows slip and ours do not: the reduced-size screening.
# Each candidate cause (an option of chute and base) alone, then the pairs
# that make sense, on seven bases at 30 deg, 15 x 5 d_p, 30 d_p of flow
# (about 2,600 spheres), run 6 s after the tilt: Phi = 2 at H_b 1.0 and
# 1.8 d (Set 6), Phi = 1 at 1.0, 1.8, 2.0 d (Set 4), Phi = 0.5 at 1.8 d
# (Set 2) and the flat plane (Set 9); and Fig. 15's cells (the base's mu
# and e at 0.1 and 1) on the Phi = 2, H_b = 1.8 d base and the flat plane's
# mu = 0.1, of the default and of the base free to turn. Each finished case is copied to data/results/paper_3d/screen/
# (summary, time series, profile, command) and the table remade
# (paper/discrepancies_3d/table_screen.py: table.md). Resumable: a case whose summary is
# kept is not run again, one with a checkpoint continues from it.
#
#   [JOBS=2] [ONLY=REGEX] bash paper/discrepancies_3d/run_screen.sh [work_dir]
#
# Wall time on the 2-core development machine: about 2 min a case at
# dt = 1e-5 s on one core, 10 min at 2e-6 s.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}/paper_3d_screen"
pin_programs "$work"
keep="$root/data/results/paper_3d/screen"
mkdir -p "$work/cases" "$keep/cases"

# --retry-dt 1: a flow that runs away on a smooth base can blow up at the
# paper's dt; it is run again from the start at dt/2 (the summary's
# inputs.dt says which step ran).
size=(--length 15 --width 5 --height 30 --time 6 --snapshot-interval 0 --checkpoint-interval 0.5 --retry-dt 1 --quiet)
declare -A bases=(
  [phi2_hb1.0]="--set 6 --hb 1.0" [phi2_hb1.8]="--set 6 --hb 1.8"
  [phi1_hb1.0]="--set 4 --hb 1.0" [phi1_hb1.8]="--set 4 --hb 1.8" [phi1_hb2.0]="--set 4 --hb 2.0"
  [phi0.5_hb1.8]="--set 2 --hb 1.8" [flat]="--set 9"
)
base_order=(phi2_hb1.8 phi1_hb1.8 phi2_hb1.0 phi1_hb1.0 phi1_hb2.0 phi0.5_hb1.8 flat)
# Candidates (name|options), each on every base (the pour's options not on the flat plane).
candidate_cases() {
  local c name opts b
  for c in "$@"; do
    name=${c%%|*} opts=${c#*|}
    for b in "${base_order[@]}"; do
      if [ "$b" = flat ] && [[ "$opts" == *pour* || "$opts" == *trim* ]]; then continue; fi
      plan+=("${name}__$b|${bases[$b]} $opts")
    done
  done
}
# Fig. 15's cells of a candidate: the base's mu and e on the Phi = 2, H_b = 1.8 d base, the flat plane's mu = 0.1.
fig15_cells() {
  local name=${1%%|*} opts=${1#*|} cell
  for cell in "mu0.1|--mu-base 0.1" "mu1|--mu-base 1" "e0.1|--e-base 0.1" "e1|--e-base 1"; do
    plan+=("${name}_${cell%%|*}__phi2_hb1.8|${bases[phi2_hb1.8]} $opts ${cell#*|}")
  done
  plan+=("${name}_mu0.1__flat|${bases[flat]} $opts --mu-base 0.1")
}
# A few cases of a candidate: NAME|OPTIONS then the bases.
some_cases() {
  local name=${1%%|*} opts=${1#*|} b
  shift
  for b in "$@"; do plan+=("${name}__$b|${bases[$b]} $opts"); done
}
# In the order they run: each cause alone (the cheap ones first); Fig. 15's
# cells of the base free to turn; its decisive cells at dt = 2e-6 s (does
# the slip stay at a finer step?) and with a second seed; Fig. 15's cells of
# the default; the default's slip cases at 2e-6 s; the other causes and the
# pairs; the rest at 2e-6 s.
plan=()
candidate_cases "default|" "spin|--base-spin free" "damping|--damping paper-literal"
fig15_cells "spin|--base-spin free"
some_cases "spin+dt2e-6|--base-spin free --dt 2e-6" phi2_hb1.8 phi1_hb1.0
some_cases "spin_seed2|--base-spin free --seed 2 --base-seed 2" phi2_hb1.8 phi1_hb1.0 phi1_hb1.8 phi2_hb1.0
fig15_cells "default|"
# The other causes on the three bases that tell most first (the turning base's slip ones), then the rest.
for c in "linear|--law linear" "trim|--trim centre" "pour_mu0|--pour-mu 0" "pour_e1|--pour-e 1" \
         "spin+trim|--base-spin free --trim centre" "spin+pour_mu0|--base-spin free --pour-mu 0" \
         "spin+linear|--base-spin free --law linear"; do
  some_cases "$c" phi2_hb1.8 phi1_hb1.0 phi2_hb1.0
done
some_cases "dt2e-6|--dt 2e-6" phi2_hb1.0 phi2_hb1.8
candidate_cases "linear|--law linear" "spin+linear|--base-spin free --law linear" "trim|--trim centre" \
  "spin+trim|--base-spin free --trim centre" "pour_mu0|--pour-mu 0" "spin+pour_mu0|--base-spin free --pour-mu 0" \
  "pour_e1|--pour-e 1" "linear+damping|--law linear --damping paper-literal"
some_cases "spin+dt2e-6|--base-spin free --dt 2e-6" phi2_hb1.0 phi1_hb1.8 phi1_hb2.0 phi0.5_hb1.8 flat
some_cases "dt2e-6|--dt 2e-6" phi1_hb1.0 phi1_hb1.8 phi1_hb2.0 phi0.5_hb1.8 flat

run_case() {  # run_case NAME OPTIONS: one case, resumed where it stopped
  local name=$1 opts=$2 dir="$work/cases/$1"
  [ -s "$keep/cases/$name/summary.json" ] && return 0
  # A case begun without --retry-dt that blew up: begun again with it.
  if [ ! -s "$dir/summary.json" ] && [ -s "$dir/log.txt" ] && grep -q "error: blow-up" "$dir/log.txt" &&
     ! grep -q -- "--retry-dt" "$dir/command.txt"; then
    rm -rf "$dir"
  fi
  if [ -s "$dir/summary.json" ]; then :
  elif [ -s "$dir/checkpoint.bin" ]; then
    "$dem3d" chute --restart "$dir" --quiet >>"$dir/log.txt" 2>&1 || { echo "paper_3d_screen: $name failed (see $dir/log.txt)" >&2; return 0; }
  else
    mkdir -p "$dir"
    # shellcheck disable=SC2086
    echo "dem3d chute $opts ${size[*]}" >"$dir/command.txt"
    # shellcheck disable=SC2086
    "$dem3d" chute $opts "${size[@]}" --out "$dir" >"$dir/log.txt" 2>&1 || { echo "paper_3d_screen: $name failed (see $dir/log.txt)" >&2; return 0; }
  fi
  mkdir -p "$keep/cases/$name.tmp"
  cp "$dir"/summary.json "$dir"/timeseries.csv "$dir"/profile.csv "$dir"/command.txt "$keep/cases/$name.tmp/"
  rm -rf "$keep/cases/$name" && mv "$keep/cases/$name.tmp" "$keep/cases/$name"
  python3 "$root/paper/discrepancies_3d/table_screen.py" "$keep" >/dev/null
  echo "paper_3d_screen: $name done ($(date -u +%H:%M))"
}
export -f run_case
export work keep dem3d root
size_text="${size[*]}"
export size_text
for p in "${plan[@]}"; do
  if [ -n "${ONLY:-}" ] && ! [[ "${p%%|*}" =~ $ONLY ]]; then continue; fi
  printf '%s\0' "$p"
done | xargs -0 -P "${JOBS:-2}" -I{} bash -c 'size=($size_text); p="$1"; run_case "${p%%|*}" "${p#*|}"' _ {}
python3 "$root/paper/discrepancies_3d/table_screen.py" "$keep"
echo "data/results/paper_3d/screen updated from $work"
