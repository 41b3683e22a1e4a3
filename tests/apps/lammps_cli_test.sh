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
assert "base.csv" in s["files"], s["files"]
base = [l for l in open(os.path.join(d, "base.csv")) if l.strip() and not l.startswith("#")]
assert len(base) - 1 == s["n_base"] > 0, (len(base), s["n_base"])  # a header row, then one row a particle
for f in ("profile.csv", "timeseries.csv", "lammps/in.chute", "lammps/case.data", "lammps/log.lammps"):
    assert os.path.getsize(os.path.join(d, f)) > 0, f
deck = open(os.path.join(d, "lammps/in.chute")).read()
for w in ("hertz/material", "damping tsuji", "tangential mindlin NULL 0.0", "wall/gran", "enforce2d", "reset_timestep",
          "halt 100 v_vmax > 50"):  # a blow-up stops LAMMPS as it stops this engine (0.1 d in a step: blow_up_step)
    assert w in deck, w
# The flow moved down the slope on LAMMPS: the mean velocity grows after the tilt.
rows = [l.split(",") for l in open(os.path.join(d, "timeseries.csv")).read().split("\n")[1:] if l]
assert float(rows[-1][5]) > float(rows[0][5]) + 0.01, (rows[0][5], rows[-1][5])
PY
then pass "chute --engine lammps: LAMMPS runs the deck, its dumps analysed"
else fail "chute --engine lammps" "rc $rc; $(tail -n 5 "$WORK/err")"; fi
# A LAMMPS run's folder written before manifests (its summary has an analysed
# source, and says the engine): chute's own, taken again by chute.
cp -r "$WORK/one" "$WORK/one_old" && rm -f "$WORK/one_old/manifest.json"
"$DEM2D" chute "${CASE[@]}" --engine lammps --dry-run --out "$WORK/one_old" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q '"made_by": "chute"' "$WORK/one_old/manifest.json"; then pass "chute into its own LAMMPS run's folder of before manifests: taken"
else fail "chute into its own LAMMPS run's folder" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
# Another run's base (another box) beside these dumps, which state theirs: refused.
"$DEM2D" base --type line --eps 0.4 --box-x 0.2 --out "$WORK/other_box.csv" >/dev/null 2>&1
"$DEM2D" analyze --dump "$WORK/one/lammps/dumps/dump.*.gz" --base "$WORK/other_box.csv" --out "$WORK/other" --quiet \
  --no-plots >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "box along x" "$WORK/err"; then pass "analyze of LAMMPS dumps with a base of another box: refused"
else fail "analyze with a base of another box" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
# Dumps without ITEM: TIME: their times from the timestep and --dt, which,
# left at its default, is said (a run at another step had its times wrong).
if ! zcat "$WORK"/one/lammps/dumps/dump.*.gz 2>/dev/null | grep -qx "ITEM: TIME"; then
  "$DEM2D" analyze --dump "$WORK/one/lammps/dumps/dump.*.gz" --base "$WORK/one/base.csv" --out "$WORK/an_nodt" --quiet \
    --no-plots >"$WORK/out" 2>"$WORK/err"
  rc1=$?
  w1=$(grep -c "carry no ITEM: TIME" "$WORK/err")
  "$DEM2D" analyze --dump "$WORK/one/lammps/dumps/dump.*.gz" --base "$WORK/one/base.csv" --dt 1e-5 --out "$WORK/an_dt" \
    --quiet --no-plots >"$WORK/out" 2>"$WORK/err"
  rc2=$?
  w2=$(grep -c "carry no ITEM: TIME" "$WORK/err")
  if [ $rc1 -eq 0 ] && [ "$w1" -ge 1 ] && [ $rc2 -eq 0 ] && [ "$w2" -eq 0 ]; then
    pass "analyze of dumps without ITEM: TIME: the assumed --dt said, not when given"
  else fail "analyze of dumps without ITEM: TIME" "rc $rc1/$rc2, warnings $w1/$w2"; fi
