#!/usr/bin/env bash
# The README's first command: install what is missing, build, run the main job
# on its built-in default scene. Results go to ./output/compare.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install-dependencies.sh"
"$top/scripts/build.sh"
cd "$top"
# The main job: hybrid vs pure FEM vs EFG-Nitsche on the gmsh plate with a
# hole (u = sin(pi x) cos(pi y) + xy), four levels, side-by-side table, VTU
# of each method's finest level in ./output/compare.
"$top/build/examples/diffusion_convergence" --case plate \
  --compare fem,efg-nitsche,hybrid --levels 4 \
  --mesh-dir "$top/build/meshes" --output "$top/output/compare"
