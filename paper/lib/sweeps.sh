# The functions the figure scripts share to run their sweeps and keep them
# in data/results: pin_programs, copy_default, fig15_sweep, restore_sweep,
# keep_sweep, seed_pair. Sourced by paper/lib/runs.sh after
# scripts/setup.sh (which builds the programs they run, in $build);
# functions only, so that tests/paper/sweeps_test.sh can source it alone.

# The Fig. 15 sweeps (paper/fig15/run_2d.sh, run_3d.sh), with the caller's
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
      cp "$from/summary.json" "$to/"
      for f in profile.csv timeseries.csv base.csv; do
        if [ -s "$from/$f" ]; then cp "$from/$f" "$to/"; fi
      done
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
  keep_sweep "$out" "$root/data/results/$figure/$name" ${fig15_values:+cases}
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

# keep_sweep OUT DEST [cases]: what data/results keeps of a sweep, from its
# work directory OUT into DEST: results.csv and the figures (not with
# `cases`: a sweep over part of the values, whose results.csv would stand
# over the whole sweep's), and each
# finished case's summary (which describes the base from its format 2:
# H_b/d and the layers' eta, for the tables), command, profile, time series
# and base.csv (the base it ran on, where the run wrote it).
# Cases whose summary (format 1) lacks it have a base.json beside them, `base --json`
# of their base made again from their recipe, which the tables read where
# the summary lacks the base's geometry.
keep_sweep() {
  local out=$1 dest=$2 what=${3:-} c to
  mkdir -p "$dest"
  if [ "$what" != cases ]; then
    cp "$out"/results.csv "$out"/*.svg "$out"/figures.gp "$dest/" 2>/dev/null || true
  fi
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
