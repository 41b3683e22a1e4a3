# Sourced first by the run scripts of paper/ that sweep: $root (the
# project), the packages and the build ($build, scripts/setup.sh), and the
# sweep helpers with pin_programs (paper/lib/sweeps.sh).
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root/scripts/setup.sh"
source "$root/paper/lib/sweeps.sh"
