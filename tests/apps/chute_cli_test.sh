#!/usr/bin/env bash
# Command-line tests of `dem2d chute` / `dem3d chute`: a tiny run writes
# every output with consistent contents, --print-config round-trips through
# --config, --restart continues from a checkpoint, a damaged checkpoint is
# refused, and bad input exits 2 with a clear message and writes nothing.
#
#   bash chute_cli_test.sh <dem2d> <dem3d> <data_dir>
set -u
if [ $# -ne 3 ]; then
  echo "usage: $0 <dem2d> <dem3d> <data_dir>" >&2
  exit 2
fi
DEM2D=$1
DEM3D=$2
export DEM_DATA_DIR=$3
WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_chute_test.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
n_pass=0
n_fail=0
pass() { echo "PASS: $1"; n_pass=$((n_pass + 1)); }
fail() { echo "FAIL: $1: $2"; [ -s "$WORK/err" ] && sed 's/^/      stderr: /' "$WORK/err" | head -5; n_fail=$((n_fail + 1)); }

# A tiny run: 3 d_p of flow over the built-in base, windows of a few sqrt(d_p/g).
TINY=(--settle-time 0.1 --settle-tolerance 1e-3 --time 0.15 --steady-window 2
      --measure-window 1 --sample-interval 0.5 --snapshot-interval 0.05 --checkpoint-interval 0.05
      --quiet)

for dim in 2 3; do
  exe=$DEM2D
  [ $dim -eq 3 ] && exe=$DEM3D
  out=$WORK/run$dim
  "$exe" chute --height 3 "${TINY[@]}" --out "$out" >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -ne 0 ]; then fail "${dim}D tiny run" "exit $rc"; continue; fi
  missing=""
  for f in summary.json profile.csv timeseries.csv chute.pvd checkpoint.bin base.csv; do
    [ -s "$out/$f" ] || missing="$missing $f"
  done
  if command -v gnuplot >/dev/null 2>&1; then
    for f in velocity_profile.svg energy.svg; do [ -s "$out/$f" ] || missing="$missing $f"; done
  fi
  if [ -n "$missing" ]; then fail "${dim}D outputs" "missing$missing"; else pass "${dim}D every output written"; fi
  # The plot script names columns the files have, and gnuplot runs it without a warning.
  if command -v gnuplot >/dev/null 2>&1; then
    names=$(grep -oE "column\('[A-Za-z_0-9]+'\)|using '[A-Za-z_0-9]+'|:'[A-Za-z_0-9]+'" "$out/plots.gp" |
            sed -E "s/.*'([A-Za-z_0-9]+)'.*/\1/" | sort -u)
    header=",$(head -n 1 "$out/profile.csv"),$(head -n 1 "$out/timeseries.csv"),"
    unknown=""
    for n in $names; do case "$header" in *",$n,"*) ;; *) unknown="$unknown $n";; esac; done
    mkdir -p "$WORK/plots$dim" && cp "$out/plots.gp" "$out/profile.csv" "$out/timeseries.csv" "$WORK/plots$dim/"
    warn=$(cd "$WORK/plots$dim" && gnuplot plots.gp 2>&1 >/dev/null | grep -v "^$")
    if [ -z "$unknown" ] && [ -n "$names" ] && [ -z "$warn" ]; then pass "${dim}D plots.gp: columns by name ($(echo $names | wc -w)), no gnuplot warning"
    else fail "${dim}D plots.gp" "unknown columns:$unknown; gnuplot: $warn"; fi
  fi
  if python3 - "$out" "$dim" <<'PY'
import csv, json, os, sys, re
out, dim = sys.argv[1], int(sys.argv[2])
s = json.load(open(os.path.join(out, "summary.json")))
for k in ["inputs", "Ra", "Rp", "predicted_class", "steady", "flow_state", "v_xb", "v_xs", "ratio",
          "flow_height", "flow_rate", "run_time", "particle_steps_per_second", "n_flow", "order_parameter"]:
    assert k in s, k
assert s["dim"] == dim
assert s["predicted_class"] in ("slip", "transition", "non-slip")
assert s["flow_state"] in ("steady", "accelerating", "unsteady", "arrested")
assert (s["v_xb"] is None) == (not s["steady"])
ts = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
assert abs(float(ts[-1]["time_s"]) - s["simulated_time"]) < 1e-9, "time series ends at the summary's time"
assert ts[0]["phase"] == "settling"
prof = list(csv.DictReader(open(os.path.join(out, "profile.csv"))))
assert len(prof) > 10 and ("psi6" if dim == 2 else "q6") in prof[0]
assert max(float(r["phi"]) for r in prof) > 0.1
files = re.findall(r'file="([^"]+)"', open(os.path.join(out, "chute.pvd")).read())
assert len(files) >= 2 and all(os.path.exists(os.path.join(out, f)) for f in files)
assert not [f for f in os.listdir(out) if ".tmp" in f], "temporary files left"
# The instantaneous v_xb, v_xs and ratio of every sample after the tilt (nan before).
for r in ts:
    b, v, q = float(r["v_xb"]), float(r["v_xs"]), float(r["ratio"])
    if r["phase"] == "settling":
        assert b != b and v != v and q != q, r
    elif r["phase"] in ("flowing", "measuring"):
        assert v == v and b == b and abs(q - (b / v if v else 0.0)) <= 1e-9 * max(1.0, abs(q)), r
