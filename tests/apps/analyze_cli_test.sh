#!/usr/bin/env bash
# Command-line tests of `analyze`: the snapshots of a chute run analysed
# again give the run's own measurements within the statistical errors they
# report (same window, coarser sampling); outputs and keys; bad input.
#
#   bash analyze_cli_test.sh <dem2d> <dem3d> <data_dir>
set -u
DEM2D=$1
DEM3D=$2
export DEM_DATA_DIR="$(cd "$3" && pwd)"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_analyze_test.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
n_pass=0
n_fail=0
pass() { echo "PASS: $1"; n_pass=$((n_pass + 1)); }
fail() { echo "FAIL: $1: $2"; n_fail=$((n_fail + 1)); }

# A small 2D flow to a steady state (about 8 s here), snapshots every 0.02 s.
"$DEM2D" base --type line --eps 0.4 --out "$WORK/base.csv" >/dev/null
"$DEM2D" chute --base "$WORK/base.csv" --phi 1 --height 10 --time 6 --snapshot-interval 0.02 \
  --checkpoint-interval 0 --out "$WORK/run" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -ne 0 ] || ! python3 -c "import json,sys; sys.exit(0 if json.load(open('$WORK/run/summary.json'))['steady'] else 1)"; then
  fail "the chute run to analyse is steady" "rc $rc; $(tail -n 3 "$WORK/err")"
