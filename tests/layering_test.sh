#!/usr/bin/env bash
# The folders of core/ are layers: a file may include only its own folder and
# the folders below it (the table below, from the bottom up). An include that
# runs back up fails this test, naming the file and the line.
# CMake builds one library per folder, linked the same way (CMakeLists.txt).
# usage: layering_test.sh SOURCE_DIR
set -uo pipefail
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
