#!/usr/bin/env bash
# Quick start, command 2: installs what is missing, builds, runs all tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
