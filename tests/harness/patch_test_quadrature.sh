#!/usr/bin/env bash
# Records the error of a patch-test scene against the number of Gauss points
# per direction, without and with VCI, into DIR/patch_test_quadrature.csv.
# Fails unless VCI meets the patch test (finest L2 error <= 1e-10) at every
# order and the plain Gauss rule misses it (> 1e-10) at every order, which
# is what VCI is for.
# usage: patch_test_quadrature.sh MESHBLEND SCENE DIR "ORDERS"
set -u
meshblend=$1
scene=$2
directory=$3
orders=$4
mkdir -p "$directory"
table="$directory/patch_test_quadrature.csv"
: > "$table.tmp"
status=0
for q in $orders; do
  for vci in false true; do
    out="$directory/q${q}_vci_${vci}"
    if ! "$meshblend" "$scene" --quiet --output "$out" \
         --set "Method/VCI=$vci" --set "Method/Quadrature points=$q" \
         --set "Expectations/Max L2 error=-1" \
         --set "Expectations/Max H1 error=-1" > "$out.log" 2>&1; then
      echo "patch_test_quadrature: the run with $q points, VCI $vci failed:" >&2
      cat "$out.log" >&2
      exit 1
    fi
    # The finest level of every method: the last row per method.
    awk -F, -v q="$q" -v vci="$vci" '
      NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
      { last[$1] = $col["dofs"] "," $col["l2"] "," $col["h1"] }
      END { for (m in last) print m "," q "," vci "," last[m] }' \
      "$out/convergence.csv" >> "$table.tmp"
  done
done
{
  echo "method,quadrature_points,vci,dofs,l2,h1"
  sort -t, -k1,1 -k3,3 -k2,2n "$table.tmp"
} > "$table" && rm -f "$table.tmp"
cat "$table"
while IFS=, read -r method q vci dofs l2 h1; do
  [ "$method" = method ] && continue
  if [ "$vci" = true ]; then
    if ! awk -v e="$l2" 'BEGIN { exit !(e <= 1e-10) }'; then
      echo "FAIL $method, $q points, VCI: L2 error $l2 > 1e-10" >&2
      status=1
    fi
  elif ! awk -v e="$l2" 'BEGIN { exit !(e > 1e-10) }'; then
    echo "FAIL $method, $q points, no VCI: L2 error $l2 <= 1e-10;" \
         "the plain rule should not pass a quadratic patch test" >&2
    status=1
  fi
done < "$table"
[ "$status" -eq 0 ] && echo "patch_test_quadrature: VCI exact at every order, plain Gauss not"
exit "$status"
