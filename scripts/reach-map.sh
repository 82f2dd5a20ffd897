#!/usr/bin/env bash
# What the fully bonded model reaches: sigma_c/sigma_t and nu over a grid of the interaction
# range gamma (pairs bonded up to gamma (r_i + r_j), rockdem's bond_gap = 2 (gamma - 1)) and the
# bonds' strength ratio R_T/R_n, with the JCFpm settings (Scholtes & Donze 2013): one friction
# angle, 30 degrees, for the signed Mohr-Coulomb envelope of the bonds and for contacts
# (bond_shear_friction = friction = tan 30), k_T/k_n = 0.17. Specimens of the calibration's
# shape (a 50 x 100 mm cylinder, a 50 x 25 mm disc on 20-degree flats) at RESOLUTION spheres
# across (default 20), PACKINGS packings a point (seeds 1..N, default 4), k_n and R_n of the
# shipped sandstone scaled to that radius (data/params/sandstone.yaml; the ratio does not depend
# on them at a fixed breaking stretch), its loading rates, damping and time step.
# Writes OUT/runs.csv (one row per test) and OUT/map.md (means with standard errors), and
# OUT/map.png (sigma_c/sigma_t against gamma).
# usage: [RESOLUTION=20] [PACKINGS=4] [GAMMAS="1.05 1.2 1.33 1.5"] [RATIOS="1 4 8"] \
#        scripts/reach-map.sh [ROCKDEM_BINARY] [OUT] [PARALLEL]
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/reach_map}
parallel=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
resolution=${RESOLUTION:-20}
packings=${PACKINGS:-4}
gammas=${GAMMAS:-1.05 1.2 1.33 1.5}
ratios=${RATIOS:-1 4 8}
mkdir -p "$out/runs"
params="$root/data/params/sandstone.yaml"
value() { awk -v k="$1:" '$1 == k { print $2; exit }' "$params"; }
r0=$(value radius)
r=$(python3 -c "print(0.025 / $resolution)")
k_n=$(python3 -c "print($(value k_n) * $r / $r0)")
R_n=$(python3 -c "print($(value R_n) * ($r / $r0) ** 2)")
mu=$(python3 -c "import math; print(math.tan(math.radians(30)))")
write_config() {  # test gamma ratio seed -> file
  local test=$1 gamma=$2 ratio=$3 seed=$4 file=$5 shape rate
  if [ "$test" = ucs ]; then
    shape="shape: cylinder, diameter: 50 mm, height: 100 mm"; rate=$(value ucs_strain_rate)
  else
    shape="shape: disc, diameter: 50 mm, height: 25 mm"; rate=$(value brazilian_strain_rate)
  fi
  cat > "$file" <<YAML
material: {k_n: $k_n N/m, k_T: $(python3 -c "print(0.17 * $k_n)") N/m, R_n: $R_n N, R_T: $(python3 -c "print($ratio * $R_n)") N, friction: $mu, bond_shear_friction: $mu, density: $(value density) kg/m^3}
specimen: {packing: random, $shape, radius: $r m, radius_ratio: $(value radius_ratio), bond_gap: $(python3 -c "print(2 * ($gamma - 1))"), seed: $seed}
loading: {strain_rate: $rate, approach_factor: $(value approach_factor), control: ramp}
damping: {local: 0.7}
time_step: {safety: 0.9, estimate: spectral}
output: {snapshot: false, plot: false}
YAML
}
jobs=()
for gamma in $gammas; do
  for ratio in $ratios; do
    for seed in $(seq 1 "$packings"); do
      for test in ucs brazilian; do
        name="g${gamma}_q${ratio}_s${seed}_$test"
        write_config "$test" "$gamma" "$ratio" "$seed" "$out/runs/$name.yaml"
        jobs+=("$test $name")
      done
    done
  done
done
echo "reach-map: ${#jobs[@]} tests at $resolution spheres across, $parallel at a time" >&2
printf '%s\n' "${jobs[@]}" | xargs -P "$parallel" -L 1 bash -c '
  [ -s "'"$out"'/runs/$1.result.yaml" ] && exit 0   # done by an earlier run
  "'"$rockdem"'" "$0" "'"$out"'/runs/$1.yaml" -o "'"$out"'/runs/$1.result.yaml" --threads 1 \
    > "'"$out"'/runs/$1.log" 2>&1 || { echo "reach-map: $1 failed (see its log)" >&2; exit 0; }
  echo "reach-map: $1 done" >&2'
python3 "$root/scripts/reach-map-table.py" "$out"
