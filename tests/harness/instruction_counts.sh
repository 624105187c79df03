#!/usr/bin/env bash
# Instruction counts (valgrind's callgrind: Ir, independent of the machine's
# load up to the compiler and the instruction set the build chose) of the
# shape-function kernel and of assembly, so that a
# regression shows without wall-clock noise. Writes CSV rows
#   what,function,instructions,per_unit,unit
# to OUT_CSV and fails only if a count is missing (never on its size).
# usage: instruction_counts.sh OUT_CSV THROUGHPUT_PROGRAM MESHBLEND SCENE
set -u
out=$1
throughput=$2
meshblend=$3
scene=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v valgrind > /dev/null || { echo "valgrind is not installed (scripts/install-dependencies.sh installs it)" >&2; exit 1; }

count() { # callgrind file, function pattern -> inclusive Ir of the first
          # (largest) line naming the function
  callgrind_annotate --inclusive=yes "$1" 2>/dev/null |
    grep -E "$2" | head -1 | awk '{gsub(",", "", $1); printf "%.0f", $1}'
}

valgrind --tool=callgrind --callgrind-out-file="$work/kernel.out" \
  "$throughput" --cells 8 --repeats 1 --csv "$work/throughput.csv" > "$work/kernel.log" 2>&1 ||
  { cat "$work/kernel.log"; exit 1; }
valgrind --tool=callgrind --callgrind-out-file="$work/assembly.out" \
  "$meshblend" "$scene" --quiet --output "$work/scene" > "$work/assembly.log" 2>&1 ||
  { cat "$work/assembly.log"; exit 1; }

# Point x neighbour pairs of the kernel run (its CSV), for a per-pair count.
pairs=$(awk -F, 'NR > 1 { s += $5 } END { printf "%.0f", s }' "$work/throughput.csv")
reinit2=$(count "$work/kernel.out" "ShapeFunctionEvaluator<2>::reinit\(")
reinit3=$(count "$work/kernel.out" "ShapeFunctionEvaluator<3>::reinit\(")
reinit=$((reinit2 + reinit3))
assembly=$(count "$work/assembly.out" "DiffusionProblem<2>::assemble_system\(\)")
total=$(count "$work/assembly.out" "PROGRAM TOTALS")
for v in "$pairs" "$reinit" "$assembly" "$total"; do
  if [ -z "$v" ] || [ "$v" = 0 ]; then
    echo "instruction_counts: a count is missing (pairs '$pairs', reinit '$reinit', assembly '$assembly', total '$total')" >&2
    exit 1
  fi
done
mkdir -p "$(dirname "$out")"
{
  echo "what,function,instructions,per_unit,unit"
  echo "shape functions (2D+3D, degree 1+2, 8 cells),ShapeFunctionEvaluator<2 and 3>::reinit,$reinit,$(awk -v a="$reinit" -v b="$pairs" 'BEGIN { printf "%.1f", a / b }'),point x neighbour pair (all four runs)"
  echo "assembly ($(basename "$scene")),DiffusionProblem<2>::assemble_system,$assembly,,"
  echo "whole run ($(basename "$scene")),program total,$total,,"
} > "$out"
cat "$out"
