#!/usr/bin/env bash
# The sweep functions of paper/lib/sweeps.sh, which the figure scripts use to
# keep their runs in data/results and to take them back: keep_sweep (all,
# or the cases only), restore_sweep (never over a case under way) and
# copy_default (the 0.5 case of an axis from another sweep's run).
#
#   bash tests/paper/sweeps_test.sh DEM2D
set -euo pipefail
dem2d=$1
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root/paper/lib/sweeps.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A sweep's work directory: two finished cases, one under way (a checkpoint, no summary).
out=$tmp/work/sweep
for c in a_seed1 b_seed1; do
  mkdir -p "$out/cases/$c"
  echo "{\"case\": \"$c\"}" > "$out/cases/$c/summary.json"
  echo "dem2d chute --case $c" > "$out/cases/$c/command.txt"
  echo "y,v_x" > "$out/cases/$c/profile.csv"
  echo "t,ke" > "$out/cases/$c/timeseries.csv"
done
echo "x,y" > "$out/cases/a_seed1/base.csv"
mkdir -p "$out/cases/c_seed1" && echo checkpoint > "$out/cases/c_seed1/checkpoint.bin"
echo "case,ratio" > "$out/results.csv"
echo "<svg/>" > "$out/ratio_vs_Ra.svg"
echo "plot" > "$out/figures.gp"

# keep_sweep: the results, the figures and the finished cases' files; nothing of the unfinished one.
dest=$tmp/results/sweep
keep_sweep "$out" "$dest"
for f in results.csv ratio_vs_Ra.svg figures.gp cases/a_seed1/summary.json cases/a_seed1/command.txt \
         cases/a_seed1/profile.csv cases/a_seed1/timeseries.csv cases/a_seed1/base.csv cases/b_seed1/summary.json; do
  [ -s "$dest/$f" ] || fail "keep_sweep did not keep $f"
done
[ ! -e "$dest/cases/b_seed1/base.csv" ] || fail "keep_sweep made a base.csv the case lacks"
[ ! -e "$dest/cases/c_seed1" ] || fail "keep_sweep kept a case under way"

# keep_sweep ... cases: a sweep over part of the values adds its cases and
# leaves the whole sweep's results.csv and figures as they were.
echo "case,ratio,whole" > "$dest/results.csv"
mkdir -p "$out/cases/d_seed1" && echo '{}' > "$out/cases/d_seed1/summary.json" && echo cmd > "$out/cases/d_seed1/command.txt"
keep_sweep "$out" "$dest" cases
[ "$(cat "$dest/results.csv")" = "case,ratio,whole" ] || fail "keep_sweep cases overwrote results.csv"
[ -s "$dest/cases/d_seed1/summary.json" ] || fail "keep_sweep cases did not keep the new case"

# restore_sweep: every kept case back into a work directory that lacks it,
# byte for byte; a case under way there (a checkpoint, no summary) stays as it is.
lost=$tmp/work/lost
mkdir -p "$lost/cases/b_seed1" && echo checkpoint > "$lost/cases/b_seed1/checkpoint.bin"
restore_sweep "$dest" "$lost"
cmp -s "$dest/cases/a_seed1/summary.json" "$lost/cases/a_seed1/summary.json" || fail "restore_sweep: a_seed1's summary"
cmp -s "$dest/cases/a_seed1/base.csv" "$lost/cases/a_seed1/base.csv" || fail "restore_sweep: a_seed1's base.csv"
[ ! -e "$lost/cases/b_seed1/summary.json" ] || fail "restore_sweep wrote into a case under way"
[ -s "$lost/cases/b_seed1/checkpoint.bin" ] || fail "restore_sweep removed a checkpoint"
[ -s "$lost/cases/d_seed1/summary.json" ] || fail "restore_sweep: d_seed1"
# A kept case without its command is not a finished case to `sweep`: not restored.
rm "$dest/cases/d_seed1/command.txt" && rm -r "$lost/cases/d_seed1"
restore_sweep "$dest" "$lost"
[ ! -e "$lost/cases/d_seed1" ] || fail "restore_sweep restored a case without its command"

# copy_default: the axis's 0.5 case taken from a run of the same configuration
# named without the axis, its command written with the caller's options;
# an existing case is not overwritten.
opts=(--time 1)
from=$tmp/work/default/cases/phi-1_eps-0.2_seed1
mkdir -p "$from" && echo '{"ratio": 0.1}' > "$from/summary.json" && echo "y" > "$from/profile.csv"
to=$tmp/work/mu
copy_default dem2d --set 11 --vary phi=1 --vary eps=0.2 -- "$tmp/work/default/cases" "" "$to" mu-base
case=$to/cases/phi-1_eps-0.2_mu-base-0.5_seed1
cmp -s "$from/summary.json" "$case/summary.json" || fail "copy_default: the summary"
[ "$(cat "$case/command.txt")" = "dem2d chute --set 11 --phi 1 --eps 0.2 --mu-base 0.5 --seed 1 --base-seed 1 --time 1" ] ||
  fail "copy_default: command.txt is '$(cat "$case/command.txt")'"
[ "$(ls "$to/cases")" = "phi-1_eps-0.2_mu-base-0.5_seed1" ] || fail "copy_default copied more than the 0.5 case"
echo '{"ratio": 0.2}' > "$from/summary.json"
copy_default dem2d --set 11 --vary phi=1 --vary eps=0.2 -- "$tmp/work/default/cases" "" "$to" mu-base
grep -q 0.1 "$case/summary.json" || fail "copy_default overwrote a case"
# From another axis's sweep (FROM_AXIS): e-base's 0.5 case is mu-base's.
copy_default dem2d --set 11 --vary phi=1 --vary eps=0.2 -- "$to/cases" mu-base "$tmp/work/e" e-base
[ -s "$tmp/work/e/cases/phi-1_eps-0.2_e-base-0.5_seed1/summary.json" ] || fail "copy_default from mu-base to e-base"
cmp -s "$from/profile.csv" "$tmp/work/e/cases/phi-1_eps-0.2_e-base-0.5_seed1/profile.csv" || fail "copy_default: the profile"
# A source case kept without its profile (data/results keeps what the run wrote): the summary alone.
rm "$to/cases/phi-1_eps-0.2_mu-base-0.5_seed1/profile.csv"
copy_default dem2d --set 11 --vary phi=1 --vary eps=0.2 -- "$to/cases" mu-base "$tmp/work/e2" e-base
[ -s "$tmp/work/e2/cases/phi-1_eps-0.2_e-base-0.5_seed1/summary.json" ] && [ -s "$tmp/work/e2/cases/phi-1_eps-0.2_e-base-0.5_seed1/command.txt" ] ||
  fail "copy_default of a case without profile.csv"
echo "sweeps: all checks passed"
