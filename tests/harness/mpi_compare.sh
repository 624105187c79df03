#!/usr/bin/env bash
# Runs a scene serially and on NP MPI ranks and compares the errors of every
# method and level from convergence.csv (the columns l2, h1, boundary_max,
# energy_drift and dt_critical that the table has: steady scenes have the
# first three, wave scenes the last three): they must agree to the relative
# tolerance TOL. A steady scene's errors may also differ by a tenth of TOL
# on the scale of the solution: |e_serial - e_parallel| <= TOL |e_serial| +
# TOL/10 |u_h|, with |u_h| in the norm of the column (solution_l2 for l2
# and boundary_max, solution_h1 for h1). Two runs whose systems differ by
# round-off (the summation order of each rank's rows) have solutions that
# differ by about cond(A) 1e-16 of |u_h|, so an error 1e-4 of |u_h| differs
# by cond(A) 1e-12 of itself: measured up to 7.5e-9 of the error with the
# direct solver (FEM Q1 on the contrast band, on the shared mesh as on the
# distributed one) and at most 2.5e-12 of |u_h| in any case. TOL/10 is
# 1e-11 with the direct solver (cond(A) 1e-16 for condition numbers to
# 1e5) and 1e-7 with CG + AMG at TOL = 1e-6 (its relative residual 1e-12
# times the same condition). Other values that are at round-off in both
# runs (below 1e-10: the exactness cases) agree by definition; their
# digits are noise. A NaN in either run fails. Also compares probe_stress_error where the scene has
# probes, and checks that the parallel run wrote a summary.json.
# With MESH (shared or distributed) the parallel run must report that mesh
# for every level in summary.json (ranks.mesh).
# With --vtu both runs write VTU, and the fields of every serial file (each
# level's u_h, error and stresses, and the particles) must agree with the
# parallel run's pieces (vtu_fields.py, to 1e-6: deal.II writes Float32).
# usage: mpi_compare.sh MESHBLEND SCENE DIR NP TOL [--mesh MESH] [meshblend options, and --vtu anywhere among them...]
set -u
meshblend=$1
scene=$2
directory=$3
np=$4
tolerance=$5
shift 5
mesh=
if [ "${1:-}" = --mesh ]; then
  mesh=$2
  shift 2
fi
vtu=
options=()
for option in "$@"; do
  if [ "$option" = --vtu ]; then
    vtu=yes
    options+=(--set Output/VTU=true)
  else
    options+=("$option")
  fi
done
# Every double exactly: at the tables' 8 digits a value next to a rounding
# boundary flips its last digit (2.8e-8 relative) between two runs that
# differ by round-off.
options+=(--set "Output/CSV digits=17")
set -- "${options[@]}"
rm -rf "$directory/serial" "$directory/parallel"
mkdir -p "$directory"
if ! "$meshblend" "$scene" --quiet --output "$directory/serial" "$@" \
     > "$directory/serial.log" 2>&1; then
  echo "mpi_compare: the serial run failed:" >&2
  cat "$directory/serial.log" >&2
  exit 1
fi
if ! mpirun --allow-run-as-root --oversubscribe -np "$np" \
     "$meshblend" "$scene" --quiet --output "$directory/parallel" "$@" \
     > "$directory/parallel.log" 2>&1; then
  echo "mpi_compare: the run on $np ranks failed:" >&2
  cat "$directory/parallel.log" >&2
  exit 1
fi
if [ ! -s "$directory/parallel/summary.json" ]; then
  echo "mpi_compare: the run on $np ranks wrote no summary.json" >&2
  exit 1
fi
if [ -n "$mesh" ]; then
  levels=$(grep -c '"ranks": {' "$directory/parallel/summary.json")
  on_mesh=$(grep -c "\"ranks\": {\"mesh\": \"$mesh\"" "$directory/parallel/summary.json")
  if [ "$levels" = 0 ] || [ "$levels" != "$on_mesh" ]; then
    echo "mpi_compare: $on_mesh of $levels levels ran on a $mesh mesh (summary.json, ranks.mesh)" >&2
    exit 1
  fi
fi
awk -F, -v tol="$tolerance" -v np="$np" '
  function abs(x) { return x < 0 ? -x : x }
  FNR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  NR == FNR {
    key = $1 "," $2 "," $4
    for (c in wanted) if (c in col) serial[key, c] = $col[c]
    for (c in scale_of) if (scale_of[c] in col) scale[key, c] = $col[scale_of[c]]
    next
  }
  {
    key = $1 "," $2 "," $4; ++rows
    for (c in wanted) {
      if (!(c in col)) continue
      ++compared
      s = serial[key, c]; p = $col[c]
      if (s == "") { print "FAIL " key ": no serial row"; bad = 1; continue }
      if (s "" == "nan" && p "" == "nan") continue
      if (s != s || p != p || s "" ~ /nan/ || p "" ~ /nan/) { printf "FAIL %s %s: serial %s, %d ranks %s\n", key, c, s, np, p; bad = 1; continue }
      u = ((key, c) in scale) ? abs(scale[key, c]) : 0
      if (u == 0 && abs(s) < 1e-10 && abs(p) < 1e-10) { ++roundoff; continue }
      allowed = tol * abs(s) + tol / 10 * u
      if (allowed == 0) allowed = 1e-300
      # d: the difference over the reference the tolerance scales
      d = abs(s - p) / (allowed / tol)
      if (d > worst) worst = d
      if (!(d <= tol)) { printf "FAIL %s %s: serial %s, %d ranks %s (%.2e of |e| + |u_h|/10)\n", key, c, s, np, p, d; bad = 1 }
    }
  }
  BEGIN {
    wanted["l2"]; wanted["h1"]; wanted["boundary_max"]; wanted["energy_drift"]; wanted["dt_critical"]; wanted["probe_stress_error"]
    scale_of["l2"] = "solution_l2"; scale_of["boundary_max"] = "solution_l2"; scale_of["h1"] = "solution_h1"
  }
  END {
    if (rows == 0 || compared == 0) { print "FAIL: no rows compared"; exit 1 }
    printf "mpi_compare: %d rows, largest difference %.2e of |e| + |u_h|/10 (tolerance %s); %d values at round-off in both\n", rows, worst, tol, roundoff
    exit bad
  }' "$directory/serial/convergence.csv" "$directory/parallel/convergence.csv" || exit 1
if [ -n "$vtu" ]; then
  files=0
  for serial in "$directory"/serial/*.vtu; do
    [ -e "$serial" ] || break
    stem=$(basename "$serial" .vtu)
    parallel="$directory/parallel/$stem.pvtu"
    [ -e "$parallel" ] || parallel="$directory/parallel/$stem.vtu"
    if [ ! -e "$parallel" ]; then
      echo "mpi_compare: the run on $np ranks wrote no $stem.pvtu or $stem.vtu" >&2
      exit 1
    fi
    echo -n "$stem: "
    python3 "$(dirname "$0")/vtu_fields.py" "$serial" "$parallel" 1e-6 || exit 1
    files=$((files + 1))
  done
  if [ "$files" = 0 ]; then
    echo "mpi_compare: the serial run wrote no VTU file" >&2
    exit 1
  fi
fi
