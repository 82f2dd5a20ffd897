#!/usr/bin/env bash
# Checks behind docs/cutting.md: what the sleeping far field saves on the pick case, and how
# much the held boundary layers move the mean forces of the linear pick cut.
# usage: cutting-checks.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [THREADS]
# PICK_EXTRA: overrides for every cut (e.g. PICK_EXTRA="--set time_step.estimate=element",
#   which reproduces the checks of the stops before 49; no spaces inside values). They come
#   after each variant's own setting, and a key set twice takes the last value, so do not set
#   there what a variant varies (sleeping, held sides and layers, width, height, seed).
# PICK_SLEEP_RUNS (default "true false"): the drum cut's sleeping settings to run.
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/cutting_checks}
threads=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
csv="$out/cutting_checks.csv"
echo "check,variant,F_cutting_N,F_normal_N,F_side_N,particles,wall_s,awake_fraction" > "$csv"
row() {
  local f=$3
  read -r c n s < <(sed -n 's/^  mean: {cutting: \([^,]*\), normal: \([^,]*\), side: \([^}]*\)}.*/\1 \2 \3/p' "$f" | head -1)
  local p w a
  p=$(sed -n 's/.*{particles: \([0-9]*\),.*/\1/p' "$f" | head -1)
  w=$(sed -n 's/.*wall_seconds: \([0-9.e+]*\),.*/\1/p' "$f" | head -1)
  a=$(sed -n 's/.*mean_awake_fraction: \([0-9.e+-]*\),.*/\1/p' "$f" | head -1)
  echo "$1,$2,$c,$n,$s,$p,$w,$a" >> "$csv"
}
pick="$root/cases/pick_sandstone/pick.yaml"
read -r -a extra <<< "${PICK_EXTRA:-}"
for sleep in ${PICK_SLEEP_RUNS-true false}; do
  "$rockdem" cut "$pick" -o "$out/sleep_$sleep.yaml" --set sleep.enabled=$sleep \
    --set output.snapshots=0 --threads "$threads" "${extra[@]}" > /dev/null
  row sleep "$sleep" "$out/sleep_$sleep.yaml"
done
linear="$root/cases/pick_sandstone/linear.yaml"
# The same cut on three packings gives the run-to-run scatter the other variants compare with.
variants=("default::" "seed_2:--seed 2" "seed_3:--seed 3" "sleep_off:--set sleep.enabled=false"
          "sides_free:--set block.hold_sides=false" "layer_1:--set block.fixed_layer=1"
          "layer_3:--set block.fixed_layer=3" "wider_100mm:--set block.width=100mm"
          "deeper_55mm:--set block.height=55mm")
for v in "${variants[@]}"; do
  name=${v%%:*}; args=${v#*:}; args=${args#:}
  # shellcheck disable=SC2086
  "$rockdem" cut "$linear" -o "$out/boundary_$name.yaml" $args --set output.snapshots=0 \
    --threads "$threads" "${extra[@]}" > /dev/null
  row boundary "$name" "$out/boundary_$name.yaml"
done
column -s, -t "$csv"
