#!/usr/bin/env bash
# Quick start, command 1: the main job on a built-in default.
# Installs what is missing, builds, and prints the roughness report of the
# built-in example base (the two-layer optimal base of the paper's Fig. 10b)
# for flow particles of the same size (Phi = 1). Extra arguments are passed
# to `dem3d roughness`, e.g. `--phi 2` or `--json`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
"$build/dem3d" roughness "$@"