assert [e["after_tilt_s"] for e in s["ratio_after_tilt"]] == [1, 2, 3, 4, 6]
assert all(e["ratio"] is None for e in s["ratio_after_tilt"]), "the run ends 0.15 s after the tilt"
m = s["restitution_measured"]
# e at 0.01 and 0.1 m/s; at 1 m/s the paper's dt resolves a collision in 4.5 steps: 0.61 flow-flow (docs/engine.md).
assert m["speeds_m_s"] == [0.01, 0.1, 1.0], m
assert all(abs(e[k] - 0.5) < 0.05 for e in (m["flow_flow"], m["flow_base"]) for k in (0, 1)), m
assert all(abs(e[2] - 0.5) < 0.15 for e in (m["flow_flow"], m["flow_base"])), m
assert s["inputs"]["damping"] == "restitution" and s["inputs"]["base_spin"] == "fixed", s["inputs"]
assert s["format_version"] == 2, s.get("format_version")
PY
  then pass "${dim}D outputs consistent"; else fail "${dim}D outputs consistent" "see above"; fi
done

# The ratio after the tilt from the time series, and the candidate causes of
# docs/paper-discrepancies.md as options: the paper's printed damping (its
# restitution measured and said), the base free to turn.
"$DEM2D" chute --height 3 "${TINY[@]/0.15/1.1}" --damping paper-literal --base-spin free \
  --out "$WORK/candidates" --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q "paper-literal.*restitution measured" "$WORK/err" && python3 - "$WORK/candidates" <<'PY'
import csv, json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
assert s["inputs"]["damping"] == "paper-literal" and s["inputs"]["base_spin"] == "free", s["inputs"]
m = s["restitution_measured"]
assert m["flow_flow"][0] == 0.0 and m["flow_base"][0] == 0.0, m   # overdamped at 0.01 m/s and dt = 1e-5 s
one = s["ratio_after_tilt"][0]
assert one["after_tilt_s"] == 1 and one["ratio"] is not None and s["ratio_after_tilt"][1]["ratio"] is None, one
rows = [r for r in csv.DictReader(open(os.path.join(out, "timeseries.csv"))) if abs(float(r["time_s"]) - one["time_s"]) < 1e-9]
assert len(rows) == 1 and abs(float(rows[0]["ratio"]) - one["ratio"]) < 1e-9, (rows, one)
assert abs(one["time_s"] - s["tilt_time"] - 1.0) <= s["sampled_every"], one
PY
then pass "--damping paper-literal --base-spin free: recorded, restitution measured; ratio_after_tilt from the time series"
else fail "--damping paper-literal --base-spin free" "rc $rc"; fi

# --protocol paper: the base free to turn, unless an option says otherwise;
# an unknown protocol names those there are.
"$DEM2D" chute --height 3 "${TINY[@]}" --protocol paper --print-config >"$WORK/proto" 2>"$WORK/err"
"$DEM2D" chute --height 3 "${TINY[@]}" --protocol paper --base-spin fixed --print-config >"$WORK/proto_fixed" 2>>"$WORK/err"
"$DEM2D" chute --height 3 "${TINY[@]}" --print-config >"$WORK/proto_none" 2>>"$WORK/err"
if grep -qx "base-spin = free" "$WORK/proto" && grep -qx "base-spin = fixed" "$WORK/proto_fixed" &&
   grep -qx "base-spin = fixed" "$WORK/proto_none" &&
   [ "$(grep -v '^base-spin' "$WORK/proto")" = "$(grep -v '^base-spin' "$WORK/proto_none")" ]; then
  pass "--protocol paper: the base free to turn, nothing else changed; an option given wins"
else fail "--protocol paper" "$(grep base-spin "$WORK/proto" "$WORK/proto_fixed" "$WORK/proto_none" | tr '\n' ' ')"; fi
"$DEM2D" chute --height 3 "${TINY[@]}" --protocol nope --out "$WORK/proto_bad" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "expected one of default, paper" "$WORK/err" && [ ! -e "$WORK/proto_bad" ]; then
  pass "--protocol nope: refused, the protocols named, nothing written"
else fail "--protocol nope refused" "rc $rc; $(cat "$WORK/err")"; fi

# --print-config gives a file that --config reads back to the same configuration.
"$DEM2D" chute --height 3 "${TINY[@]}" --theta 27 --mu-base 0.3 --print-config >"$WORK/cfg" 2>"$WORK/err"
"$DEM2D" chute --config "$WORK/cfg" --print-config >"$WORK/cfg2" 2>>"$WORK/err"
if cmp -s "$WORK/cfg" "$WORK/cfg2" && grep -q "theta = 27" "$WORK/cfg" && grep -q "^skin = 0.3$" "$WORK/cfg"; then
  pass "print-config round trip (the skin among the settings)"
else fail "print-config round trip" "configurations differ"; fi

# A base from a LAMMPS dump (tests/data/bases): read with its reading
# options, which --print-config keeps; a 2D run over a LAMMPS 2D data file.
FIX="$(cd "$(dirname "${BASH_SOURCE[0]}")/../data/bases" && pwd)"
"$DEM3D" chute --base "$FIX/poured_with_flow_z.dump" --types 1 --vertical z --phi 1 --print-config >"$WORK/cfg3" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q "^types = 1$" "$WORK/cfg3" && grep -q "^vertical = z$" "$WORK/cfg3"; then pass "chute --base a LAMMPS dump with --types: print-config keeps them"
else fail "chute --base a LAMMPS dump with --types" "rc $rc; $(head -c 400 "$WORK/err")"; fi
"$DEM2D" chute --base "$FIX/line2d.data" --phi 1 --height 3 "${TINY[@]}" --out "$WORK/lmp2d" --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q "R_a = 0.7," "$WORK/out" && grep -q "read as lammps-data" "$WORK/err" &&
   [ -s "$WORK/lmp2d/summary.json" ]; then pass "dem2d chute over a LAMMPS 2D data file"
else fail "dem2d chute over a LAMMPS 2D data file" "rc $rc; $(head -c 400 "$WORK/err") $(head -c 300 "$WORK/out")"; fi

