#!/usr/bin/env bash
# The linear solvers on one scene: runs it once per setting and writes, per
# method and level, the DoFs, the solver, its iterations and the seconds of
# the preconditioner (AMG set-up or factorisation) and of the solve, so that
# AMG smoother sweeps and direct solvers are compared on the same matrices.
#
# usage: solver_settings.sh MESHBLEND SCENE OUT.csv "SETTING;SETTING..." [options...]
#   a SETTING is a comma-free list of --set overrides joined by '&', e.g.
#   "Solver/AMG smoother sweeps=2;Solver/AMG smoother sweeps=6"
#   "Solver/Type=direct&Solver/Direct solver=klu;Solver/Type=direct"
# Extra options (e.g. --set "Mesh/Refinements=2") go to every run.
set -u
meshblend=$1
scene=$2
table=$3
settings=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "setting,method,level,dofs,solver,iterations,seconds_preconditioner,seconds_solve,l2" > "$work/table.csv"
IFS=';' read -r -a runs <<< "$settings"
for run in "${runs[@]}"; do
  args=()
  IFS='&' read -r -a overrides <<< "$run"
  for o in "${overrides[@]}"; do args+=(--set "$o"); done
  out="$work/run"
  rm -rf "$out"
  if ! "$meshblend" "$scene" "${args[@]}" "$@" --quiet --output "$out" > "$work/log" 2>&1; then
    echo "solver_settings: the run with '$run' failed:" >&2
    cat "$work/log" >&2
    exit 1
  fi
  awk -F, -v s="$run" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { printf "\"%s\",%s,%s,%s,%s,%s,%s,%s,%s\n", s, $col["method"], $col["level"], $col["dofs"],
        $col["solver"], $col["iterations"], $col["seconds_preconditioner"], $col["seconds_solve"], $col["l2"] }' \
    "$out/convergence.csv" >> "$work/table.csv" || exit 1
done
mkdir -p "$(dirname "$table")"
mv "$work/table.csv" "$table"
echo "wrote $table"
