#!/usr/bin/env bash
# Fuzzes the readers with libFuzzer (clang from Debian, AddressSanitizer and
# UndefinedBehaviorSanitizer): every base-file format, VTK included
# (fuzz/fuzz_base_file.cpp), the chute checkpoint (fuzz_checkpoint.cpp), the
# --config file (fuzz_config.cpp) and analyze's snapshot series: dumps of
# many frames, MercuryDPM frames, .pvd collections (fuzz_snapshots.cpp), each
# for SECONDS (default 60), starting from the committed seeds
# (fuzz/corpus/*). A crash or hang is written to fuzz/crashes/ and the
# script fails; keep each as a regression test (tests/data/fuzz).
#   bash dev/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_base_file fuzz_checkpoint fuzz_config fuzz_snapshots)
source "$root/scripts/setup.sh"   # packages (and the ordinary build)
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$p" >/dev/null
done
fbuild="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$fbuild" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEM_FUZZ=ON \
  -DDEM_BUILD_TESTS=OFF -DDEM_BUILD_BENCH=OFF >/dev/null
cmake --build "$fbuild" -j "$(nproc)" --target "${targets[@]}" >/dev/null
mkdir -p "$root/fuzz/crashes"
status=0
for target in "${targets[@]}"; do
  max_len=8192
  [ "$target" = fuzz_checkpoint ] && max_len=32768
  corpus="$root/fuzz/corpus/$target"
  work=$(mktemp -d)
  cp "$corpus"/* "$work"/ 2>/dev/null || true
  echo "== $target, $seconds s"
  if ! "$fbuild/fuzz/$target" "$work" -max_total_time="$seconds" -max_len=$max_len -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="$root/fuzz/crashes/$target-" -print_final_stats=1 2>"$work.log"; then
    status=1
  fi
  grep -E "^#[0-9]+.*(DONE|cov:)|stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY" "$work.log" | tail -n 6
  rm -rf "$work" "$work.log"
done
exit $status