fi
# A LAMMPS that stalls is stopped, with what it printed last; a signal to
# chute during the LAMMPS phase stops LAMMPS and exits 128 + signal saying
# what to do; more ranks than cores are said.
printf '#!/bin/sh\necho "LAMMPS (fake) starting"\nsleep 300\n' >"$WORK/stalls.sh"
printf '#!/bin/sh\nt=0\nwhile true; do echo "1 0.5 100 0.1"; sleep 0.2; done\n' >"$WORK/runs.sh"
chmod +x "$WORK/stalls.sh" "$WORK/runs.sh"
SECONDS=0
timeout 120 "$DEM2D" chute "${CASE[@]}" --engine lammps --lammps-command "$WORK/stalls.sh" --lammps-stall 3 \
  --out "$WORK/stalled" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 1 ] && grep -q "no thermo line for" "$WORK/err" && grep -q "LAMMPS (fake) starting" "$WORK/err" &&
   [ $SECONDS -lt 100 ] && ! pgrep -f "$WORK/stalls.sh" >/dev/null; then
  pass "a LAMMPS that prints nothing: stopped as stalled, its last words shown, nothing left running"
else fail "a stalled LAMMPS" "rc $rc after $SECONDS s; $(tail -n 2 "$WORK/err")"; pkill -f "$WORK/stalls.sh"; fi
"$DEM2D" chute "${CASE[@]}" --engine lammps --lammps-command "$WORK/runs.sh" --out "$WORK/signalled" \
  >"$WORK/out" 2>"$WORK/err" &
chute_pid=$!
for _ in $(seq 300); do pgrep -f "$WORK/runs.sh" >/dev/null && break; sleep 0.1; done
sleep 1
kill -TERM "$chute_pid"
wait "$chute_pid"
rc=$?
sleep 0.5
if [ $rc -eq 143 ] && grep -q "during the LAMMPS phase" "$WORK/err" && ! pgrep -f "$WORK/runs.sh" >/dev/null; then
  pass "SIGTERM during the LAMMPS phase: LAMMPS stopped, exit 143 with what to do"
else fail "SIGTERM during the LAMMPS phase" "rc $rc; $(tail -n 2 "$WORK/err")"; pkill -f "$WORK/runs.sh"; fi
"$DEM2D" chute "${CASE[@]}" --engine lammps --ranks 64 --dry-run --out "$WORK/ranks" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && grep -q -- "--ranks 64 on .* cores" "$WORK/err"; then pass "--ranks above the cores: warned"
else fail "--ranks above the cores" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
# The base.csv it keeps is the base of the summary: the same R_a.
if "$DEM2D" roughness --base "$WORK/one/base.csv" --phi 1 --json >"$WORK/one_base.json" 2>>"$WORK/err" &&
  python3 - "$WORK/one_base.json" "$WORK/one/summary.json" <<'PY'
import json, sys
r, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert abs(r["Ra"] - s["Ra"]) < 1e-12 and s["Ra"] > 0.1, (r["Ra"], s["Ra"])
PY
then pass "chute --engine lammps keeps its base (base.csv, the summary's R_a)"
else fail "chute --engine lammps keeps its base" "$(tail -n 3 "$WORK/err")"; fi

# The contact forces LAMMPS dumps are the forces it integrates: on every
# flow particle, the dumped force less the dumped pair and wall contacts is
# its weight m g along (sin theta, -cos theta) (pair granular's single()
# takes the velocities of the step's end, half a step after the force: a few
# per cent per particle at the paper's step); a sign or a missing part
# would leave a friction force (about mu m g) over.
"$DEM2D" chute "${CASE[@]}" --engine lammps --dry-run --out "$WORK/fb" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$WORK/fb/lammps" <<'PY'
import re, sys
d = sys.argv[1]
s = open(d + "/in.chute").read()
assert "compute         pairf all pair/local fx fy fz p1 p2 p3 p10 p11 p12 cutoff radius" in s, s
assert " contacts\n" in s and "dump            walls flow custom" in s, s
s = re.sub(r"run\s+\d+\n", "run             400\n", s, count=1)
s = s.replace(" omegax omegay omegaz radius\n", " omegax omegay omegaz radius fx fy fz\n", 1)
for dump in ("snap flow custom", "contacts all local", "walls flow custom"):
    s = re.sub("dump            %s \\d+" % dump, "dump            %s 200" % dump, s)
