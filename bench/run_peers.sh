#!/usr/bin/env bash
# Times bench_engine against LAMMPS and LIGGGHTS on the same developed chute
# states, one core each, and prints the ratios; then bench_engine on one and
# two threads, interleaved. Installs lammps and liggghts (Debian packages)
# when missing.
#   bash bench/run_peers.sh [build-dir] [steps] [threads] [rounds]
# threads: "1,2" (default) or "1" (on a machine where another job holds a
# core, two threads measure nothing).
# rounds: each round times bench_engine, LAMMPS, bench_engine, LIGGGHTS,
# bench_engine (one developed state, kept as a checkpoint); each peer is set
# against the geometric mean of the bench_engine runs just before and after
# it, so that a host whose speed drifts from one minute to the next (a
# shared machine) shifts both sides of a ratio alike. The medians over the
# rounds are printed (default 3 rounds). SKIN=D: the neighbour skin of all
# three codes, D diameters (default 0.1, the case's). CPU=N: the one-thread
# runs of all three codes on logical CPU N (taskset): a shared host's CPUs
# need not run at one speed (docs/engine-speed.md: one CPU of the development
# machine ran bench_engine 30 % slower than the other), so a ratio of two
# codes is measured on one CPU, and an unpinned one wanders between levels.
# RAW=DIR: keep the raw measurements there, for the record of a table:
# DIR/peers_CASE.csv (each round's five runs, particle-steps/s, with the
# date, commit, steps, skin and CPU in its first lines) and
# DIR/threads_CASE.txt (bench_engine's one- and two-thread output).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../build}"
steps="${2:-20000}"
threads="${3:-1,2}"
rounds="${4:-3}"
skin="${SKIN:-0.1}"
pin=()
[ -n "${CPU:-}" ] && pin=(taskset -c "$CPU")
skin_m=$(awk -v s="$skin" 'BEGIN {printf "%.6g", s * 0.005}')
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

for p in lammps liggghts; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends lammps liggghts >/dev/null
    break
  fi
done

rate() {  # "Loop time of T on 1 procs for S steps with N atoms" -> N*S/T
  awk '/^Loop time of/ {printf "%.4g\n", $12 * $9 / $4}' "$1"
}
field() {  # field NAME THREADS FILE: NAME=value of bench_engine's line for THREADS
  awk -v n="$1" -v t="threads=$2 " '$0 ~ t {for (i = 1; i <= NF; i++) if (index($i, n "=") == 1) {sub(/.*=/, "", $i); print $i}}' "$3"
}
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

printf "%-9s %-12s %7s %10s %26s\n" case code threads particles "particle_steps_per_s (median)"
for case in chute3d chute2d; do
  dim=3; theta=30
  [ "$case" = chute2d ] && { dim=2; theta=25; }
  ours() {  # one timed bench_engine run on the developed state; prints its speed
    OMP_PROC_BIND="${OMP_PROC_BIND:-true}" "${pin[@]}" "$build/bench/bench_engine" --case "$case" --threads 1 --steps "$steps" \
        --state "$work/$case.state" --write-data "$work/$case.data" --skin "$skin" > "$work/ours.$case"
    field particle_steps_per_s 1 "$work/ours.$case"
  }
  : > "$work/rounds.$case"
  for r in $(seq "$rounds"); do
    o1=$(ours)
    (cd "$work" && OMP_NUM_THREADS=1 "${pin[@]}" lmp -var steps "$steps" -in "$case.data.in" -log none > "lammps.$case")
    o2=$(ours)
    (cd "$work" && OMP_NUM_THREADS=1 "${pin[@]}" liggghts -var data "$case.data.liggghts" -var dim $dim -var theta $theta \
        -var steps "$steps" -var skin "$skin_m" -in "$here/peers/in.liggghts.chute" -log none > "liggghts.$case")
    o3=$(ours)
    echo "$o1 $(rate "$work/lammps.$case") $o2 $(rate "$work/liggghts.$case") $o3" >> "$work/rounds.$case"
  done
  n=$(field particles 1 "$work/ours.$case")
  # Per round: ours (the three runs' mean), each peer, and ours / peer with ours
  # the geometric mean of the runs around that peer.
  awk '{l = $1 > 0 ? sqrt($1 * $3) : 0; g = sqrt($3 * $5);
        print ($1 + $3 + $5) / 3, $2, $4, l / $2, g / $4, (l / $2 < g / $4) ? l / $2 : g / $4}' \
      "$work/rounds.$case" > "$work/ratios.$case"
  col() { awk -v c="$1" '{print $c}' "$work/ratios.$case" | median; }
  printf "%-9s %-12s %7s %10s %26s\n" "$case" bench_engine 1 "$n" "$(col 1)"
  printf "%-9s %-12s %7s %10s %26s\n" "$case" LAMMPS 1 "$n" "$(col 2)"
  printf "%-9s %-12s %7s %10s %26s\n" "$case" LIGGGHTS 1 "$n" "$(col 3)"
  echo "$case: per round, bench_engine / LAMMPS and / LIGGGHTS (each against the bench_engine runs around it):"
  awk '{printf "  round %d: %.2f, %.2f\n", NR, $4, $5}' "$work/ratios.$case"
  printf "%s: 1 thread / faster peer = %.2f (median of %d rounds)\n" "$case" "$(col 6)" "$rounds"
  if [ -n "${RAW:-}" ]; then
    mkdir -p "$RAW"
    {
      echo "# bench/run_peers.sh, $(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$here" describe --always --dirty 2>/dev/null || echo unknown)"
      echo "# case $case, $n particles, $steps steps a run, skin $skin d, CPU ${CPU:-unpinned}; particle-steps/s"
      echo "round,bench_engine_before,lammps,bench_engine_between,liggghts,bench_engine_after"
      awk '{print NR "," $1 "," $2 "," $3 "," $4 "," $5}' "$work/rounds.$case"
    } > "$RAW/peers_$case.csv"
  fi
  if [ "$threads" != 1 ] && [ "$n" -ge 2048 ]; then
    OMP_PROC_BIND="${OMP_PROC_BIND:-true}" "$build/bench/bench_engine" --case "$case" --threads "$threads" \
        --steps "$((steps / 4))" --repeat 4 --state "$work/$case.state" --skin "$skin" > "$work/threads.$case"
    grep "^summary" "$work/threads.$case" | sed "s/^summary /$case, interleaved: /"
    if [ -n "${RAW:-}" ]; then cp "$work/threads.$case" "$RAW/threads_$case.txt"; fi
  fi
done
