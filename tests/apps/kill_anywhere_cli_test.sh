#!/usr/bin/env bash
# A 2D chute run killed (SIGKILL) at 20 random moments, during checkpoint and
# snapshot writes among them, and resumed each time (--restart, or anew
# when no checkpoint was written yet), ends as the unbroken run: profile,
# time series and every snapshot byte for byte, the summary equal but for
# the wall times.
#
#   bash kill_anywhere_cli_test.sh <dem2d> <dem3d> <data_dir>
set -u
DEM2D=$1
export DEM_DATA_DIR="$(cd "$3" && pwd)"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_kill_test.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
# The run must outlast 20 kills, which come 0.02-0.16 s apart: 16 d_p of
# flow take a few seconds (8 d_p were sometimes outlasted by the kills).
RUN=(--height 16 --settle-time 0.3 --settle-tolerance 1e-3 --time 2.0 --steady-window 4 --measure-window 4
     --sample-interval 0.5 --snapshot-interval 0.02 --checkpoint-interval 0.02 --no-plots --quiet)
"$DEM2D" chute "${RUN[@]}" --out "$WORK/whole" >/dev/null 2>&1 || { echo "FAIL: the unbroken run"; exit 1; }
kills=0
for attempt in $(seq 1 40); do
  [ -s "$WORK/killed/summary.json" ] && break
  if [ -s "$WORK/killed/checkpoint.bin" ]; then
    "$DEM2D" chute --restart "$WORK/killed" --quiet --no-plots >/dev/null 2>>"$WORK/err" &
  else
    "$DEM2D" chute "${RUN[@]}" --out "$WORK/killed" >/dev/null 2>>"$WORK/err" &
  fi
  pid=$!
  [ $kills -ge 20 ] && { wait $pid; continue; }
  sleep "0.$(printf '%02d' $((RANDOM % 15 + 2)))"
  if kill -9 $pid 2>/dev/null; then kills=$((kills + 1)); fi
  wait $pid 2>/dev/null
done
python3 - "$WORK/whole" "$WORK/killed" "$kills" <<'PY'
import filecmp, json, os, sys
a, b, kills = sys.argv[1], sys.argv[2], int(sys.argv[3])
assert kills >= 20, f"only {kills} kills landed"
for f in ("profile.csv", "timeseries.csv", "chute.pvd"):
    assert filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False), f + " differs"
snaps = sorted(os.listdir(os.path.join(a, "snapshots")))
assert snaps == sorted(os.listdir(os.path.join(b, "snapshots"))), ("other snapshots", sorted(set(snaps) ^ set(os.listdir(os.path.join(b, "snapshots")))))
for s in snaps:
    assert filecmp.cmp(os.path.join(a, "snapshots", s), os.path.join(b, "snapshots", s), shallow=False), s
sa, sb = (json.load(open(os.path.join(d, "summary.json"))) for d in (a, b))
for k in ("run_time", "particle_steps_per_second"):
    sa.pop(k), sb.pop(k)
# A run killed before its first checkpoint starts anew, and says it removed what it had written.
sb["warnings"] = [w for w in sb["warnings"] if "held the outputs of an earlier run" not in w]
assert sa == sb, [(k, sa[k], sb.get(k)) for k in sa if sa[k] != sb.get(k)]
assert not [f for f in os.listdir(b) if ".tmp" in f], "temporary files left"
print(f"PASS: killed {kills} times at random moments and resumed: the unbroken run's outputs, byte for byte ({len(snaps)} snapshots)")
PY
rc=$?
echo
[ $rc -eq 0 ] && echo "kill anywhere: 1 passed, 0 failed" || echo "kill anywhere: 0 passed, 1 failed"
exit $rc