open(d + "/in.balance", "w").write(s)
PY
then (cd "$WORK/fb/lammps" && lmp -in in.balance -log log.balance >out.balance 2>&1)
  rc=$?
fi
if [ $rc -eq 0 ] && python3 - "$WORK/fb/lammps" <<'PY'
import collections, glob, gzip, math, re, sys
d = sys.argv[1]
g, gx, gy = map(float, re.search(r"gravity (\S+) vector (\S+) (\S+) 0", open(d + "/in.balance").read()).groups())
def table(path):
    lines = gzip.open(path, "rt").read().split("\n")
    at = next(k for k, l in enumerate(lines) if l.startswith(("ITEM: ATOMS", "ITEM: ENTRIES")))
    return lines[at].split()[2:], [list(map(float, l.split())) for l in lines[at + 1:] if l.strip()]
step = sorted(int(p.split(".")[-2]) for p in glob.glob(d + "/dumps/contacts.*.gz"))[1]
cols, rows = table(d + "/dumps/dump.%d.gz" % step)
c = {n: k for k, n in enumerate(cols)}
got = collections.defaultdict(lambda: [0.0, 0.0])
names, pairs = table(d + "/dumps/contacts.%d.gz" % step)
assert names[:2] == ["c_pairid[1]", "c_pairid[2]"] and len(pairs) > 10, (names, len(pairs))
for r in pairs:
    for a in range(2):
        got[int(r[0])][a] += r[2 + a] + r[5 + a]
        got[int(r[1])][a] -= r[2 + a] + r[5 + a]
for r in table(d + "/dumps/wall.%d.gz" % step)[1]:
    if r[1]:
        for a in range(2): got[int(r[0])][a] += r[2 + a]
rho = 2500.0
for r in rows:
    m = rho * 4.0 / 3.0 * math.pi * r[c["radius"]] ** 3
    rest = [r[c["fx"]] - got[int(r[c["id"]])][0], r[c["fy"]] - got[int(r[c["id"]])][1]]
    w = [m * g * gx, m * g * gy]
    off = math.hypot(rest[0] - w[0], rest[1] - w[1]) / (m * g)
    assert off < 0.2, (r[c["id"]], rest, w, off)
PY
then pass "LAMMPS's dumped contact forces balance what it integrates (each flow particle: its weight left)"
else fail "LAMMPS's contact forces balance" "rc $rc; $(tail -n 3 "$WORK/fb/lammps/out.balance" 2>/dev/null)"; fi
# The first run's contacts: its stress has a contact part, and the basal traction is measured.
if python3 - "$WORK/one" <<'PY'
import json, os, sys
s = json.load(open(os.path.join(sys.argv[1], "summary.json")))
r = s["rheology"]
assert r["stress"] == "kinetic and contact", r
assert r["basal_traction"]["normal"] > 0 and r["mu_bulk"] is not None, r
PY
then pass "chute --engine lammps: the contact stress and the basal traction from LAMMPS's contact dumps"
else fail "chute --engine lammps: contact stress" "$(python3 -c "import json; print(json.load(open('$WORK/one/summary.json'))['rheology'])" 2>&1 | tail -c 400)"; fi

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

