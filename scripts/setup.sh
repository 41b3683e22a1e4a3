#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (only those missing),
# then configures and builds it in build/. Sourced by example.sh and test.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DEM_BUILD_DIR:-$root/build}"

packages=(
  cmake make g++ pkg-config python3
  libeigen3-dev libcgal-dev libboost-program-options-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libvtk9-dev libxsimd-dev gnuplot-nox zlib1g-dev
  lammps openmpi-bin
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  # --no-install-recommends: libvtk9-dev must not pull in ParaView's python
  # module, which conflicts with python3-vtk9 (see README).
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs="$(nproc 2>/dev/null || echo 2)"
# Debian's python3 (the one the packages above are for), not another first in PATH.
python=()
[ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
mkdir -p "$build"
log="$build/setup.log"
started=$SECONDS
if ! cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${python[@]}" >"$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "setup: configuring failed (the whole output: $log)" >&2
  exit 1
fi
# The build's progress, a line each tenth of the way (nothing when up to date),
# and the time it took; the compiler's output in $log.
set +o pipefail
cmake --build "$build" -j "$jobs" 2>&1 | tee -a "$log" | awk '
  /^\[ *[0-9]+%\] (Building|Linking)/ {
    p = $0; sub(/^\[ */, "", p); p = substr(p, 1, index(p, "%") - 1) + 0
    if (p >= shown + 10 || (p == 100 && shown < 100)) {
      shown = p - p % 10; if (p == 100) shown = 100
      printf "setup: building, %d %%\n", p > "/dev/stderr"; fflush("/dev/stderr")
    }
  }'
status=${PIPESTATUS[0]}
set -o pipefail
if [ "$status" -ne 0 ]; then
  grep -E "error|Error" "$log" | head -n 20 >&2
  echo "setup: the build failed (the whole output: $log)" >&2
  exit 1
fi
took=$((SECONDS - started))
if grep -q "Building CXX" "$log"; then
  echo "setup: built in $((took / 60)) min $((took % 60)) s ($build)" >&2
fi

# pin_programs DIR: copies dem2d and dem3d into DIR/bin and points $dem2d and
# $dem3d at the copies, so that a run of hours (resumed across days) is not
# broken by a rebuild of $build meanwhile: the linker rewrites the programs
# in place, and a sweep starts each case from its own program file.
pin_programs() {
  mkdir -p "$1/bin"
  cp --remove-destination "$build/dem2d" "$build/dem3d" "$1/bin/"
  dem2d="$1/bin/dem2d"
  dem3d="$1/bin/dem3d"
}

# The Fig. 15 sweeps (scripts/fig15_2d.sh, fig15_3d.sh), with the caller's
# `opts` (the options of every case) and `work` (the work directory).
#
# copy_default PROGRAM SWEEP_ARGS... -- FROM_DIR FROM_AXIS OUT AXIS: the 0.5
# case of AXIS, from the finished case of FROM_DIR (named with FROM_AXIS-0.5,
# or without it when FROM_AXIS is empty), into the sweep directory OUT,
# unless there already: the same configuration, not run twice. PROGRAM:
# dem2d or dem3d.
copy_default() {
  local program=$1
  shift
  local args=()
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  shift
  local from_dir=$1 from_axis=$2 out=$3 axis=$4
  "${!program}" sweep "${args[@]}" --vary "$axis=0.1,0.5,1" "${opts[@]}" --list | grep "_$axis-0.5_" |
    while IFS= read -r line; do
      name=${line%%: *}
      if [ -n "$from_axis" ]; then src=${name/_$axis-0.5/_$from_axis-0.5}; else src=${name/_$axis-0.5/}; fi
      from="$from_dir/$src"
      to="$out/cases/$name"
      [ -s "$from/summary.json" ] && [ ! -e "$to" ] || continue
      mkdir -p "$to"
      cp "$from/summary.json" "$from/profile.csv" "$to/"
      echo "$program ${line#*: } ${opts[*]}" > "$to/command.txt"
    done
}

# fig15_sweep PROGRAM FIGURE NAME SWEEP_ARGS... AXIS: the sweep of AXIS over
# 0.1, 0.5, 1 (or the values of $fig15_values) in $work/FIGURE_NAME, its
# results kept in data/results/FIGURE/NAME (keep_sweep).
fig15_sweep() {
  local program=$1 figure=$2 name=$3
  shift 3
  local axis=${*: -1}
  local args=("${@:1:$#-1}")
  local out="$work/${figure}_$name"
  mkdir -p "$out/cases"
  restore_sweep "$root/data/results/$figure/$name" "$out"
  "${!program}" sweep "${args[@]}" --vary "$axis=${fig15_values:-0.1,0.5,1}" "${opts[@]}" --jobs "${JOBS:-2}" --out "$out" || true
  keep_sweep "$out" "$root/data/results/$figure/$name"
}

# restore_sweep DEST OUT: keep_sweep's inverse, each finished case that
# data/results keeps in DEST copied back into the sweep work directory OUT
# where OUT lacks it, so that a work directory lost (a new machine, a
# cleaned disk) does not mean running again what is done: `sweep` skips a
# case whose folder holds its command.txt and summary.json. Nothing is
# overwritten: a case under way in OUT (a checkpoint, no summary) stays.
restore_sweep() {
  local dest=$1 out=$2 c to
  for c in "$dest"/cases/*/; do
    [ -s "$c/summary.json" ] && [ -s "$c/command.txt" ] || continue
    to="$out/cases/$(basename "$c")"
    [ -e "$to" ] && continue
    mkdir -p "$to"
    cp "$c"/* "$to/"
  done
}

# keep_sweep OUT DEST: what data/results keeps of a sweep, from its
# work directory OUT into DEST: results.csv and the figures, and each
# finished case's summary (which describes the base since 2026-12-21:
# H_b/d and the layers' eta, for the tables), command, profile, time series
# and base.csv (the base it ran on, which chute writes since 2026-12-18).
# Cases kept before 2026-12-21 have a base.json beside them, `base --json`
# of their base made again from their recipe, which the tables read where
# the summary lacks the base's geometry.
keep_sweep() {
  local out=$1 dest=$2 c to
  mkdir -p "$dest"
  cp "$out"/results.csv "$out"/*.svg "$out"/figures.gp "$dest/" 2>/dev/null || true
  for c in "$out"/cases/*/; do
    [ -s "$c/summary.json" ] || continue
    to="$dest/cases/$(basename "$c")"
    mkdir -p "$to"
    cp "$c"/summary.json "$c"/command.txt "$to/"
    for f in profile.csv timeseries.csv base.csv; do
      if [ -s "$c/$f" ]; then cp "$c/$f" "$to/"; fi
    done
  done
}

# seed_pair PROGRAM OUT FIRST SWEEP_ARGS...: a figure's reproducibility
# check, one configuration with a second seed (its insertion and its base)
# beside the first: FIRST, the first seed's finished case, is copied into
# the sweep directory OUT (the same configuration, not run twice), then the
# sweep SWEEP_ARGS (which end in --seeds 1,2) runs the second, with the
# caller's `opts` and JOBS. PROGRAM: the path of dem2d or dem3d.
seed_pair() {
  local program=$1 out=$2 first=$3
  shift 3
  local to
  to="$out/cases/$(basename "$first")"
  if [ -s "$first/summary.json" ] && [ ! -e "$to" ]; then
    mkdir -p "$to"
    cp "$first"/summary.json "$first"/command.txt "$first"/profile.csv "$first"/timeseries.csv "$to/"
  fi
  "$program" sweep "$@" "${opts[@]}" --jobs "${JOBS:-1}" --out "$out" || true
}
