#!/usr/bin/env bash
# Generates every base type of the paper's Table I with `dem3d base` and
# `dem2d base` (paper sizes: d_p = 5 mm, box 30 d_p x 10 d_p) and prints a
# Markdown table of the measured H_b, eta per layer, R_a and class: the
# table in docs/table1-bases.md. A few minutes on 2 cores.
#
#   bash paper/table1/run.sh [build_dir]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"

row() {  # row SET DIM ARGS...: one table row from the JSON report
  local set=$1 dim=$2
  shift 2
  "$build/dem${dim}d" base "$@" --json 2>/dev/null | python3 -c '
import json, sys
j = json.load(sys.stdin)
args = " ".join(sys.argv[3:])
eta = ", ".join("%.3f" % e for e in j["eta"]) or "-"
psi = "" if j["psi6"] is None else " (psi6 %.2f)" % j["psi6"]
print("| %s | %sD | `%s` | %.3f | %s%s | %.3f | %.3f | %s |" % (sys.argv[1], sys.argv[2], args,
      j["Hb_over_d"], eta, psi, j["Ra"], j["Rp"], j["class"]))
' "$set" "$dim" "$@"
}

echo "| Set | dim | options of \`base\` | H_b/d | eta per layer | R_a | R_p | class |"
echo "|---|---|---|---|---|---|---|---|"
for phi in 0.4 0.5 0.67 1 1.25 2; do
  case $phi in 0.4) set=1;; 0.5) set=2;; 0.67) set=3;; 1) set=4;; 1.25) set=5;; 2) set=6;; esac
  for hb in 1.0 1.4 1.8 2.0; do row "$set" 3 --type poured --phi "$phi" --hb "$hb"; done
done
for eta in 0.2 0.3 0.35 0.4 0.5 0.6; do row 7 3 --type layer --eta "$eta"; done
for eta in 0.2 0.3; do row 7 3 --type two-layer --eta "$eta"; done
row 8 3 --type hex --orientation streamwise
row 8 3 --type hex --orientation spanwise
row 8 3 --type optimal
row 8 3 --type optimal --layers 2
row 9 3 --type flat
for phi in 0.5 1 2; do
  for eps in 0 0.2 0.4 0.6 0.8 0.9 1; do row 11 2 --type line --phi "$phi" --eps "$eps"; done
done
row "IV.D" 2 --type staggered --delta 1.2
row "IV.D" 2 --type arcs --delta 0.5 --eps 0.4
row "IV.D" 2 --type optimal --layers 2
row "IV.D" 3 --type arcs --delta 0.5
row "IV.D" 3 --type arcs --delta 0.5 --eps 1
row "IV.D" 3 --type staggered --delta 1.2