# The law as the deck writes it, on LAMMPS itself: one head-on impact with
# the deck's own pair_coeff and wall lines, a time step of a thousandth of
# the contact, gives this engine's restitution (e = 0.5 flow-flow against a
# free sphere, 0.7 flow-base against a frozen one and against the wall).
# LAMMPS's damping tsuji given e itself gives 0.616 for 0.5.
"$DEM2D" chute "${CASE[@]}" --e-flow 0.5 --e-base 0.7 --engine lammps --dry-run --out "$WORK/law" >/dev/null 2>"$WORK/err"
DECK="$WORK/law/lammps/in.chute"
TIMESTEP=1e-8
impact() {  # impact TARGET(free|frozen|wall) SPEED: the rebound speed over the impact speed (deck $DECK)
  {
    echo "units si"; echo "dimension 3"; echo "boundary f f f"; echo "atom_style sphere"
    echo "atom_modify map array"; echo "comm_modify vel yes"; echo "newton off"
    echo "region box block -0.02 0.02 -0.02 0.02 -0.02 0.02"; echo "create_box 2 box"
    echo "create_atoms 1 single 0 0.0050025 0"
    [ "$1" != wall ] && echo "create_atoms $([ "$1" = free ] && echo 1 || echo 2) single 0 0 0"
    echo "set group all diameter 0.005"; echo "set group all density 2500"
    echo "set atom 1 vy -$2"; echo "pair_style granular"
    grep "^pair_coeff" "$DECK"
    echo "neighbor 0.001 bin"; echo "group flow type 1"; echo "group base type 2"
    echo "fix integrate flow nve/sphere"
    [ "$1" = frozen ] && echo "fix frozen base freeze"
    [ "$1" = wall ] && grep "wall/gran" "$DECK" | sed 's/yplane .* NULL/yplane 0.0025 NULL/'
    echo "timestep $TIMESTEP"; echo "run 20000"
    echo "variable e equal vy[1]/$2"; echo 'print "RESTITUTION ${e}"'
  } > "$WORK/in.impact_$1"
  (cd "$WORK" && lmp -in "in.impact_$1" -log none -screen none -echo none >/dev/null 2>&1;
   lmp -in "in.impact_$1" -log none 2>&1 | sed -n 's/^RESTITUTION //p')
}
check_impacts() {  # check_impacts LABEL: e = 0.5 against a free sphere, 0.7 against a frozen one and the wall
  local law_ok=1 law_msg="" target v measured want
  for target in free frozen wall; do
    for v in 0.05 0.5; do
      measured=$(impact "$target" "$v")
      echo "  LAMMPS impact ($1) on $target at $v m/s: $measured"
      if [ "$target" = free ]; then want=0.5; else want=0.7; fi
      # against a free sphere the mover keeps (1 - e)/2 of its speed downwards: e = 1 + 2 vy/v
      python3 -c "import sys; m=float(sys.argv[1]); e = 1+2*m if sys.argv[3]=='free' else m; sys.exit(abs(e-float(sys.argv[2]))>0.002)" \
        "${measured:-nan}" "$want" "$target" || { law_ok=0; law_msg+=" $target v=$v: ${measured:-no result}"; }
    done
  done
  if [ $law_ok -eq 1 ]; then pass "LAMMPS with the deck's law ($1): restitution 0.5 flow-flow, 0.7 frozen base and wall"
  else fail "LAMMPS restitution with the deck's law ($1)" "$law_msg"; fi
}
check_impacts hertz
# The damping the paper prints (--damping paper-literal: damping mass_velocity,
# -ln e / dt with the run's dt = 1e-5 s) on LAMMPS: the restitution this
# engine's head_on_impact gives at the same fine step (1e-8 s; held there by
# MassVelocityDampingLammps in tests/core/engine/mass_velocity_damping_test.cpp),
# far below e and rising with the speed. Against a free and a frozen sphere
# (the flow and the base); LAMMPS's wall/gran contact gives more (0.320 and
# 0.382 for this engine's wall's 0.264 and 0.328, e = 0.7 at 0.5 and 1 m/s;
# with the restitution damping both give e, so the two differ in the wall
# contact's stiffness: open, docs/paper-discrepancies.md), printed, not compared.
"$DEM2D" chute "${CASE[@]}" --damping paper-literal --e-flow 0.5 --e-base 0.7 --engine lammps --dry-run \
  --out "$WORK/literal" >/dev/null 2>"$WORK/err"
DECK="$WORK/literal/lammps/in.chute"
if grep -q "damping mass_velocity" "$DECK" 2>/dev/null; then
  literal_ok=1 literal_msg=""
  echo "  LAMMPS impact (paper-literal) on the wall at 0.5 m/s: $(TIMESTEP=1e-8 impact wall 0.5) (this engine: 0.2644)"
  for want in "free 0.5 0.0280" "free 1.0 0.0849" "frozen 0.5 0.1993" "frozen 1.0 0.2645"; do
    read -r target v e_engine <<<"$want"
    measured=$(TIMESTEP=1e-8 impact "$target" "$v")
    echo "  LAMMPS impact (paper-literal) on $target at $v m/s: $measured (this engine: e = $e_engine)"
    python3 -c "import sys; m=float(sys.argv[1]); e = 1+2*m if sys.argv[3]=='free' else m; sys.exit(abs(e-float(sys.argv[2]))>0.003)" \
      "${measured:-nan}" "$e_engine" "$target" || { literal_ok=0; literal_msg+=" $target v=$v: ${measured:-no result}"; }
  done
  if [ $literal_ok -eq 1 ]; then pass "LAMMPS with damping mass_velocity: this engine's paper-literal restitution"
  else fail "LAMMPS with damping mass_velocity" "$literal_msg"; fi