# What needs no base is said before a base is poured: --out missing, --print-config.
timeout 10 "$DEM3D" chute --set 4 --hb 1.4 >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "--out DIR is required" "$WORK/err"; then pass "chute --set 4 without --out: said at once, nothing poured"
else fail "chute --set 4 without --out" "rc $rc"; fi
timeout 10 "$DEM3D" chute --set 4 --hb 1.4 --pour-mu 0 --print-config >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q "^hb = 1.4$" "$WORK/out" && grep -q "^pour-mu = 0$" "$WORK/out"; then pass "chute --print-config of a generated base: at once, the pour's options in it"
else fail "chute --print-config of a generated base" "rc $rc"; fi

# Sizes checked before anything is allocated or run.
for bad in "--height 1e9|--max-particles" "--dt 1e-12|--max-steps" "--base-type hex --length 1e9|check the values"; do
  IFS='|' read -r args word <<<"$bad"
  # shellcheck disable=SC2086
  "$DEM3D" chute $args --out "$WORK/huge" >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$word" "$WORK/err" && [ ! -e "$WORK/huge/summary.json" ]; then pass "chute $args: refused at once"
  else fail "chute $args" "rc $rc; $(head -c 300 "$WORK/err")"; fi
done

# SIGTERM and SIGINT: the run writes its checkpoint, says how to go on, exits 128 + signal;
# the restart from it ends bitwise as the unbroken run (the same profile).
SIG=(--height 3 --settle-time 0.1 --settle-tolerance 1e-3 --time 3 --snapshot-interval 0 --checkpoint-interval 100)
"$DEM2D" chute "${SIG[@]}" --quiet --no-plots --out "$WORK/sig_whole" >/dev/null 2>&1
for sig in TERM INT; do
  "$DEM2D" chute "${SIG[@]}" --quiet --no-plots --out "$WORK/sig$sig" >/dev/null 2>"$WORK/err_sig" &
  pid=$!
  for _ in $(seq 1 50); do [ -e "$WORK/sig$sig/.lock" ] && break; sleep 0.1; done
  sleep 0.5
  kill -s "$sig" $pid
  wait $pid
  rc=$?
  want=143; [ "$sig" = INT ] && want=130
  if [ $rc -eq $want ] && grep -q -- "--restart" "$WORK/err_sig" && [ -s "$WORK/sig$sig/checkpoint.bin" ] &&
     "$DEM2D" chute --restart "$WORK/sig$sig" --quiet --no-plots >/dev/null 2>&1 && [ -s "$WORK/sig$sig/summary.json" ] &&
     cmp -s "$WORK/sig_whole/profile.csv" "$WORK/sig$sig/profile.csv"; then
    pass "SIG$sig: checkpoint written, exit $want, the restart finishes the run as the unbroken run"
  else fail "SIG$sig" "rc $rc (want $want); $(head -c 300 "$WORK/err_sig")"; fi
done

# One run per output folder: a second run into it while the first runs is refused.
"$DEM2D" chute --height 3 --settle-time 0.1 --settle-tolerance 1e-3 --time 1.5 --snapshot-interval 0 --quiet \
  --out "$WORK/locked" >/dev/null 2>&1 &
first=$!
for _ in $(seq 1 50); do [ -e "$WORK/locked/.lock" ] && break; sleep 0.1; done
"$DEM2D" chute --height 3 "${TINY[@]}" --out "$WORK/locked" >"$WORK/out" 2>"$WORK/err"
rc=$?
wait $first
if [ $rc -eq 2 ] && grep -q "in use by another run" "$WORK/err" && [ ! -e "$WORK/locked/.lock" ]; then
  pass "a second run into a busy folder is refused; the lock goes with the first"
else fail "a second run into a busy folder" "rc $rc; $(head -c 300 "$WORK/err")"; fi

# Restart from the final checkpoint of the 2D run into another directory.
"$DEM2D" chute --restart "$WORK/run2" --out "$WORK/re2" --quiet >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 -c "
import json,sys
a=json.load(open('$WORK/run2/summary.json')); b=json.load(open('$WORK/re2/summary.json'))
sys.exit(0 if a['simulated_time']==b['simulated_time'] and a['last_state']==b['last_state'] else 1)" &&
   [ -s "$WORK/re2/chute.pvd" ]; then
  pass "restart from a checkpoint"
else fail "restart from a checkpoint" "exit $rc or different results"; fi

# A restart continues with the saved settings: others given with it are
# refused, not ignored, and nothing is written.
"$DEM2D" chute --restart "$WORK/run2" --theta 40 --out "$WORK/re3" --quiet >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "--theta cannot be given with --restart" "$WORK/err" && [ ! -e "$WORK/re3" ]; then
  pass "restart refuses a setting it would ignore"
else fail "restart refuses a setting it would ignore" "exit $rc; $(cat "$WORK/err")"; fi

# Damaged checkpoints are refused (exit 2, a clear message).
mkdir -p "$WORK/bad"
head -c 200 "$WORK/run2/checkpoint.bin" >"$WORK/bad/checkpoint.bin"
"$DEM2D" chute --restart "$WORK/bad" --quiet >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "truncated" "$WORK/err"; then pass "truncated checkpoint refused"
else fail "truncated checkpoint refused" "exit $rc"; fi
cp "$WORK/run2/checkpoint.bin" "$WORK/bad/checkpoint.bin"
printf '\x55' | dd of="$WORK/bad/checkpoint.bin" bs=1 seek=100 conv=notrunc 2>/dev/null
"$DEM2D" chute --restart "$WORK/bad" --quiet >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "checksum" "$WORK/err"; then pass "corrupt checkpoint refused"
else fail "corrupt checkpoint refused" "exit $rc"; fi
echo "garbage" >"$WORK/bad/checkpoint.bin"
"$DEM3D" chute --restart "$WORK/bad" --quiet >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "not a checkpoint" "$WORK/err"; then pass "non-checkpoint refused"
else fail "non-checkpoint refused" "exit $rc"; fi

