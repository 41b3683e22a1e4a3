#!/usr/bin/env bash
# The folders of core/ are layers: a file may include only its own folder and
# the folders below it (the table below, from the bottom up). An include that
# runs back up fails this test, naming the file and the line.
# CMake builds one library per folder, linked the same way (CMakeLists.txt).
# With BUILD_DIR, the libraries are checked instead: every link between two
# layer libraries of CMake's own graph (cmake --graphviz) goes down.
# usage: layering_test.sh SOURCE_DIR [BUILD_DIR]
set -uo pipefail
if [ $# -ge 2 ]; then
  declare -A rank=([dem_common]=0 [dem_geometry]=1 [dem_dim2]=2 [dem_dim3]=2 [dem_engine]=2
                   [dem_roughness]=3 [dem_bases]=4 [dem_io]=5 [dem_chute]=6)
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  (cd "$tmp" && cmake --graphviz=graph.dot "$2" > /dev/null) || { echo "layering: cmake --graphviz failed"; exit 1; }
  bad=0 links=0
  while read -r from to; do
    [ -n "${rank[$from]:-}" ] && [ -n "${rank[$to]:-}" ] || continue
    links=$((links + 1))
    if [ "${rank[$to]}" -ge "${rank[$from]}" ]; then
      echo "layering: $from links $to, a layer not below it"
      bad=$((bad + 1))
    fi
  done < <(sed -nE 's|.*// ([A-Za-z0-9_:]+) -> ([A-Za-z0-9_:]+)$|\1 \2|p' "$tmp/graph.dot")
  echo "layering: $links links between layer libraries checked, $bad running back up"
  [ $links -ge 8 ] || { echo "layering: expected the layer libraries in the graph"; exit 1; }
  [ $bad -eq 0 ]
  exit
fi
cd "$1"
declare -A allowed=(
  [common]=""
  [geometry]="common"
  [engine]="common geometry"
  [roughness]="common geometry"
  [bases]="common geometry engine roughness"
  [io]="common geometry engine roughness bases"
  [chute]="common geometry engine roughness bases io"
  [dim2]="common geometry roughness"
  [dim3]="common geometry roughness"
)
bad=0
checked=0
for layer in "${!allowed[@]}"; do
  dir=core/$layer
  [ "$layer" = dim2 ] || [ "$layer" = dim3 ] && dir=$layer
  while IFS= read -r hit; do
    file=${hit%%:*}; rest=${hit#*:}; line=${rest%%:*}
    target=$(echo "$rest" | sed -E 's/.*#include "core\/([^"]*)".*/\1/')
    folder=${target%%/*}
    checked=$((checked + 1))
    [ "$folder" = "$layer" ] && continue
    ok=0
    for a in ${allowed[$layer]}; do
      [ "$a" = "$folder" ] || [ "$a" = "$target" ] && ok=1
    done
    if [ $ok -eq 0 ]; then
      echo "layering: $file:$line includes core/$target: $layer/ may include only ${allowed[$layer]:-nothing outside itself}"
      bad=$((bad + 1))
    fi
  done < <(grep -rn '#include "core/' "$dir" --include=*.hpp --include=*.cpp)
done
echo "layering: $checked includes checked, $bad running back up"
[ $bad -eq 0 ]
