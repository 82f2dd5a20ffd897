#!/usr/bin/env bash
# The main job: calibrates the seed paper's sandstone (data/targets/sandstone.yaml) and prints
# the targets against what the calibrated model achieves on fresh packings.
# usage: calibrate.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [THREADS]
# Exit status 0 whether the target is reached or reported unreachable (rockdem's exit code 3:
# PARAMS.yaml then holds the closest point and what is missing); anything else is an error.
set -uo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/sandstone}
threads=${3:-2}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
"$rockdem" calibrate "$here/../../data/targets/sandstone.yaml" -o "$out/params.yaml" \
  --threads "$threads"
status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
  echo "calibration failed (exit $status)" >&2
  exit "$status"
fi
echo "parameter file: $out/params.yaml; report with plots: $out/params_report.md"
