#!/usr/bin/env bash
# Round-trip benchmark at full size: picked micro-parameters (data/benchmark/roundtrip_picked.yaml)
# -> their macro properties on the verification packings (rockdem verify) -> a target made of
# those -> rockdem calibrate (fitting packings 1-3, verification on the same fresh packings
# 1001-1003) -> the recovered parameters must reproduce the properties within tolerance.
# usage: scripts/roundtrip-benchmark.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [THREADS]
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/roundtrip}
threads=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
"$rockdem" verify "$root/data/benchmark/roundtrip_picked.yaml" -o "$out/truth.yaml" \
  --threads "$threads" || true   # exit 3 only says the placeholder target is not met
# The achieved block's lines read "  E: {mean: 21234.5 MPa, std: ...}".
mean() { awk -v k="$1:" '$1 == k { sub(/.*mean: /, ""); sub(/,.*/, ""); print; exit }' "$out/truth.yaml"; }
cat > "$out/target.yaml" <<YAML
# Made by scripts/roundtrip-benchmark.sh from $out/truth.yaml
rock: roundtrip
target: {E: $(mean E), nu: $(mean nu), sigma_c: $(mean sigma_c), sigma_t: $(mean sigma_t)}
density: 2600 kg/m^3
radius: 1.785714286 mm
YAML
cat "$out/target.yaml"
"$rockdem" calibrate "$out/target.yaml" -o "$out/params.yaml" --threads "$threads"
