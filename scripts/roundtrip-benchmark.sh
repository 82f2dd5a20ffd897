#!/usr/bin/env bash
# Round-trip benchmark at full size: picked micro-parameters (data/benchmark/roundtrip_picked.yaml)
# -> their macro properties on the verification packings (rockdem verify) -> a target made of
# those -> rockdem calibrate (fitting packings 1-N, verification on the same fresh packings
# 1001-(1000+N)) -> the recovered parameters must reproduce the properties within tolerance.
# Since stop 43 the truth, the fit and the verification use PACKINGS packings each (default 8:
# seeds 1-8, verification and truth 1001-1008): with the default three the verification
# cannot resolve the 3 % tolerance on sigma_c (docs/calibration.md, "Verification noise").
# Ends with scripts/roundtrip-paired.py: the recovery paired packing by packing (stop 46).
# usage: [PACKINGS=N] scripts/roundtrip-benchmark.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [THREADS]
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/roundtrip}
threads=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
packings=${PACKINGS:-8}
fit_seeds=$(seq -s ', ' 1 "$packings")
verify_seeds=$(seq -s ', ' 1001 $((1000 + packings)))
"$rockdem" verify "$root/data/benchmark/roundtrip_picked.yaml" -o "$out/truth.yaml" \
  --seeds "$packings" --threads "$threads" || true   # exit 3: the placeholder target is not met
# The achieved block's lines read "  E: {mean: 21234.5 MPa, std: ...}".
mean() { awk -v k="$1:" '$1 == k { sub(/.*mean: /, ""); sub(/,.*/, ""); print; exit }' "$out/truth.yaml"; }
cat > "$out/target.yaml" <<YAML
# Made by scripts/roundtrip-benchmark.sh from $out/truth.yaml
rock: roundtrip
target: {E: $(mean E), nu: $(mean nu), sigma_c: $(mean sigma_c), sigma_t: $(mean sigma_t)}
density: 2600 kg/m^3
radius: 1.785714286 mm
seeds: [$fit_seeds]
verification_seeds: [$verify_seeds]
YAML
cat "$out/target.yaml"
"$rockdem" calibrate "$out/target.yaml" -o "$out/params.yaml" --threads "$threads"
# The recovery packing by packing: the verification packings are the truth's, so the paired
# change from the picked to the recovered rock cancels each packing's draw.
python3 "$root/scripts/roundtrip-paired.py" "$out/truth.yaml" "$out/params.yaml"
