#!/usr/bin/env bash
# The README's second command: install what is missing, build if needed, and run
# the whole test suite through ctest. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install-dependencies.sh"
"$top/scripts/build.sh"
cd "$top/build"
ctest --output-on-failure -j2 "$@"
