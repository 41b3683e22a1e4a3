#!/usr/bin/env bash
# Quick start, command 1: the main job on a built-in default.
# Installs what is missing, builds, then: generates a 2D base (a line of
# discs at spacing eps = 0.4, Set 11) and prints its R_a and predicted class,
# runs a small chute flow over it (20 d_p of flow, 30 d_p long, 25 deg) to a
# steady state, and prints the measured slip ratio v_xb/v_xs and where the
# plots and ParaView files are. 10-30 s here (README). Extra arguments go
# to `dem2d chute` (e.g. `--theta 22`, `--seed 2`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
out="$build/example"
rm -rf "$out"
mkdir -p "$out"
"$build/dem2d" base --type line --eps 0.4 --out "$out/base.csv" --vtk "$out/base.vtp" |
  grep -E "^(base type|method|box) |R_a =|R_p ="
"$build/dem2d" chute --base "$out/base.csv" --phi 1 --height 20 --time 10 --out "$out/chute" "$@"
python3 - "$out/chute" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
print(f"base: R_a = {s['Ra']:.3f}, predicted {s['predicted_class']}; flow {s['flow_state']}",
      f"after {s['steady_time']:.2f} s; v_xb/v_xs = {s['ratio']:.3f}" if s["steady"] else "(not averaged)")
print(f"plots: {sys.argv[1]}/velocity_profile.svg, energy.svg; ParaView: {sys.argv[1]}/chute.pvd")
PY
