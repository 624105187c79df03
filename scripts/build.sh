#!/usr/bin/env bash
# Configures (once) and builds meshblend in ./build with two parallel jobs.
# BUILD_TYPE=Debug scripts/build.sh builds a Debug tree in ./build-debug instead.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build_type=${BUILD_TYPE:-Release}
build_dir="$top/build"
[ "$build_type" = Release ] || build_dir="$top/build-$(echo "$build_type" | tr A-Z a-z)"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type"
fi
cmake --build "$build_dir" -j2
