#!/usr/bin/env bash
# Runs the sandstone case: UCS and Brazilian with the seed paper's micro-parameters, then
# prints the macro properties next to the paper's laboratory values.
# usage: run.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER]
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/sandstone}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
"$rockdem" ucs "$here/ucs.yaml" -o "$out/ucs.yaml"
"$rockdem" brazilian "$here/brazilian.yaml" -o "$out/brazilian.yaml"
value() { awk -v k="$2:" '$1 == k { print $2; exit }' "$1"; }
E=$(value "$out/ucs.yaml" E)
nu=$(value "$out/ucs.yaml" nu)
sc=$(value "$out/ucs.yaml" sigma_c)
st=$(value "$out/brazilian.yaml" sigma_t)
echo
echo "sandstone, the paper's micro-parameters (k_n 5.4e6 N/m, k_T 2.16e6 N/m, R_n = R_T = 86 N), r = 0.6 mm"
awk -v E="$E" -v nu="$nu" -v sc="$sc" -v st="$st" 'BEGIN {
  printf "%-10s %12s %14s\n", "property", "rockdem", "paper (lab)"
  printf "%-10s %12.0f %14.0f MPa\n", "E", E / 1e6, 18690
  printf "%-10s %12.3f %14.2f\n", "nu", nu, 0.23
  printf "%-10s %12.1f %14.0f MPa\n", "sigma_c", sc / 1e6, 127
  printf "%-10s %12.1f %14.0f MPa\n", "sigma_t", st / 1e6, 12
}'
echo "results in $out: RESULT YAML, curves (CSV, PNG), bond breaks, particle states (HDF5 + XDMF)"