# A checkpoint of an older format (tests/data/checkpoints/README.md): format
# 5, saved inside the measurement window the run is accepted in, before the
# window's v_xb_layer series was saved. The restart finishes the run; the
# error of v_xb_layer, whose series is incomplete, is null, not a number
# from the part after the restart.
old_dir="$(cd "$(dirname "$0")/../data/checkpoints" && pwd)"
mkdir -p "$WORK/v5"
cp "$old_dir/v5_2d_measuring/checkpoint.bin" "$WORK/v5/"
"$DEM2D" chute --restart "$WORK/v5" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 -c "
import json,sys
j=json.load(open('$WORK/v5/summary.json'))
ok = j['flow_state'] == 'steady' and j['v_xb_error'] > 0 and j['v_xb_layer'] > 0 and \
     j['v_xb_layer_error'] is None and j['ratio_layer_error'] is None and j['inputs']['skin_dp'] == 0
sys.exit(0 if ok else 1)"; then
  pass "a format-5 checkpoint restarts with its skin rule; v_xb_layer_error null"
else fail "a format-5 checkpoint restarts" "exit $rc or $(head -c 300 "$WORK/v5/summary.json" 2>/dev/null)"; fi
# Format 7: the configuration without the base's spin and the damping
# form, time-series rows without their instantaneous velocities.
mkdir -p "$WORK/v7"
cp "$old_dir/v7_2d_measuring/checkpoint.bin" "$WORK/v7/"
"$DEM2D" chute --restart "$WORK/v7" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$WORK/v7" <<'PY'
import csv, json, os, sys
j = json.load(open(os.path.join(sys.argv[1], "summary.json")))
assert j["flow_state"] == "steady" and abs(j["ratio"] - 0.10945) < 5e-5, j["ratio"]
assert j["inputs"]["damping"] == "restitution" and j["inputs"]["base_spin"] == "fixed", j["inputs"]
rows = [r for r in csv.DictReader(open(os.path.join(sys.argv[1], "timeseries.csv"))) if r["phase"] != "settling"]
saved = [r for r in rows if float(r["time_s"]) <= 3.0118]
assert saved and all(r["v_xb"] == "nan" for r in saved), saved[-1]
assert all(r["v_xb"] != "nan" for r in rows if float(r["time_s"]) > 3.0118)
PY
then pass "a format-7 checkpoint restarts: the unbroken run's ratio, the defaults of the new settings"
else fail "a format-7 checkpoint restarts" "exit $rc"; fi
# Format 8: the configuration as the struct's bytes (format 9 writes it as
# key = value text).
mkdir -p "$WORK/v8"
cp "$old_dir/v8_2d_measuring/checkpoint.bin" "$WORK/v8/"
"$DEM2D" chute --restart "$WORK/v8" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$WORK/v8" <<'PY'
import json, os, sys
j = json.load(open(os.path.join(sys.argv[1], "summary.json")))
assert j["flow_state"] == "steady" and abs(j["ratio"] - 0.10945) < 5e-5, j["ratio"]
assert j["inputs"]["dt"] == 1e-5 and j["inputs"]["base_spin"] == "fixed" and j["inputs"]["law"] == "hertz", j["inputs"]
PY
then pass "a format-8 checkpoint restarts: the unbroken run's ratio"
else fail "a format-8 checkpoint restarts" "exit $rc"; fi
# Versions outside 5-9 are refused, with the range read (the version is the
# uint32 after the 8-byte magic).
for v in 4 10; do
  cp "$old_dir/v5_2d_measuring/checkpoint.bin" "$WORK/bad/checkpoint.bin"
  printf "$(printf '\\x%02x' "$v")" | dd of="$WORK/bad/checkpoint.bin" bs=1 seek=8 conv=notrunc 2>/dev/null
  "$DEM2D" chute --restart "$WORK/bad" --quiet >"$WORK/out" 2>"$WORK/err"
  rc=$?
  if [ $rc -eq 2 ] && grep -q "checkpoint format version $v, this program reads versions 5 to 9" "$WORK/err"; then
    pass "a checkpoint of format $v refused"
  else fail "a checkpoint of format $v refused" "exit $rc"; fi
done

# Bad input: exit 2, the option named, nothing written.
bad() {  # bad NAME PATTERN EXE ARGS...
  local name=$1 pattern=$2 exe=$3
  shift 3
  local out=$WORK/never
  rm -rf "$out"
  "$exe" chute "${TINY[@]}" "$@" --out "$out" >"$WORK/out" 2>"$WORK/err"
  local rc=$?
  if [ $rc -ne 2 ]; then fail "$name" "exit $rc, expected 2"
  elif ! grep -q -- "$pattern" "$WORK/err"; then fail "$name" "message lacks '$pattern'"
  elif [ -e "$out" ]; then fail "$name" "output directory written"
  else pass "$name"; fi
}
bad "theta 0 refused" "--theta" "$DEM2D" --height 3 --theta 0
bad "theta 90 refused" "--theta" "$DEM3D" --height 3 --theta 90
bad "theta -5 refused" "--theta" "$DEM2D" --height 3 --theta -5
bad "Phi 0 refused" "--phi" "$DEM3D" --height 3 --phi 0
bad "Phi < 0 refused" "--phi" "$DEM2D" --height 3 --phi -1
bad "base wider than the box" "wider than the box" "$DEM2D" --height 3 --length 10
bad "base wider than the box (3D)" "wider than the box" "$DEM3D" --height 3 --width 5
bad "flow height holding no particle" "cannot hold one flow particle" "$DEM2D" --height 0.01
bad "unknown option" "unrecognised\|unknown" "$DEM2D" --height 3 --no-such-option 1
bad "a 3D preset in 2D" "3D set" "$DEM2D" --set 4
bad "unknown preset" "no such" "$DEM3D" --set 12
bad "--base and --base-type" "not both" "$DEM2D" --base "$WORK/none.csv" --base-type line

