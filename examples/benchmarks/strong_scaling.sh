#!/usr/bin/env bash
# Strong scaling of a meshblend scene over MPI ranks: runs it once per rank
# count and writes, per method, the seconds of every phase on the finest
# level, the speed-up over the first rank count and the parallel efficiency.
#
# usage: strong_scaling.sh MESHBLEND SCENE OUT.csv "RANKS..." [options...]
#   e.g. strong_scaling.sh build/meshblend examples/scenes/hybrid_q1_square.prm \
#          output/strong_scaling.csv "1 2"
# On a cluster give the rank counts the allocation has ("1 2 4 8 16") and,
# if the MPI launcher is not mpirun, set MPIRUN (e.g. MPIRUN="srun").
# Threads: one per rank unless DEAL_II_NUM_THREADS says otherwise, so that
# the ranks alone are measured.
set -u
meshblend=$1
scene=$2
table=$3
ranks=$4
shift 4
launcher=${MPIRUN:-mpirun --allow-run-as-root --oversubscribe}
export DEAL_II_NUM_THREADS=${DEAL_II_NUM_THREADS:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
phases="space setup vci assembly preconditioner solve errors total"
{
  printf "ranks,threads_per_rank,method,dofs"
  for p in $phases; do printf ",seconds_%s" "$p"; done
  printf ",speedup,efficiency\n"
} > "$work/table.csv"
first=""
for n in $ranks; do
  out="$work/run_$n"
  if ! $launcher -np "$n" "$meshblend" "$scene" --quiet --output "$out" \
       --set "Output/VTU=false" "$@" > "$work/log_$n" 2>&1; then
    echo "strong_scaling: the run on $n ranks failed:" >&2
    cat "$work/log_$n" >&2
    exit 1
  fi
  [ -z "$first" ] && first=$n
  # The finest level of every method: the last row per method.
  awk -F, -v n="$n" -v t="$DEAL_II_NUM_THREADS" -v phases="$phases" -v first="$first" \
      -v base="$work/base.csv" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { last[$1] = $0 }
    END {
      np = split(phases, ph, " ")
      if (n != first) while ((getline line < base) > 0) { split(line, b, ","); t1[b[1]] = b[2] }
      for (m in last) {
        split(last[m], f, ",")
        row = n "," t "," m "," f[col["dofs"]]
        for (k = 1; k <= np; ++k) row = row "," f[col["seconds_" ph[k]]]
        total = f[col["seconds_total"]]
        if (n == first) { print m "," total > base; s = 1 }
        else s = (total > 0 ? t1[m] / total : 0)
        print row "," s "," s * first / n
      }
    }' "$out/convergence.csv" >> "$work/table.csv"
done
mkdir -p "$(dirname "$table")"
mv "$work/table.csv" "$table"
cat "$table"
