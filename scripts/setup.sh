#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (only those missing),
# then configures and builds it in build/. Sourced by example.sh, test.sh
# and the figure scripts, to which it gives pin_programs and the sweep
# functions of paper/lib/sweeps.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DEM_BUILD_DIR:-$root/build}"

packages=(
  cmake make g++ pkg-config python3
  libeigen3-dev libcgal-dev libboost-program-options-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libvtk9-dev libxsimd-dev gnuplot-nox zlib1g-dev
  lammps openmpi-bin
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  python3-venv python3-pip python3-setuptools python3-wheel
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
