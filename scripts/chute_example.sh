#!/usr/bin/env bash
# The chute pipeline on a built-in default: a small 2D chute (20 d_p of flow,
# 30 d_p long, 25 deg) over the built-in example base (Fig. 10d, Phi = 1).
# Installs what is missing, builds, runs `dem2d chute` into
# build/chute_example/ (about 10-20 s of wall time here) and prints the base's
# R_a and predicted class, the flow state and the measured v_xb/v_xs.
# Extra arguments go to `dem2d chute` (e.g. `--theta 22`, `--seed 2`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
out="$build/chute_example"
rm -rf "$out"
"$build/dem2d" chute --height 20 --time 10 --out "$out" "$@"
python3 - "$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
print(f"base: R_a = {s['Ra']:.3f}, predicted {s['predicted_class']}; flow {s['flow_state']}",
      f"after {s['steady_time']:.2f} s; v_xb/v_xs = {s['ratio']:.3f}" if s["steady"] else "(not averaged)")
print(f"plots: {sys.argv[1]}/velocity_profile.svg, energy.svg; ParaView: {sys.argv[1]}/chute.pvd")
PY