# Presets of Table I: the set's values, overridden by the options given.
"$DEM3D" chute --set 4 --hb 1.4 --print-config >"$WORK/set4" 2>"$WORK/err"
if grep -q "base-type = poured" "$WORK/set4" && grep -q "hb = 1.4" "$WORK/set4" \
   && grep -q "theta = 30" "$WORK/set4" && grep -q "phi = 1" "$WORK/set4"; then pass "--set 4 --hb 1.4"
else fail "--set 4 --hb 1.4" "$(tr '\n' ' ' <"$WORK/set4")"; fi
"$DEM2D" chute --set 11 --phi 2 --eps 0.8 --print-config >"$WORK/set11" 2>"$WORK/err"
if grep -q "base-type = line" "$WORK/set11" && grep -q "phi = 2" "$WORK/set11" \
   && grep -q "eps = 0.8" "$WORK/set11" && grep -q "theta = 25" "$WORK/set11"; then pass "--set 11 --phi 2 --eps 0.8"
else fail "--set 11 --phi 2 --eps 0.8" "$(tr '\n' ' ' <"$WORK/set11")"; fi

# A generated base runs: a short 2D chute over a line of discs.
rm -rf "$WORK/gen"
"$DEM2D" chute --base-type line --eps 0.4 --height 3 "${TINY[@]}" --out "$WORK/gen" >"$WORK/out" 2>"$WORK/err"
if [ -s "$WORK/gen/summary.json" ] && grep -q "line" "$WORK/out"; then pass "chute --base-type line"
else fail "chute --base-type line" "no summary"; fi

# The base a run is on is written into its folder (base.csv), and a poured
# base there is the very base `base` pours of the same recipe, the run's
# --threads 2 notwithstanding (that the pour runs on one thread whatever the
# caller set is BaseGenerators.PouredBaseIsPouredOnOneThreadWhateverTheCallerSet:
# a base this small would get one thread anyway).
rm -rf "$WORK/pour"
"$DEM3D" base --type poured --hb 1.4 --box-x 0.03 --box-z 0.02 --base-seed 3 --out "$WORK/poured.csv" \
  >"$WORK/out" 2>"$WORK/err"
"$DEM3D" chute --base-type poured --hb 1.4 --length 6 --width 4 --base-seed 3 --threads 2 --height 3 \
  "${TINY[@]}" --no-plots --out "$WORK/pour" >"$WORK/out" 2>>"$WORK/err"
if python3 - "$WORK/poured.csv" "$WORK/pour/base.csv" <<'PY'
import sys
def rows(path):
    lines = [l for l in open(path) if not l.startswith("#")]
    assert len(lines) > 10, (path, len(lines))
    return lines
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert a == b, (len(a), len(b), next((x, y) for x, y in zip(a, b) if x != y))
PY
then pass "chute writes its poured base (base.csv), the one 'base' pours"
else fail "chute writes its poured base (base.csv), the one 'base' pours" "base.csv missing or another base"; fi
# Its summary describes that base as `base --json` does: d, H_b/d, the
# layers' eta and open fraction (each a fraction).
"$DEM3D" base --type poured --hb 1.4 --box-x 0.03 --box-z 0.02 --base-seed 3 --json >"$WORK/poured.json" 2>>"$WORK/err"
if python3 - "$WORK/poured.json" "$WORK/pour/summary.json" <<'PY'
import json, sys
b, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))["base"]
assert abs(s["d"] - b["d"]) < 1e-15, (s, b["d"])
assert abs(s["Hb_over_d"] - b["Hb_over_d"]) < 1e-12 and s["Hb_over_d"] > 0.5, (s, b["Hb_over_d"])
assert len(s["eta"]) == len(b["eta"]) >= 1 and all(abs(x - y) < 1e-12 for x, y in zip(s["eta"], b["eta"])), (s, b["eta"])
assert s["open_fraction"] == b["open_fraction"] and len(s["open_fraction"]) == len(s["eta"]), (s, b)
assert all(0 <= f <= 1 for f in s["open_fraction"]), s
tops = [l["open_fraction"] for l in b["roughness"]["layers"] if l["kind"] == "particles"]
assert b["open_fraction"] == tops, (b["open_fraction"], tops)
PY
then pass "chute's summary gives its base's d, H_b/d, layer eta and open fraction as 'base --json' does"
else fail "chute's summary gives its base's d, H_b/d, layer eta and open fraction as 'base --json' does" "summary.json's base differs or is missing"; fi

# A staggered base (section IV.D) is evaluated with its own critical model in
# the summary, before and after a restart, as the base report gives it.
rm -rf "$WORK/stag" "$WORK/stag2"
"$DEM2D" base --type staggered --delta 1.2 --json >"$WORK/stag.json" 2>"$WORK/err"
"$DEM2D" chute --base-type staggered --delta 1.2 --height 3 "${TINY[@]}" --no-plots --out "$WORK/stag" \
  >"$WORK/out" 2>"$WORK/err"
"$DEM2D" chute --restart "$WORK/stag" --out "$WORK/stag2" --quiet --no-plots >"$WORK/out" 2>>"$WORK/err"
if python3 - "$WORK/stag.json" "$WORK/stag/summary.json" "$WORK/stag2/summary.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
ra, how = report["Ra"], report["roughness"]
for f in sys.argv[2:]:
    j = json.load(open(f))
    got = j["Ra"]
    assert j["critical"]["model"] == "staggered", j["critical"]
    assert abs(got - ra) < 1e-12, (f, got, ra)
    # The summary says how R_a was read, as the base report does.
    assert (j["Ra_convention"], j["Ra_substrate"]) == (how["convention"], how["substrate"]) == ("geometric", "flat"), j