else
  pass "the chute run to analyse is steady"
  read -r tilt window < <(python3 -c "
import json; s = json.load(open('$WORK/run/summary.json')); w = s['measure_window']
print(repr(s['tilt_time']), f'{w[0]!r},{w[1]!r}')")
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/base.csv" --tilt-time "$tilt" --window "$window" \
    --out "$WORK/an" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 0 ] && python3 - "$WORK/run/summary.json" "$WORK/an/summary.json" <<'PY'
import json, math, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b["steady"] and b["analyzed"]["format"] == "vtk", b["analyzed"]
assert b["sampled_every"] > 2 * a["sampled_every"], (a["sampled_every"], b["sampled_every"])
assert b["n_flow"] == a["n_flow"] and b["files"] == ["summary.json", "profile.csv", "timeseries.csv", "base.csv",
                                                     "base.vtp"], b["files"]  # 2D: no voids; --no-plots
# The base as analysed, kept beside the results: the run's own.
rows = lambda p: [l for l in open(p) if not l.startswith("#")]
ba, bb = (rows(p.replace("summary.json", "base.csv")) for p in sys.argv[1:3])
assert len(bb) > 5 and ba == bb, (len(ba), len(bb))
# Snapshots carry no contact forces: the stress is the kinetic part, and the summary says so;
# mu and I, of the whole stress, are not given (the kinetic part's would read as them).
assert a["rheology"]["stress"] == "kinetic and contact" and b["rheology"]["stress"].startswith("kinetic only"), \
    (a["rheology"]["stress"], b["rheology"]["stress"])
assert a["rheology"]["mu_bulk"] > 0.1 and a["rheology"]["inertial_number_bulk"] > 0, a["rheology"]
assert b["rheology"]["mu_bulk"] is None and b["rheology"]["inertial_number_bulk"] is None, b["rheology"]
for k in ("ratio", "v_xb", "v_xs"):
    ea, eb = a[k + "_error"], b[k + "_error"]
    assert ea > 0 and eb > 0, (k, ea, eb)
    assert abs(a[k] - b[k]) <= 3 * math.hypot(ea, eb), (k, a[k], b[k], ea, eb)
assert abs(a["flow_height"] - b["flow_height"]) <= 0.5 * a["inputs"]["dp"], (a["flow_height"], b["flow_height"])
PY
  then pass "analyze of the run's snapshots: the same v_xb, v_xs, ratio within 3 standard errors"
  else fail "analyze of the run's snapshots agrees" "rc $rc; $(tail -n 3 "$WORK/err")"; fi
  for f in summary.json profile.csv timeseries.csv; do
    [ -s "$WORK/an/$f" ] || fail "analyze writes $f" "missing"
  done
  # The steady-state search on the snapshots alone runs too (it may decide later or not at all).
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/base.csv" --tilt-time "$tilt" --out "$WORK/an2" \
    --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
  if [ $? -eq 0 ] && grep -q "^flow: " "$WORK/out"; then pass "analyze searches for a steady state"
  else fail "analyze searches for a steady state" "$(tail -n 3 "$WORK/err")"; fi
fi

# Bad input: exit 2, the option or file named, nothing written.
expect_error() {
  local name=$1 word=$2
  shift 2
  rm -rf "$WORK/bad"
  "$@" >"$WORK/out" 2>"$WORK/err"
  local rc=$?
  if [ $rc -eq 2 ] && grep -qF -- "$word" "$WORK/err" && [ ! -e "$WORK/bad/summary.json" ]; then pass "$name"
  else fail "$name" "rc $rc; $(head -c 300 "$WORK/err")"; fi
}
expect_error "analyze without --dump" "--dump" "$DEM2D" analyze --base "$WORK/base.csv" --out "$WORK/bad"
expect_error "analyze: a pattern matching nothing" "no file matches" \
  "$DEM2D" analyze --dump "$WORK/nothing.*" --base "$WORK/base.csv" --out "$WORK/bad"
expect_error "analyze: VTK files without their .pvd" ".pvd" \
  "$DEM2D" analyze --dump "$WORK/run/snapshots/chute_00000*.vtp" --base "$WORK/base.csv" --out "$WORK/bad"
FIX="$(cd "$(dirname "${BASH_SOURCE[0]}")/../data/bases" && pwd)"
expect_error "analyze: dumps without velocities" "vx vy vz" \
  "$DEM3D" analyze --dump "$FIX/poured_pour_frames.dump" --base "$FIX/poured_z.data" --out "$WORK/bad"
expect_error "analyze: a bad --window" "--window" \
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/base.csv" --window 5 --out "$WORK/bad"

# A given window must lie within the snapshots; one that fails the steady
# test is averaged as asked but not called steady.
if [ -s "$WORK/run/summary.json" ]; then
  read -r tilt last < <(python3 -c "
import json; s = json.load(open('$WORK/run/summary.json')); print(repr(s['tilt_time']), repr(s['simulated_time']))")
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/base.csv" --tilt-time "$tilt" \
    --window "$tilt,$(python3 -c "print($last + 1.0)")" --out "$WORK/win_out" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 2 ] && grep -q "reaches outside the snapshots" "$WORK/err" && [ ! -e "$WORK/win_out/summary.json" ]; then
    pass "analyze --window past the last snapshot: refused, not averaged over what is there"
  else fail "analyze --window past the last snapshot" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/base.csv" --tilt-time "$tilt" \
    --window "$tilt,$(python3 -c "print($tilt + 0.6)")" --out "$WORK/win_forced" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 0 ] && python3 -c "
import json, sys; s = json.load(open('$WORK/win_forced/summary.json'))
sys.exit(0 if s['flow_state'] == 'forced window, not steady' and s['steady'] is False and s['ratio'] is None else 1)"; then
    pass "analyze --window over the transient: 'forced window, not steady', steady false"
  else fail "analyze --window over the transient" "rc $rc; $(head -c 300 "$WORK/win_forced/summary.json" 2>/dev/null)"; fi
fi

# The base must be this run's: shifted 5 cm down, it is refused (it gave a
# ratio of 0; another box: tests/apps/lammps_cli_test.sh, with dumps that
# state their box).
if [ -s "$WORK/run/summary.json" ]; then
  awk -F, 'BEGIN { OFS = "," } /^# wall / { print "# wall", $0 ~ /wall/ ? substr($0, 8) - 0.05 : ""; next }
            /^#/ || $1 == "x" { print; next } { $2 = $2 - 0.05; print }' "$WORK/run/base.csv" \
    >"$WORK/shifted.csv"
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/shifted.csv" --out "$WORK/shifted" --quiet --no-plots \
    >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 2 ] && grep -q "is not under this flow" "$WORK/err" && [ ! -e "$WORK/shifted/summary.json" ]; then
    pass "analyze with the base shifted 5 cm down: refused"
  else fail "analyze with a shifted base" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
fi

# A command never replaces another's files: a chute run given to analyze as
# --out (its own snapshots as input) is refused and left whole; an analysis
# given to chute likewise; analyze into its own earlier folder replaces it.
if [ -s "$WORK/run/summary.json" ]; then
  before=$(cd "$WORK/run" && find . -type f ! -name .lock | sort | xargs md5sum)
  "$DEM2D" analyze --dump "$WORK/run/chute.pvd" --base "$WORK/run/base.csv" --out "$WORK/run" --quiet \
    >"$WORK/out" 2>"$WORK/err"
  rc=$?
  after=$(cd "$WORK/run" && find . -type f ! -name .lock | sort | xargs md5sum)
  if [ $rc -eq 2 ] && [ "$before" = "$after" ] && grep -q "output folder of 'chute'" "$WORK/err"; then
    pass "analyze --out a chute run's folder: refused, every file of the run kept"
  else fail "analyze --out a chute run's folder refused" "rc $rc, files changed: $([ "$before" = "$after" ] && echo no || echo yes); $(tail -n 2 "$WORK/err")"; fi
  # A run written before manifests is known by its files.
  cp -r "$WORK/run" "$WORK/run_old" && rm "$WORK/run_old/manifest.json"
  "$DEM2D" analyze --dump "$WORK/run_old/chute.pvd" --base "$WORK/run_old/base.csv" --out "$WORK/run_old" --quiet \
    >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 2 ] && [ -s "$WORK/run_old/checkpoint.bin" ] && [ -d "$WORK/run_old/snapshots" ] && grep -q "by its files" "$WORK/err"; then
    pass "a chute folder without a manifest is refused too"
  else fail "a chute folder without a manifest is refused" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
  if [ -s "$WORK/an/summary.json" ]; then
    "$DEM2D" chute --height 5 --time 0.1 --out "$WORK/an" --quiet >"$WORK/out" 2>"$WORK/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -q "output folder of 'analyze'" "$WORK/err" && [ ! -e "$WORK/an/checkpoint.bin" ]; then
      pass "chute --out an analysis folder: refused before writing"
    else fail "chute --out an analysis folder refused" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
    # The snapshots analysed from inside the analysis folder itself are not removed by it.
    cp -r "$WORK/run/snapshots" "$WORK/run/chute.pvd" "$WORK/an/"
    "$DEM2D" analyze --dump "$WORK/an/chute.pvd" --base "$WORK/an/base.csv" --out "$WORK/an" --quiet --no-plots \
      >"$WORK/out" 2>"$WORK/err"
    rc=$?
    if [ $rc -eq 0 ] && [ -s "$WORK/an/chute.pvd" ] && [ -d "$WORK/an/snapshots" ] && grep -q "earlier analysis: replaced" "$WORK/an/summary.json"; then
      pass "analyze into its own folder: replaced, its input snapshots there kept"
    else fail "analyze into its own folder" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
  fi
fi

echo
echo "analyze CLI: $n_pass passed, $n_fail failed"
[ "$n_fail" -eq 0 ]
