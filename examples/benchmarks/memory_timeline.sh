#!/usr/bin/env bash
# Resident memory of one meshblend run over time: where in a run the memory
# goes (mesh and space, the sparsity pattern, the matrix, the AMG set-up),
# which the peak that memory_per_rank.sh records does not say. Samples
# VmRSS from /proc every PERIOD seconds (default 0.25) and writes
# seconds,rss_mib; the run's own convergence.csv gives the phase times to
# set beside it.
#
# usage: memory_timeline.sh MESHBLEND SCENE OUT.csv [options...]
#   e.g. memory_timeline.sh build/meshblend examples/scenes/benchmarks/amg_scaling.prm \
#          output/memory_timeline.csv --set "Mesh/Initial refinement=6" --set Mesh/Refinements=1
# One process (its memory, not the ranks'); the run's outputs go to a
# temporary directory unless MEMORY_RUNS names one.
set -u
meshblend=$1
scene=$2
table=$3
shift 3
period=${PERIOD:-0.25}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="${MEMORY_RUNS:-$work}/run"
"$meshblend" "$scene" --quiet --output "$out" --set "Output/VTU=false" "$@" \
  > "$work/log" 2>&1 &
pid=$!
start=$(date +%s.%N)
echo "seconds,rss_mib" > "$work/table.csv"
while kill -0 "$pid" 2> /dev/null; do
  kib=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2> /dev/null)
  now=$(date +%s.%N)
  [ -n "$kib" ] && awk -v t="$now" -v s="$start" -v k="$kib" \
    'BEGIN { printf "%.2f,%.1f\n", t - s, k / 1024 }' >> "$work/table.csv"
  sleep "$period"
done
if ! wait "$pid"; then
  echo "memory_timeline: the run failed:" >&2
  cat "$work/log" >&2
  exit 1
fi
mkdir -p "$(dirname "$table")"
mv "$work/table.csv" "$table"
awk -F, 'NR > 1 && $2 > m { m = $2; t = $1 } END { printf "peak %.1f MiB at %.2f s\n", m, t }' "$table"
