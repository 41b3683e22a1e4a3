#!/usr/bin/env bash
# Command-line tests of `sweep --emit`: the cases written as resumable
# commands, run with xargs -P 2, and as a Slurm job array whose tasks are run
# one by one with SLURM_ARRAY_TASK_ID set; each then --collect'ed gives the
# results of the in-process sweep (every column but the run time).
#
#   bash sweep_emit_cli_test.sh <dem2d> <dem3d> <data_dir>
set -u
DEM2D=$1
export DEM_DATA_DIR="$(cd "$3" && pwd)"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_sweep_emit_test.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
n_pass=0
n_fail=0
pass() { echo "PASS: $1"; n_pass=$((n_pass + 1)); }
fail() { echo "FAIL: $1: $2"; n_fail=$((n_fail + 1)); }
SWEEP=(sweep --set 11 --vary phi=1 --vary eps=0.4,0.8 --seeds 1,2 --height 3 --time 0.3 --settle-time 0.1
       --settle-tolerance 1e-3 --snapshot-interval 0 --steady-window 2 --measure-window 1 --no-plots)
same_results() {  # same_results A.csv B.csv: equal but for run_time
  python3 - "$1" "$2" <<'PY'
import csv, sys
a, b = (list(csv.DictReader(open(p))) for p in sys.argv[1:3])
assert len(a) == len(b) == 4, (len(a), len(b))
for x, y in zip(a, b):
    for k in x:
        assert k == "run_time" or x[k] == y[k], (x["case"], k, x[k], y[k])
assert any(r["flow_state"] for r in a)
PY
}

"$DEM2D" "${SWEEP[@]}" --out "$WORK/inproc" --jobs 2 >"$WORK/out" 2>&1 || fail "in-process sweep" "$(tail -n 3 "$WORK/out")"

"$DEM2D" "${SWEEP[@]}" --out "$WORK/xargs" --emit commands >"$WORK/out" 2>&1
if [ $? -eq 0 ] && [ "$(wc -l < "$WORK/xargs/cases.txt")" -eq 4 ] && [ ! -e "$WORK/xargs/sweep.sbatch" ]; then
  pass "--emit commands: cases.txt, one line a case"
else fail "--emit commands" "$(tail -n 3 "$WORK/out")"; fi
(cd "$WORK" && xargs -P 2 -I{} sh -c {} < "$WORK/xargs/cases.txt")
# Rerunning the lines does nothing (resumable: each case has its summary).
before=$(stat -c %Y "$WORK/xargs/cases/phi-1_eps-0.4_seed1/summary.json")
(cd "$WORK" && xargs -P 2 -I{} sh -c {} < "$WORK/xargs/cases.txt")
after=$(stat -c %Y "$WORK/xargs/cases/phi-1_eps-0.4_seed1/summary.json")
[ "$before" = "$after" ] && pass "cases.txt lines are resumable (a done case is not rerun)" ||
  fail "cases.txt lines are resumable" "summary rewritten"
"$DEM2D" "${SWEEP[@]}" --out "$WORK/xargs" --collect >"$WORK/out" 2>&1
if [ -s "$WORK/xargs/results.csv" ] && same_results "$WORK/inproc/results.csv" "$WORK/xargs/results.csv"; then
  pass "cases.txt run by xargs -P 2, then --collect: the in-process results"
else fail "xargs + --collect" "results differ"; fi

"$DEM2D" "${SWEEP[@]}" --out "$WORK/slurm" --emit slurm --slurm-array-max 2 --slurm-time 01:00:00 >"$WORK/out" 2>&1
if [ $? -eq 0 ] && grep -q "^#SBATCH --array=1-4%2$" "$WORK/slurm/sweep.sbatch" &&
   grep -q "^#SBATCH --time=01:00:00$" "$WORK/slurm/sweep.sbatch"; then pass "--emit slurm: a job array over the cases"
else fail "--emit slurm" "$(tail -n 3 "$WORK/out")"; fi
# A task asks for the CPUs of the cases' --threads, in either of its forms.
for form in "--threads=2" "--threads 3"; do
  n=${form: -1}
  # shellcheck disable=SC2086
  "$DEM2D" "${SWEEP[@]}" $form --out "$WORK/slurm_threads$n" --emit slurm >"$WORK/out" 2>&1
  if [ $? -eq 0 ] && grep -q "^#SBATCH --cpus-per-task=$n$" "$WORK/slurm_threads$n/sweep.sbatch"; then
    pass "--emit slurm with $form: --cpus-per-task=$n"
  else fail "--emit slurm with $form" "$(grep cpus-per-task "$WORK/slurm_threads$n/sweep.sbatch" 2>&1; tail -n 3 "$WORK/out")"; fi
done
for task in 1 2 3 4; do SLURM_ARRAY_TASK_ID=$task bash "$WORK/slurm/sweep.sbatch" || fail "sbatch task $task" "failed"; done
"$DEM2D" "${SWEEP[@]}" --out "$WORK/slurm" --collect >"$WORK/out" 2>&1
if [ -s "$WORK/slurm/results.csv" ] && same_results "$WORK/inproc/results.csv" "$WORK/slurm/results.csv"; then
  pass "the .sbatch tasks one by one, then --collect: the in-process results"