PY
then pass "chute and its restart: a staggered base's own R_a, its convention and substrate"
else fail "chute and its restart: a staggered base's own R_a" "R_a differs from the base report"; fi

# A base whose voids trap flow particles is warned about by the run and
# again by its restart.
rm -rf "$WORK/trap" "$WORK/trap2"
"$DEM2D" chute --base-type line --eps 1 --height 3 "${TINY[@]}" --no-plots --out "$WORK/trap" \
  >"$WORK/out" 2>"$WORK/err"
"$DEM2D" chute --restart "$WORK/trap" --out "$WORK/trap2" --quiet --no-plots >"$WORK/out" 2>"$WORK/err2"
rc=$?
if [ $rc -eq 0 ] && grep -q "trapped" "$WORK/err" && grep -q "trapped" "$WORK/err2"; then
  pass "chute and its restart: the trapping warning"
else fail "chute and its restart: the trapping warning" "exit $rc; $(grep -c trapped "$WORK/err2") warnings on restart"; fi

# A blow-up (dt far too large) ends the run with an error and no summary;
# with --retry-dt the run starts again at dt/2 until it runs, and says so.
rm -rf "$WORK/blow" "$WORK/retry"
"$DEM2D" chute --height 3 "${TINY[@]}" --no-plots --dt 4e-5 --out "$WORK/blow" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 1 ] && grep -q "blow-up at step" "$WORK/err" && [ ! -e "$WORK/blow/summary.json" ]; then
  pass "a blow-up: exit 1, the step named, no summary"
else fail "a blow-up: exit 1, the step named, no summary" "exit $rc"; fi
# A new run in the directory of an earlier one removes the earlier outputs
# first: a failed run must not leave the old summary beside its own files.
rm -rf "$WORK/stale"
"$DEM2D" chute --height 3 "${TINY[@]}" --no-plots --out "$WORK/stale" >"$WORK/out" 2>"$WORK/err"
"$DEM2D" chute --height 3 "${TINY[@]}" --no-plots --dt 4e-5 --out "$WORK/stale" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 1 ] && [ ! -e "$WORK/stale/summary.json" ] && [ ! -e "$WORK/stale/profile.csv" ] \
   && [ ! -e "$WORK/stale/checkpoint.bin" ]; then
  pass "a new run in an old run's directory: the old outputs are gone"
else fail "a new run in an old run's directory: the old outputs are gone" "exit $rc; $(ls "$WORK/stale")"; fi
# A late snapshot, as a longer abandoned attempt would leave, must not survive.
mkdir -p "$WORK/retry/snapshots" && touch "$WORK/retry/snapshots/chute_009999.vtp"
"$DEM2D" chute --height 3 "${TINY[@]}" --no-plots --dt 4e-5 --retry-dt 3 --out "$WORK/retry" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$WORK/retry/summary.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
dt = j["inputs"]["dt"]
assert dt < 4e-5 and any(abs(dt - 4e-5 / 2**k) < 1e-12 for k in (1, 2, 3)), dt
notes = [w for w in j["warnings"] if "blew up" in w and "--retry-dt" in w]
assert len(notes) == round(__import__("math").log2(4e-5 / dt)), (dt, notes)
PY
then pass "--retry-dt: reruns at dt/2 after a blow-up, the summary says why"
else fail "--retry-dt: reruns at dt/2 after a blow-up" "exit $rc"; fi
# The abandoned attempts' snapshots are gone: the series on disk is the .pvd's.
if [ ! -e "$WORK/retry/snapshots/chute_009999.vtp" ] \
   && [ "$(ls "$WORK/retry/snapshots" | wc -l)" -eq "$(grep -c "<DataSet" "$WORK/retry/chute.pvd")" ]
then pass "--retry-dt: only the final attempt's snapshots remain"
else fail "--retry-dt: only the final attempt's snapshots remain" "$(ls "$WORK/retry/snapshots" | wc -l) files"; fi

rm -rf "$WORK/never"
"$DEM2D" chute --base "$WORK/none.csv" --out "$WORK/never" --quiet >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 1 ] && grep -q "cannot open" "$WORK/err" && [ ! -e "$WORK/never" ]; then
  pass "missing base file: I/O error (exit 1), nothing written"
else fail "missing base file" "exit $rc"; fi

# A run killed (SIGKILL) part-way and restarted ends as an unbroken run does:
# the same profile, bit for bit (same thread count).
KILL=(--height 6 --settle-time 0.3 --settle-tolerance 1e-3 --time 1.0 --steady-window 4
      --measure-window 4 --sample-interval 0.5 --snapshot-interval 0 --checkpoint-interval 0.05
      --no-plots --quiet)
rm -rf "$WORK/whole" "$WORK/killed"
"$DEM2D" chute "${KILL[@]}" --out "$WORK/whole" >/dev/null 2>&1
"$DEM2D" chute "${KILL[@]}" --out "$WORK/killed" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do
  [ -s "$WORK/killed/checkpoint.bin" ] && break
  sleep 0.05
done
sleep 0.3
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
was_killed=0
[ -e "$WORK/killed/summary.json" ] || was_killed=1
"$DEM2D" chute --restart "$WORK/killed" --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && [ $was_killed -eq 1 ] && cmp -s "$WORK/whole/profile.csv" "$WORK/killed/profile.csv" \
   && [ -s "$WORK/killed/summary.json" ]; then pass "a killed run restarts to the unbroken run's profile"
else fail "a killed run restarts to the unbroken run's profile" "exit $rc, killed before the end: $was_killed"; fi

# --- sweep: cases in parallel, results.csv, resume ---------------------------------

SWEEP=(--set 11 --vary phi=1 --vary eps=0.2,0.6 --height 3 --settle-time 0.1 --settle-tolerance 1e-3
       --time 0.15 --steady-window 2 --measure-window 1 --sample-interval 0.5 --snapshot-interval 0
       --checkpoint-interval 0.05 --no-plots --jobs 2 --out "$WORK/sweep")
