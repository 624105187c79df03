#!/usr/bin/env bash
# Runs FEM Q1 and EFG-Nitsche degree 1 on NP ranks and checks, on every
# level of summary.json, the DoF distribution: the owned DoFs of the ranks
# add up to all DoFs, every rank holds meshfree ghosts (supports reach
# across the interface from both sides; an FE node on it is owned by one of
# the two ranks, which then holds no ghosts), and the meshfree ghost layer
# (as wide as the supports, 2.5 cells) is more than twice FEM's (one cell).
# usage: mpi_ghost_layer.sh MESHBLEND SCENE DIR NP
set -u
meshblend=$1
scene=$2
directory=$3
np=$4
rm -rf "$directory"
if ! mpirun --allow-run-as-root --oversubscribe -np "$np" "$meshblend" \
     "$scene" --quiet --output "$directory" \
     --set "Method/Compare=fem:1, efg-nitsche:1" --set "Method/FE band width=0" \
     --set Output/VTU=false \
     --set "Expectations/L2 rate=-1" --set "Expectations/H1 rate=-1" \
     > "$directory.log" 2>&1; then
  echo "mpi_ghost_layer: the run on $np ranks failed:" >&2
  cat "$directory.log" >&2
  exit 1
fi
awk '
  /"base":/ { method = $0; sub(/.*"base": "/, "", method); sub(/".*/, "", method) }
  /"total":/ { total = $0; sub(/.*"total": /, "", total); sub(/[^0-9].*/, "", total) }
  /"ranks":/ {
    line = $0
    owned = line; sub(/.*"owned_dofs": \[/, "", owned); sub(/\].*/, "", owned)
    ghost = line; sub(/.*"ghost_dofs": \[/, "", ghost); sub(/\].*/, "", ghost)
    n = split(owned, o, ", "); split(ghost, g, ", ")
    sum = 0; ghosts = 0
    for (k = 1; k <= n; ++k) {
      sum += o[k]; ghosts += g[k]
      if (method == "efg-nitsche" && g[k] <= 0) { printf "FAIL %s: rank %d holds no ghosts\n", method, k - 1; bad = 1 }
    }
    if (sum != total) { printf "FAIL %s: owned DoFs add up to %d, not %d\n", method, sum, total; bad = 1 }
    ++level[method]; layer[method, level[method]] = ghosts; ++rows
  }
  END {
    if (rows == 0) { print "FAIL: no ranks in summary.json"; exit 1 }
    for (l = 1; l <= level["fem"]; ++l) {
      printf "level %d: ghosts fem %d, efg %d\n", l, layer["fem", l], layer["efg-nitsche", l]
      if (layer["efg-nitsche", l] <= 2 * layer["fem", l]) { print "FAIL: the meshfree ghost layer is not wider"; bad = 1 }
    }
    exit bad
  }' "$directory/summary.json"