else fail "sbatch tasks + --collect" "results differ"; fi
SLURM_ARRAY_TASK_ID=9 bash "$WORK/slurm/sweep.sbatch" 2>"$WORK/err"
[ $? -eq 2 ] && grep -q "no case 9" "$WORK/err" && pass "a task beyond the cases fails, saying so" ||
  fail "a task beyond the cases" "$(cat "$WORK/err")"

"$DEM2D" "${SWEEP[@]}" --out "$WORK/bad" --emit pbs >"$WORK/out" 2>&1
[ $? -eq 2 ] && grep -q -- "--emit" "$WORK/out" && pass "--emit pbs is refused" || fail "--emit pbs" "$(cat "$WORK/out")"

# A sweep stopped by SIGTERM stops its cases with their checkpoints; the same command resumes them.
LONG=(sweep --set 11 --vary phi=1 --vary eps=0.4,0.8 --height 3 --time 2 --settle-time 0.1 --settle-tolerance 1e-3
      --snapshot-interval 0 --checkpoint-interval 100 --no-plots --jobs 2 --out "$WORK/stopped")
"$DEM2D" "${LONG[@]}" >"$WORK/out" 2>&1 &
pid=$!
for _ in $(seq 1 50); do [ -e "$WORK/stopped/cases/phi-1_eps-0.8_seed1/.lock" ] && break; sleep 0.1; done
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -eq 143 ] && grep -q "rerun the same command" "$WORK/out" &&
   [ -s "$WORK/stopped/cases/phi-1_eps-0.4_seed1/checkpoint.bin" ] && ! pgrep -f "$WORK/stopped" >/dev/null &&
   "$DEM2D" "${LONG[@]}" >"$WORK/out2" 2>&1 && [ "$(ls "$WORK"/stopped/cases/*/summary.json | wc -l)" -eq 2 ]; then
  pass "SIGTERM stops a sweep and its cases (checkpoints kept); the same command resumes them"
else fail "SIGTERM to a sweep" "rc $rc; $(tail -n 3 "$WORK/out")"; fi

# A sweep killed by SIGKILL: its cases are stopped too (SIGTERM from the
# kernel when their parent dies: checkpoints written), none left running.
KILLED=("${LONG[@]}")
KILLED[${#KILLED[@]}-1]="$WORK/killed"
"$DEM2D" "${KILLED[@]}" >"$WORK/out" 2>&1 &
pid=$!
for _ in $(seq 1 50); do [ -e "$WORK/killed/cases/phi-1_eps-0.8_seed1/.lock" ] && break; sleep 0.1; done
sleep 0.5
kill -KILL $pid
wait $pid 2>/dev/null
left=1
for _ in $(seq 1 100); do pgrep -f "$WORK/killed" >/dev/null || { left=0; break; }; sleep 0.1; done
if [ $left -eq 0 ] && [ -s "$WORK/killed/cases/phi-1_eps-0.4_seed1/checkpoint.bin" ] &&
   [ -z "$(ls "$WORK"/killed/cases/*/summary.json 2>/dev/null)" ] && "$DEM2D" "${KILLED[@]}" >"$WORK/out2" 2>&1 && [ "$(ls "$WORK"/killed/cases/*/summary.json | wc -l)" -eq 2 ]; then
  pass "SIGKILL to a sweep stops its cases as well (checkpoints kept); the same command resumes them"
else fail "SIGKILL to a sweep" "left running: $left; $(pgrep -af "$WORK/killed" | head -n 2)"; pkill -f "$WORK/killed"; fi

# Two sweeps into one folder: the second is refused while the first runs
# (the folder's lock), naming it; --emit does not replace another sweep's list.
"$DEM2D" "${SWEEP[@]/0.3/3}" --jobs 1 --out "$WORK/locked" >/dev/null 2>&1 &
first=$!
for _ in $(seq 50); do [ -e "$WORK/locked/.lock" ] && break; sleep 0.1; done
"$DEM2D" "${SWEEP[@]/0.3/3}" --jobs 1 --out "$WORK/locked" >"$WORK/out" 2>"$WORK/err"
rc=$?
kill -TERM "$first" 2>/dev/null; wait "$first" 2>/dev/null
if [ $rc -eq 2 ] && grep -q "in use by another run (process $first)" "$WORK/err"; then pass "a second sweep into a running sweep's folder: refused, the first named"
else fail "a second sweep into one folder" "rc $rc; $(tail -n 2 "$WORK/err")"; fi
"$DEM2D" sweep --set 11 --vary phi=1 --vary eps=0.4 --emit commands --out "$WORK/emitted" >/dev/null 2>&1
"$DEM2D" sweep --set 11 --vary phi=2 --vary eps=0.4 --emit commands --out "$WORK/emitted" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "another sweep's cases" "$WORK/err" && grep -q "phi-1_" "$WORK/emitted/cases.txt"; then
  pass "sweep --emit into another sweep's folder: refused, its cases.txt kept"
else fail "sweep --emit into another sweep's folder" "rc $rc; $(tail -n 2 "$WORK/err")"; fi

echo
echo "sweep --emit: $n_pass passed, $n_fail failed"
[ "$n_fail" -eq 0 ]