rm -rf "$WORK/sweep"
"$DEM2D" sweep "${SWEEP[@]}" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && [ "$(wc -l <"$WORK/sweep/results.csv")" -eq 3 ] \
   && grep -q "^phi-1_eps-0.2_seed1,1,0.2,1," "$WORK/sweep/results.csv" \
   && [ -s "$WORK/sweep/cases/phi-1_eps-0.6_seed1/summary.json" ]; then pass "sweep: two cases, results.csv"
else fail "sweep: two cases, results.csv" "exit $rc"; fi
"$DEM2D" sweep "${SWEEP[@]}" >"$WORK/out" 2>"$WORK/err"
if grep -q "2 done before, 0 to run" "$WORK/out"; then pass "sweep: a rerun finds both cases done"
else fail "sweep: a rerun finds both cases done" "$(head -1 "$WORK/out")"; fi
rm "$WORK/sweep/cases/phi-1_eps-0.6_seed1/summary.json"
"$DEM2D" sweep "${SWEEP[@]}" >"$WORK/out" 2>"$WORK/err"
# (the resumed case keeps the sweep's --no-plots: no plot of its own)
if grep -q "1 done before, 1 to run" "$WORK/out" && [ -s "$WORK/sweep/cases/phi-1_eps-0.6_seed1/summary.json" ] \
   && [ ! -e "$WORK/sweep/cases/phi-1_eps-0.6_seed1/velocity_profile.svg" ] \
   && [ "$(wc -l <"$WORK/sweep/results.csv")" -eq 3 ]; then pass "sweep: resumes the unfinished case from its checkpoint"
else fail "sweep: resumes the unfinished case" "$(head -1 "$WORK/out")"; fi
cp "$WORK/sweep/results.csv" "$WORK/results_before.csv"
rm "$WORK/sweep/results.csv"
"$DEM2D" sweep "${SWEEP[@]}" --collect >"$WORK/out" 2>"$WORK/err"
if cmp -s "$WORK/sweep/results.csv" "$WORK/results_before.csv" && grep -q "0 to run" "$WORK/out"; then
  pass "sweep --collect: the same results.csv, nothing run"
else fail "sweep --collect" "$(head -1 "$WORK/out")"; fi
# --quiet passed through: each case gets it once (it was given twice: every case failed).
"$DEM2D" sweep --set 11 --vary phi=1 --vary eps=0.2 --height 3 --settle-time 0.1 --settle-tolerance 1e-3 --time 0.1 \
  --steady-window 2 --measure-window 1 --sample-interval 0.5 --snapshot-interval 0 --no-plots --quiet \
  --out "$WORK/sweep_quiet" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && [ -s "$WORK/sweep_quiet/cases/phi-1_eps-0.2_seed1/summary.json" ]; then pass "sweep --quiet: the cases run"
else fail "sweep --quiet" "rc $rc; $(tail -n 1 "$WORK/sweep_quiet/cases/phi-1_eps-0.2_seed1/log.txt" 2>/dev/null)"; fi
# --collect as docs/chute.md writes it: the set, the values and --out alone, not the options passed through.
rm "$WORK/sweep/results.csv"
"$DEM2D" sweep --set 11 --vary phi=1 --vary eps=0.2,0.6 --out "$WORK/sweep" --collect >"$WORK/out" 2>"$WORK/err"
if cmp -s "$WORK/sweep/results.csv" "$WORK/results_before.csv"; then
  pass "sweep --collect without the options passed through: the same results.csv"
else fail "sweep --collect without the options passed through" "$(head -1 "$WORK/err")"; fi
"$DEM2D" sweep "${SWEEP[@]}" --theta 27 >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "another sweep" "$WORK/err"; then pass "sweep: another sweep in the same directory is refused"
else fail "sweep: another sweep in the same directory" "exit $rc"; fi
"$DEM2D" sweep --set 4 --out "$WORK/sweep4" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "3D set" "$WORK/err" && [ ! -e "$WORK/sweep4" ]; then pass "sweep: a 3D set in 2D, nothing written"
else fail "sweep: a 3D set in 2D" "exit $rc"; fi
"$DEM2D" sweep --set 11 --seed 3 --out "$WORK/sweep5" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "set by the sweep" "$WORK/err"; then pass "sweep: --seed is the sweep's (use --seeds)"
else fail "sweep: --seed is the sweep's" "exit $rc"; fi
"$DEM2D" sweep --set 11 --seeds 1,-1 --list >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "'-1' is not a seed" "$WORK/err"; then pass "sweep: --seeds -1 refused, not wrapped"
else fail "sweep: --seeds -1 refused, not wrapped" "exit $rc: $(head -c 200 "$WORK/err")"; fi
"$DEM3D" sweep --set 7 --list >"$WORK/out" 2>"$WORK/err"
if grep -q "^8 cases" "$WORK/out" && grep -q "two-layer" "$WORK/out"; then pass "sweep --list: Set 7 has its 8 cases"
else fail "sweep --list: Set 7" "$(tail -1 "$WORK/out")"; fi

# An accelerating flow (2D, 34 deg, 10 d_p): the rheology of the run's final
# window; the base still carries the weight (normal balance within 2 %), and
# the stream-wise balance misses by the flow's measured acceleration.
"$DEM2D" chute --base-type line --eps 0.4 --phi 1 --height 10 --theta 34 --time 4 --quiet --no-plots \
  --snapshot-interval 0 --checkpoint-interval 0 --out "$WORK/accel" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$WORK/accel/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
