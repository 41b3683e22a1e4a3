#!/usr/bin/env bash
# The paper's 3D figures at its size under the protocol that reproduced
# most of its findings in the screening (docs/paper-discrepancies.md,
# data/results/paper_3d/screen): base particles held in place but free to
# turn (--base-spin free), everything else the default's. Beside the
# default protocol's runs (data/results/fig4_3d/theta30, fig15_3d/theta30),
# both kept, into data/results/paper_3d/turning_base/:
#
#   fig4/     Fig. 4 and 11a: the poured bases of Sets 1-6 (Phi = 0.4, 0.5,
#             0.67, 1, 1.25, 2) at H_b = 1.0, 1.4, 1.8, 2.0 d (Set 10's
#             generation, Set 1's Phi added), 30 deg, 6 s after the tilt;
#   seeds/    the second seed of Sets 3-5 (Phi = 0.67, 1, 1.25), for Fig.
#             11a's error bars (seeds/table.md, seeds/fig11a/);
#   fig15/    Fig. 15: mu-base and e-base at 0.1, 0.5, 1 on the poured
#             bases Phi = 1, 2 at H_b = 1.0 d and Phi = 2 at 1.8 d, one
#             sweep an axis (fig15/mu-base, fig15/e-base; PARTS fig15-mu-base
#             or fig15-e-base for one of them, so that two instances can
#             run the two at once with JOBS=1); the 0.5 cases are fig4's
#             (Set 10's mu-base = e-base = 0.5: the same run, bitwise),
#             copied, not run again; fig15/table.md by paper/fig15/table.py
#             with the flat plane of fig15_3d (a flat plane has no particle
#             to turn: those runs are its);
#
#   key/      not a folder: the Phi = 2 and Phi = 1 cases of fig4 first
#             (the screening's decisive bases), into fig4/;
#   long/     the Phi = 2, H_b = 1.8 d base to 14 s after the tilt (at 6 s
#             its slip had not set in; at the reduced size it did, late):
#             not in the default PARTS;
#   lammps/   the decisive case on LAMMPS: fig4's Phi = 2, H_b = 1.8 d run
#             (the one the turning base does not make slip as the paper's)
#             settled here as that run was, then run by LAMMPS (--ranks
#             RANKS, default 2: both cores, about half an hour; a LAMMPS run
#             does not resume, a stopped one starts again): not in the
#             default PARTS;
#
#   [JOBS=N] [PARTS="key fig4 seeds fig15 long lammps"] bash paper/discrepancies_3d/run_turning_base.sh [work_dir]   # resumable
#
# Wall time on the 2-core development machine: 30-60 min a case on one
# core at 30 deg (a flow that slides whole runs faster than one that
# shears: fewer contacts); 24 cases for fig4, 12 for seeds, 12 for fig15
# (18 less fig4's 6).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/runs.sh"  # $root, $build, pin_programs, the sweep helpers
work="${1:-$build/paper_results}/turning_base"
pin_programs "$work"
keep="$root/data/results/paper_3d/turning_base"
case_options() {  # [AFTER_TILT=S] case_options: `opts`, the options of every case
  # (their order is the cases' command, which a resumed sweep and copy_default must repeat)
  opts=(--base-spin free --time "${AFTER_TILT:-6}" --snapshot-interval 0 --checkpoint-interval 0.25 --retry-dt 1)
}
sweep_into() {  # [AFTER_TILT=S] sweep_into NAME [cases] SWEEP_ARGS...: one sweep, resumed from what data/results keeps
  local name=$1 what= opts
  case_options
  shift
  if [ "$1" = cases ]; then what=cases; shift; fi
  restore_sweep "$keep/$name" "$work/$name"
  "$dem3d" sweep "$@" "${opts[@]}" --jobs "${JOBS:-2}" --out "$work/$name" || true
  keep_sweep "$work/$name" "$keep/$name" $what
}
for part in ${PARTS:-key fig4 seeds fig15}; do
  case "$part" in
    key) sweep_into fig4 cases --set 10 --vary phi=2,1 --vary hb=1.0,1.8,1.4,2.0 --vary theta=30 ;;
    fig4) sweep_into fig4 --set 10 --vary phi=0.4,0.5,0.67,1,1.25,2 --vary hb=1.0,1.4,1.8,2.0 --vary theta=30 ;;
    seeds) sweep_into seeds --set 10 --vary phi=0.67,1,1.25 --vary hb=1.0,1.4,1.8,2.0 --vary theta=30 --seeds 2 ;;
    fig15 | fig15-mu-base | fig15-e-base)
      axes="mu-base e-base"
      [ "$part" = fig15 ] || axes=${part#fig15-}
      poured=(--set 10 --vary phi=1,2 --vary hb=1.0,1.8 --vary theta=30)
      three=(--only phi-1_hb-1.0_ --only phi-2_hb-1.0_ --only phi-2_hb-1.8_)
      restore_sweep "$keep/fig4" "$work/fig4"
      for axis in $axes; do
        mkdir -p "$work/fig15/$axis/cases"
        case_options
        copy_default dem3d "${poured[@]}" "${three[@]}" -- "$work/fig4/cases" "" "$work/fig15/$axis" "$axis"
        sweep_into "fig15/$axis" "${poured[@]}" --vary "$axis=0.1,0.5,1" "${three[@]}"
      done
      python3 "$root/paper/fig15/table.py" --dim 3 --flat "$root/data/results/fig15_3d/theta30" "$keep/fig15" >/dev/null ;;
    long) AFTER_TILT=14 sweep_into long --set 10 --vary phi=2 --vary hb=1.8 --vary theta=30 ;;
    lammps)
      case_dir=lammps/phi-2_hb-1.8_theta-30_seed1
      if [ ! -s "$work/$case_dir/summary.json" ]; then
        rm -rf "$work/$case_dir"
        "$dem3d" chute --set 10 --phi 2 --hb 1.8 --theta 30 --seed 1 --base-seed 1 --base-spin free --time 6 \
          --snapshot-interval 0 --checkpoint-interval 0 --engine lammps --ranks "${RANKS:-2}" --no-plots \
          --out "$work/$case_dir" || true
      fi
      if [ -s "$work/$case_dir/summary.json" ]; then
        mkdir -p "$keep/$case_dir"
        cp "$work/$case_dir"/{summary.json,timeseries.csv,profile.csv,base.csv} "$keep/$case_dir/"
        cp "$work/$case_dir/lammps/in.chute" "$keep/$case_dir/"
        grep -E "^Loop time|MPI processor grid|^Total wall" "$work/$case_dir/lammps/log.lammps" > "$keep/$case_dir/lammps_timing.txt" || true
      fi ;;
    *) echo "paper/discrepancies_3d/run_turning_base.sh: PARTS: '$part' is not one of key, fig4, seeds, fig15, fig15-mu-base, fig15-e-base, long, lammps" >&2; exit 2 ;;
  esac
done
python3 "$root/paper/discrepancies_3d/table_turning_base.py" "$keep/fig4" "$root/data/results/fig4_3d/theta30" >/dev/null
if [ -d "$keep/seeds/cases" ]; then
  python3 "$root/paper/discrepancies_3d/table_seeds.py" "$keep/fig4" "$keep/seeds" >/dev/null
fi
echo "data/results/paper_3d/turning_base updated from $work (fig4/table.md, seeds/table.md)"
