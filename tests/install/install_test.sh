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

# A consumer with find_package.
mkdir "$work/consumer"
cp "$src/tests/install/consumer.cpp" "$work/consumer/"
cp "$src/tests/install/CMakeLists.txt.in" "$work/consumer/CMakeLists.txt"
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$P" >"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; fail "find_package(base_roughness_dem) failed"; }
cmake --build "$work/consumer/build" >>"$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "the consumer did not build"; }
got=$(LD_LIBRARY_PATH="$P/lib" "$work/consumer/build/consumer")
ra=$(echo "$got" | cut -d' ' -f1)
# Its data from the prefix, found beside the installed library (not the source tree, which may be gone).
case "$got" in *" $P/share/base_roughness_dem/slip_thresholds.json") ;; *) fail "the consumer read its data elsewhere: $got";; esac
"$python" -c "import sys; a,b=float(sys.argv[1]),float(sys.argv[2]); sys.exit(0 if abs(a-b) <= 1e-12*abs(b) else 1)" \
  "$ra" "$(echo "$want" | cut -d' ' -f1)" || fail "consumer R_a $got differs from dem3d's $want"

# The same consumer with pkg-config.
PKG_CONFIG_PATH="$P/lib/pkgconfig" c++ "$work/consumer/consumer.cpp" -o "$work/consumer/pc" \
  $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs base_roughness_dem) || fail "pkg-config build failed"
[ "$(LD_LIBRARY_PATH="$P/lib" "$work/consumer/pc")" = "$got" ] || fail "the pkg-config consumer differs"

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
echo "install_test: installed, moved and used: dem3d, find_package, pkg-config, Python"
