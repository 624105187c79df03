#!/usr/bin/env bash
# The README's first command: install what is missing, build, run the main job
# on its built-in default scene. Results go to ./output.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install-dependencies.sh"
"$top/scripts/build.sh"
cd "$top"
# The main job: the meshblend program on its built-in default scene, the
# hybrid vs pure FEM vs EFG-Nitsche on the gmsh plate with a hole (u =
# sin(pi x) cos(pi y) + x y), four levels, convergence and side-by-side
# tables on stdout; summary.json, convergence.csv and VTU/PVD in ./output.
"$top/build/meshblend"
