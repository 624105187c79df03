#!/usr/bin/env bash
# The README's first command: install what is missing, build, run the main job
# on its built-in default scene. Results go to ./output.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install-dependencies.sh"
"$top/scripts/build.sh"
cd "$top"
"$top/build/examples/sph_vs_mls" --output "$top/output"
