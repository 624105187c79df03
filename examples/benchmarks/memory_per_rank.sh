#!/usr/bin/env bash
# Peak resident memory of every MPI rank of a meshblend scene, once per rank
# count: what each process holds, not how fast it runs (oversubscribed rank
# counts are fine). Writes one row per rank and, per rank count, the largest
# rank against the single-rank run.
#
# usage: memory_per_rank.sh MESHBLEND SCENE OUT.csv "RANKS..." [options...]
#   e.g. memory_per_rank.sh build/meshblend examples/scenes/benchmarks/strong_scaling.prm \
#          output/memory_per_rank.csv "1 2 4" --set "Mesh/Initial refinement=8" \
#          --set Mesh/Refinements=1
# Needs GNU time (/usr/bin/time). On a cluster set MPIRUN (e.g. MPIRUN="srun").
# The runs' outputs are removed unless MEMORY_RUNS names a directory to keep
# them in (MEMORY_RUNS/run_N: convergence.csv with the phase times,
# summary.json).
set -u
meshblend=$1
scene=$2
table=$3
ranks=$4
shift 4
launcher=${MPIRUN:-mpirun --allow-run-as-root --oversubscribe}
export DEAL_II_NUM_THREADS=${DEAL_II_NUM_THREADS:-1}
[ -x /usr/bin/time ] || { echo "memory_per_rank: needs /usr/bin/time (apt install time)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "ranks,rank,dofs,peak_rss_mib,largest_rank_over_single_rank" > "$work/table.csv"
single=""
for n in $ranks; do
  out="${MEMORY_RUNS:-$work}/run_$n"
  # Each rank measures itself; OMPI_COMM_WORLD_RANK (Open MPI) or
  # PMI_RANK (MPICH, srun) names its file.
  if ! $launcher -np "$n" sh -c '/usr/bin/time -f %M -o "$0.${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}" "$@"' \
       "$work/rss_$n" "$meshblend" "$scene" --quiet --output "$out" \
       --set "Output/VTU=false" "$@" > "$work/log_$n" 2>&1; then
    echo "memory_per_rank: the run on $n ranks failed:" >&2
    cat "$work/log_$n" >&2
    exit 1
  fi
  dofs=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next } { d = $c["dofs"] } END { print d }' "$out/convergence.csv")
  largest=0
  for ((r = 0; r < n; ++r)); do
    kib=$(tail -1 "$work/rss_$n.$r")
    mib=$(awk -v k="$kib" 'BEGIN { printf "%.1f", k / 1024 }')
    largest=$(awk -v a="$largest" -v b="$mib" 'BEGIN { print (b > a ? b : a) }')
    echo "$n,$r,$dofs,$mib," >> "$work/table.csv"
  done
  [ -z "$single" ] && single=$largest
  ratio=$(awk -v a="$largest" -v s="$single" 'BEGIN { printf "%.3f", a / s }')
  echo "$n,max,$dofs,$largest,$ratio" >> "$work/table.csv"
done
mkdir -p "$(dirname "$table")"
mv "$work/table.csv" "$table"
cat "$table"
