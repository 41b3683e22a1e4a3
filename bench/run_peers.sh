#!/usr/bin/env bash
# Times bench_engine against LAMMPS and LIGGGHTS on the same developed chute
# states, one core each (and bench_engine on two threads), and prints the
# ratios. Installs lammps and liggghts (Debian packages) when missing.
#   bash bench/run_peers.sh [build-dir] [steps] [threads]
# threads: bench_engine's thread counts, "1,2" (default) or "1" (on a
# machine where another job holds a core, two threads measure nothing).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../build}"
steps="${2:-20000}"
threads="${3:-1,2}"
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

printf "%-9s %-10s %8s %10s %22s\n" case code threads particles particle_steps_per_s
for case in chute3d chute2d; do
  dim=3; theta=30
  [ "$case" = chute2d ] && { dim=2; theta=25; }
  OMP_PROC_BIND="${OMP_PROC_BIND:-true}" "$build/bench/bench_engine" --case "$case" --threads "$threads" --steps "$steps" \
      --write-data "$work/$case.data" > "$work/ours.$case"
  ours1=$(awk '/threads=1 / {for (i=1;i<=NF;i++) if ($i ~ /^particle_steps_per_s=/) {sub(/.*=/,"",$i); print $i}}' "$work/ours.$case")
  ours2=$(awk '/threads=2 / {for (i=1;i<=NF;i++) if ($i ~ /^particle_steps_per_s=/) {sub(/.*=/,"",$i); print $i}}' "$work/ours.$case")
  n=$(awk '/threads=1 / {for (i=1;i<=NF;i++) if ($i ~ /^particles=/) {sub(/.*=/,"",$i); print $i}}' "$work/ours.$case")
  (cd "$work" && OMP_NUM_THREADS=1 lmp -var steps "$steps" -in "$case.data.in" -log none > "lammps.$case")
  (cd "$work" && OMP_NUM_THREADS=1 liggghts -var data "$case.data.liggghts" -var dim $dim -var theta $theta \
      -var steps "$steps" -in "$here/peers/in.liggghts.chute" -log none > "liggghts.$case")
  lmp_rate=$(rate "$work/lammps.$case")
  lig_rate=$(rate "$work/liggghts.$case")
  printf "%-9s %-10s %8s %10s %22s\n" "$case" bench_engine 1 "$n" "$ours1"
  [ -n "$ours2" ] && printf "%-9s %-10s %8s %10s %22s\n" "$case" bench_engine 2 "$n" "$ours2"
  printf "%-9s %-10s %8s %10s %22s\n" "$case" LAMMPS 1 "$n" "$lmp_rate"
  printf "%-9s %-10s %8s %10s %22s\n" "$case" LIGGGHTS 1 "$n" "$lig_rate"
  awk -v a="$ours1" -v b="$ours2" -v l="$lmp_rate" -v g="$lig_rate" -v c="$case" 'BEGIN {
    best = (l > g) ? l : g;
    printf "%s: 1 thread / faster peer = %.2f", c, a / best;
    if (b != "") printf ", 2 threads / 1 thread = %.2f", b / a;
    printf "\n" }'
done
