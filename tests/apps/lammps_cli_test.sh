#!/usr/bin/env bash
# Command-line tests of `chute --engine lammps`: a few hundred steps of a
# small 2D case on LAMMPS (serial and on 2 MPI ranks), the deck accepted,
# the dumps analysed into the usual outputs; --dry-run; a LAMMPS that fails.
#
#   bash lammps_cli_test.sh <dem2d> <dem3d> <data_dir>
set -u
DEM2D=$1
export DEM_DATA_DIR="$(cd "$3" && pwd)"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_lammps_test.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
n_pass=0
n_fail=0
pass() { echo "PASS: $1"; n_pass=$((n_pass + 1)); }
fail() { echo "FAIL: $1: $2"; n_fail=$((n_fail + 1)); }
if ! command -v lmp >/dev/null 2>&1; then
  echo "FAIL: lmp not found (scripts/setup.sh installs Debian's lammps)"
  exit 1
fi
"$DEM2D" base --type line --eps 0.4 --out "$WORK/base.csv" >/dev/null
CASE=(--base "$WORK/base.csv" --phi 1 --height 6 --settle-time 0.2 --time 0.06 --dump-interval 0.005
      --steady-window 2 --measure-window 1 --quiet --no-plots)

"$DEM2D" chute "${CASE[@]}" --engine lammps --out "$WORK/one" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$WORK/one" <<'PY'
import json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
assert s["engine"].startswith("lammps"), s["engine"]
assert s["analyzed"]["frames"] >= 10, s["analyzed"]
assert abs(s["analyzed"]["first_time"] - s["tilt_time"]) < 1e-9, (s["analyzed"], s["tilt_time"])
assert s["n_flow"] > 0 and "lammps/" in s["files"], s["files"]
for f in ("profile.csv", "timeseries.csv", "lammps/in.chute", "lammps/case.data", "lammps/log.lammps"):
    assert os.path.getsize(os.path.join(d, f)) > 0, f
deck = open(os.path.join(d, "lammps/in.chute")).read()
for w in ("hertz/material", "damping tsuji", "tangential mindlin NULL 0.0", "wall/gran", "enforce2d", "reset_timestep"):
    assert w in deck, w
# The flow moved down the slope on LAMMPS: the mean velocity grows after the tilt.
rows = [l.split(",") for l in open(os.path.join(d, "timeseries.csv")).read().split("\n")[1:] if l]
assert float(rows[-1][5]) > float(rows[0][5]) + 0.01, (rows[0][5], rows[-1][5])
PY
then pass "chute --engine lammps: LAMMPS runs the deck, its dumps analysed"
else fail "chute --engine lammps" "rc $rc; $(tail -n 5 "$WORK/err")"; fi

"$DEM2D" chute "${CASE[@]}" --engine lammps --ranks 2 --out "$WORK/two" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q "2 MPI\|1 by 2\|2 by 1" "$WORK/two/lammps/log.lammps" && [ -s "$WORK/two/summary.json" ]; then
  pass "chute --engine lammps --ranks 2 (mpirun)"
else fail "chute --engine lammps --ranks 2" "rc $rc; $(tail -n 5 "$WORK/err")"; fi

"$DEM2D" chute "${CASE[@]}" --engine lammps --dry-run --out "$WORK/dry" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && [ -s "$WORK/dry/lammps/in.chute" ] && [ -s "$WORK/dry/lammps/case.data" ] &&
   [ ! -e "$WORK/dry/summary.json" ] && grep -q "lmp -in in.chute" "$WORK/out"; then pass "--dry-run writes the deck only"
else fail "--dry-run" "rc $rc; $(tail -n 3 "$WORK/err")"; fi

"$DEM2D" chute "${CASE[@]}" --engine lammps --lammps-command "lmp -var bad" --out "$WORK/bad" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 1 ] && grep -q "LAMMPS failed" "$WORK/err" && [ ! -e "$WORK/bad/summary.json" ]; then
  pass "a LAMMPS that fails: exit 1, its log quoted, nothing analysed"
else fail "a LAMMPS that fails" "rc $rc; $(tail -n 3 "$WORK/err")"; fi
"$DEM2D" chute "${CASE[@]}" --engine lammps --lammps-command "no-such-lmp" --out "$WORK/none" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 1 ] && grep -q "not found" "$WORK/err"; then pass "LAMMPS not installed: said so"
else fail "LAMMPS not installed" "rc $rc; $(tail -n 3 "$WORK/err")"; fi
"$DEM2D" chute "${CASE[@]}" --ranks 2 --out "$WORK/x" >"$WORK/out" 2>"$WORK/err"
if [ $? -eq 2 ] && grep -q -- "--engine lammps" "$WORK/err"; then pass "--ranks without --engine lammps is refused"
else fail "--ranks without --engine lammps" "$(tail -n 2 "$WORK/err")"; fi

echo
echo "lammps CLI: $n_pass passed, $n_fail failed"
[ "$n_fail" -eq 0 ]
