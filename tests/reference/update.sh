#!/usr/bin/env bash
# Rewrites every stored reference of cases.txt from a build's meshblend:
# only when a change is meant to alter the numbers (say why in the commit).
# usage: tests/reference/update.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
grep -v '^#' "$here/cases.txt" | grep '|' | while IFS= read -r line; do
  IFS='|' read -ra fields <<< "$line"
  name=$(echo "${fields[0]}" | xargs)
  scene=$(echo "${fields[1]}" | xargs)
  [ "$scene" = default ] || scene="$here/../../examples/scenes/$scene"
  sets=()
  for ((i = 2; i < ${#fields[@]}; ++i)); do
    value=$(echo "${fields[$i]}" | xargs)
    [ -z "$value" ] || sets+=(--set "$value")
  done
  python3 "$here/compare_reference.py" --update "$build/meshblend" \
    "$here/$name" "$build/tests/reference/$name" "$scene" "${sets[@]}"
done