else fail "the paper-literal deck has damping mass_velocity" "$(tail -n 2 "$WORK/err")"; fi
# The base free to turn: setforce and nve/sphere on the base instead of freeze.
"$DEM2D" chute "${CASE[@]}" --base-spin free --engine lammps --dry-run --out "$WORK/spin" >/dev/null 2>"$WORK/err"
if grep -q "fix             hold base setforce 0.0 0.0 0.0" "$WORK/spin/lammps/in.chute" 2>/dev/null &&
   grep -q "fix             spin base nve/sphere" "$WORK/spin/lammps/in.chute" && ! grep -q "freeze" "$WORK/spin/lammps/in.chute"; then
  pass "--base-spin free: the deck holds the base with setforce under nve/sphere"
else fail "--base-spin free deck" "$(tail -n 2 "$WORK/err")"; fi
# The linear law as the deck writes it (hooke, its damping mapped): the
# same restitution, its collision time about 1e-4 s (a step of 1e-7).
"$DEM2D" chute "${CASE[@]}" --law linear --e-flow 0.5 --e-base 0.7 --engine lammps --dry-run --out "$WORK/linear" >/dev/null 2>"$WORK/err"
DECK="$WORK/linear/lammps/in.chute" TIMESTEP=1e-7 check_impacts linear
"$DEM2D" chute "${CASE[@]}" --rolling-friction 0.1 --engine lammps --dry-run --out "$WORK/rolling" >/dev/null 2>"$WORK/err"
if [ $? -eq 2 ] && grep -q "rolling" "$WORK/err" && [ ! -e "$WORK/rolling/lammps/in.chute" ]; then
  pass "--rolling-friction on LAMMPS refused (no constant-torque model there)"
else fail "--rolling-friction --engine lammps" "$(tail -n 2 "$WORK/err")"; fi
"$DEM2D" chute "${CASE[@]}" --e-flow 0.1 --engine lammps --dry-run --out "$WORK/low" >/dev/null 2>"$WORK/err"
if [ $? -eq 2 ] && grep -q "coeff_restitution" "$WORK/err"; then pass "e below tsuji's reach refused before settling"
else fail "e = 0.1 with damping tsuji" "$(tail -n 2 "$WORK/err")"; fi
# The linear law's reach is its own (e >= 0.075, against Hertz's 0.114).
"$DEM2D" chute "${CASE[@]}" --law linear --e-flow 0.1 --engine lammps --dry-run --out "$WORK/low_linear" >/dev/null 2>"$WORK/err"
if [ $? -eq 0 ] && grep -q "hooke" "$WORK/low_linear/lammps/in.chute"; then pass "--law linear: e = 0.1 is within its tsuji reach"
else fail "--law linear with e = 0.1" "$(tail -n 2 "$WORK/err")"; fi
# LAMMPS lists its pairs with this engine's skin: with --skin 0 a tenth of
# the largest diameter (the base's 2 d_p at Phi = 0.5: 1 mm), not of d_p.
"$DEM2D" base --type line --eps 0.4 --d 0.01 --out "$WORK/base_big.csv" >/dev/null
"$DEM2D" chute --base "$WORK/base_big.csv" --phi 0.5 --height 6 --settle-time 0.2 --time 0.06 --skin 0 --quiet --no-plots \
  --engine lammps --dry-run --out "$WORK/skin0" >/dev/null 2>"$WORK/err"
if [ $? -eq 0 ] && grep -Eq "^neighbor +0\.001 bin" "$WORK/skin0/lammps/in.chute"; then pass "--skin 0: LAMMPS's skin is this engine's (a tenth of the largest d)"
else fail "--skin 0 on LAMMPS" "$(grep neighbor "$WORK/skin0/lammps/in.chute" 2>&1; tail -n 2 "$WORK/err")"; fi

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
