#!/usr/bin/env bash
# cmake --install into a temporary prefix, then use what was installed from
# outside the build and source trees: a C++ consumer built with
# find_package and with pkg-config, the installed dem3d, the installed
# Python module. The prefix is moved after installing: everything must find
# its data relative to itself, not in the source tree.
# usage: install_test.sh BUILD_DIR SOURCE_DIR PYTHON PYTHON_INSTALL_DIR
set -euo pipefail
build=$1 src=$2 python=$3 pydir=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/staged" >"$work/install.log" || { cat "$work/install.log"; fail "install failed"; }
mv "$work/staged" "$work/prefix"
P=$work/prefix
for f in bin/dem2d bin/dem3d lib/libbase_roughness_dem.so include/base_roughness_dem/core/roughness/roughness.hpp \
         share/base_roughness_dem/slip_thresholds.json share/base_roughness_dem/presets/3d/set4.cfg \
         share/base_roughness_dem/examples/cpp/base_roughness_example.cpp share/base_roughness_dem/examples/cpp/CMakeLists.txt \
         lib/cmake/base_roughness_dem/base_roughness_dem-config.cmake lib/pkgconfig/base_roughness_dem.pc \
         "$pydir/base_roughness/__init__.py"; do
  [ -e "$P/$f" ] || fail "not installed: $f"
done
[ ! -e "$P/include/base_roughness_dem/core/engine/law_pass_impl.hpp" ] || fail "a private header was installed"
unset DEM_DATA_DIR

# The installed program, its data from the prefix.
"$P/bin/dem3d" roughness --json >"$work/cli.json"
want=$("$python" -c "import json,sys; r=json.load(open(sys.argv[1])); print(repr(r['Ra']), r['thresholds']['source'])" "$work/cli.json")
case "$want" in *"$P/share/base_roughness_dem/slip_thresholds.json"*) ;; *) fail "dem3d read its data elsewhere: $want";; esac
"$P/bin/dem3d" chute --set 4 --print-config >/dev/null || fail "the installed dem3d finds no preset"

# The installed C++ example (docs/api.md), built with find_package against the prefix.
EX=$P/share/base_roughness_dem/examples/cpp
cmake -S "$EX" -B "$work/example" -DCMAKE_PREFIX_PATH="$P" >"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; fail "find_package(base_roughness_dem) failed"; }
cmake --build "$work/example" >>"$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "the installed example did not build"; }
LD_LIBRARY_PATH="$P/lib" "$work/example/base_roughness_example" >"$work/example.out" 2>&1 ||
  { cat "$work/example.out"; fail "the installed example failed"; }
# Its data from the prefix, found beside the installed library (not the source tree, which may be gone).
grep -qx "thresholds: $P/share/base_roughness_dem/slip_thresholds.json" "$work/example.out" ||
  fail "the example read its data elsewhere: $(head -n 1 "$work/example.out")"
# Its R_a of the installed example base is dem3d's.
"$P/bin/dem3d" roughness --base "$P/share/base_roughness_dem/examples/hex_dense_streamwise.csv" --phi 1 --json >"$work/hex.json"
"$python" - "$work/example.out" "$work/hex.json" <<'PY' || fail "the example's R_a differs from dem3d's: $(cat "$work/example.out")"
import json, re, sys
out = open(sys.argv[1]).read()
ra = float(re.search(r"^file: .*: R_a = ([0-9.]+)", out, re.M).group(1))
assert abs(ra - json.load(open(sys.argv[2]))["Ra"]) < 1e-4, (ra, out)
assert re.search(r"^generated: .*: R_a = 1\.0000, non-slip$", out, re.M), out
assert re.search(r"^chute: \d+ flow particles, .*v_xb/v_xs = ", out, re.M), out
PY

# The same example with pkg-config.
PKG_CONFIG_PATH="$P/lib/pkgconfig" c++ "$EX/base_roughness_example.cpp" -o "$work/pc" \
  $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs base_roughness_dem) || fail "pkg-config build failed"
LD_LIBRARY_PATH="$P/lib" "$work/pc" | head -n 3 >"$work/pc.out" && [ "$(cat "$work/pc.out")" = "$(head -n 3 "$work/example.out")" ] ||
  fail "the pkg-config build differs"

# The installed Python module, with the prefix as its only path.
cd "$work"
PYTHONPATH="$P/$pydir" "$python" -c "
import sys, base_roughness as br
assert br.__file__.startswith('$P/'), br.__file__
assert br.data_directory() == '$P/share/base_roughness_dem', br.data_directory()
b = br.generate_base('hex', 1.0, eps=0.3)
r = b.roughness(1.0)
assert abs(r.Ra - b.report['Ra']) < 1e-12
print('python', br.__version__, r.Ra)
" || fail "the installed Python module failed"
echo "install_test: installed, moved and used: dem3d, the C++ example (find_package, pkg-config), Python"