r = s["rheology"]
assert s["flow_state"] == "accelerating", s["flow_state"]
assert r["averaged_over"] == "final window" and r["stress"] == "kinetic and contact", r
b = r["balance"]
assert b["acceleration"] > 0.1, b
assert abs(b["normal"]) < 0.02, b
assert b["shear"] < -0.03 and abs(b["shear"] - b["shear_expected_from_acceleration"]) < 0.02, b
assert r["mu_bulk"] < r["tan_theta"], (r["mu_bulk"], r["tan_theta"])
PY
then pass "accelerating flow: rheology of the final window, weight carried, shear short by the acceleration"
else fail "accelerating flow's rheology" "rc $rc"; fi

# Contact laws and rolling resistance (--law, --rolling-friction): in the
# summary's inputs, kept by a restart (the checkpoint), refused where they
# do not apply.
"$DEM2D" chute "${TINY[@]}" --law linear --collision-time 1e-4 --rolling-friction 0.05 --out "$WORK/linear" >/dev/null 2>"$WORK/err"
rc=$?
"$DEM2D" chute --restart "$WORK/linear" --out "$WORK/linear_restart" --quiet >/dev/null 2>>"$WORK/err"
rc2=$?
if [ $rc -eq 0 ] && [ $rc2 -eq 0 ] && python3 - "$WORK/linear/summary.json" "$WORK/linear_restart/summary.json" <<'PY'
import json, sys
for f in sys.argv[1:]:
    i = json.load(open(f))["inputs"]
    assert i["law"] == "linear", i["law"]
    assert abs(i["collision_time_s"] - 1e-4) < 1e-9, i["collision_time_s"]
    assert i["stiffness_N_m"] > 0 and abs(i["tangential_stiffness_ratio"] - 2 / 7) < 1e-12, i
    assert i["rolling_friction_flow"] == 0.05 and i["rolling_friction_base"] == 0.05, i
    assert i["simd"] in ("scalar", "sse2", "avx2+fma"), i["simd"]
PY
then pass "--law linear --collision-time --rolling-friction: in the summary, kept by --restart"
else fail "--law linear" "rc $rc / $rc2"; fi
"$DEM2D" chute "${TINY[@]}" --stiffness 1e5 --out "$WORK/no_law" >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "--law linear" "$WORK/err" && [ ! -e "$WORK/no_law/summary.json" ]; then
  pass "--stiffness without --law linear refused"
else fail "--stiffness without --law linear" "rc $rc"; fi
"$DEM2D" chute "${TINY[@]}" --law linear --stiffness 1e5 --collision-time 1e-4 --out "$WORK/both" >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "give one" "$WORK/err"; then pass "--stiffness with --collision-time refused"
else fail "--stiffness with --collision-time" "rc $rc"; fi
"$DEM2D" chute "${TINY[@]}" --law hooke --out "$WORK/bad_law" >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "--law" "$WORK/err"; then pass "an unknown --law refused"
else fail "--law hooke" "rc $rc"; fi
cfg=$("$DEM2D" chute --rolling-friction 0.2 --rolling-friction-base 0.4 --print-config 2>"$WORK/err")
if echo "$cfg" | grep -qx "rolling-friction = 0.2" && echo "$cfg" | grep -qx "rolling-friction-base = 0.4" &&
   echo "$cfg" | grep -qx "law = hertz"; then pass "--print-config carries the law and both rolling frictions"
else fail "--print-config with rolling friction" "$cfg"; fi

# sweep checks what it passes on to chute before writing anything.
"$DEM2D" sweep --set 11 --thetta 22 --out "$WORK/sweep_typo" >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "--thetta" "$WORK/err" && [ ! -e "$WORK/sweep_typo" ]; then
  pass "sweep: an unknown option for chute refused, the folder not created"
else fail "sweep --thetta" "rc $rc"; fi
"$DEM2D" sweep --set 11 --theta abc --emit commands --out "$WORK/sweep_bad_value" >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q -- "theta" "$WORK/err" && [ ! -e "$WORK/sweep_bad_value" ]; then
  pass "sweep --emit: a bad value for chute refused before writing"
else fail "sweep --theta abc" "rc $rc"; fi

# The last message names the outputs written, not those turned off.
BARE=(--settle-time 0.1 --settle-tolerance 1e-3 --time 0.15 --steady-window 2 --measure-window 1
      --sample-interval 0.5 --checkpoint-interval 0.05 --quiet)
"$DEM2D" chute "${BARE[@]}" --snapshot-interval 0 --no-plots --out "$WORK/bare" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q "outputs in .*summary.json" "$WORK/out" && ! grep -q "chute.pvd\|svg" "$WORK/out"; then
  pass "--snapshot-interval 0 --no-plots: the last message names neither chute.pvd nor plots"
else fail "last message without snapshots and plots" "rc $rc; $(tail -n 1 "$WORK/out")"; fi
# The time step: one warning, saying what to do.
n_dt=$(grep -c "time step" "$WORK/err")
if [ "$n_dt" -eq 1 ] && grep -q -- "--dt" "$WORK/err" && grep -q -- "--retry-dt" "$WORK/err"; then
  pass "the paper's dt: one warning naming --dt and --retry-dt"
else fail "time-step warning" "$n_dt warnings: $(grep "time step" "$WORK/err")"; fi

# The advice is of the moving particles: on the flat plane, which has no
# base particles, the flow's own (it had none when the base's were counted).
"$DEM2D" chute "${BARE[@]}" --base-type flat --snapshot-interval 0 --no-plots --out "$WORK/bare_flat" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && [ "$(grep -c "time step" "$WORK/err")" -eq 1 ] && grep -q "smallest moving particle (d = 0.005 m" "$WORK/err"; then
  pass "the flat plane: the time-step advice of the flow particles"
else fail "time-step warning on the flat plane" "rc $rc; $(grep "time step" "$WORK/err")"; fi

echo "chute CLI: $n_pass passed, $n_fail failed"
[ $n_fail -eq 0 ]
