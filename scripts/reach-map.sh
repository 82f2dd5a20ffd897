#!/usr/bin/env bash
# What the fully bonded model reaches: sigma_c/sigma_t and nu over a grid of the interaction
# range gamma (pairs bonded up to gamma (r_i + r_j), rockdem's bond_gap = 2 (gamma - 1)) and the
# bonds' strength ratio R_T/R_n, with the JCFpm settings (Scholtes & Donze 2013): one friction
# angle, 30 degrees, for the signed Mohr-Coulomb envelope of the bonds and for contacts
# (bond_shear_friction = friction = tan 30), k_T/k_n = 0.17. Specimens of the calibration's
# shape (a 50 x 100 mm cylinder, a 50 x 25 mm disc on 20-degree flats) at RESOLUTION spheres
# across (default 20), PACKINGS packings a point (seeds 1..N, default 4). The rock's scale and
# loading are a sandstone calibration's (k_n 9.4868e7 N/m and R_n 381.6 N at r = 1.786 mm,
# scaled to the radius by Huang's rules; breaking stretch R_n/(k_n r) = 2.2527e-3; loading rates 0.8308 and
# 1.6615 /s with the platens' fast approach x4; local damping 0.7; density 2500 kg/m^3; radius
# ratio 1.5; the spectral time step): the ratio does not depend on k_n and R_n at a fixed
# breaking stretch and dimensionless rate.
# Writes OUT/runs.csv (one row per test) and OUT/map.md (means with standard errors), and
# OUT/map.png (sigma_c/sigma_t against gamma).
# ELEMENTS=N (3 to 8) bonds the pairs by flat joints of N elements instead of point bonds
# (material key flat_joint_elements) of radius FJ_RADIUS x the smaller sphere's (default 1),
# SLIT=f leaves a fraction f of the interfaces slit,
# ROLLING=mu_r gives the broken pairs rolling resistance (material key rolling_friction).
# SIGMA_3=10 (MPa) also runs each packing as a 50 x 100 mm prism, unconfined and at that
# confinement, for the Hoek-Brown m of the pair (the triaxial test needs a prism).
# usage: [RESOLUTION=20] [PACKINGS=4] [GAMMAS="1.05 1.2 1.33 1.5"] [RATIOS="1 4 8"] \
#        [ELEMENTS=0] [FJ_RADIUS=1] [SLIT=0] [ROLLING=0] [SIGMA_3=] scripts/reach-map.sh [ROCKDEM_BINARY] [OUT] [PARALLEL]
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/reach_map}
parallel=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
resolution=${RESOLUTION:-20}
packings=${PACKINGS:-4}
gammas=${GAMMAS:-1.05 1.2 1.33 1.5}
ratios=${RATIOS:-1 4 8}
elements=${ELEMENTS:-0}
slit=${SLIT:-0}
rolling=${ROLLING:-0}
fj_radius=${FJ_RADIUS:-1}
sigma_3=${SIGMA_3:-}
tests="ucs brazilian${sigma_3:+ prism_ucs triaxial}"
mkdir -p "$out/runs"
r=$(python3 -c "print(0.025 / $resolution)")
k_n=$(python3 -c "print(94867559.262155399 * $r / 0.0017857142857142859)")
R_n=$(python3 -c "print(381.6253113818442 * ($r / 0.0017857142857142859) ** 2)")
mu=$(python3 -c "import math; print(math.tan(math.radians(30)))")
write_config() {  # test gamma ratio seed -> file
  local test=$1 gamma=$2 ratio=$3 seed=$4 file=$5 shape rate confined=""
  case $test in
    ucs) shape="shape: cylinder, diameter: 50 mm, height: 100 mm"; rate=0.83076909307138191 ;;
    brazilian) shape="shape: disc, diameter: 50 mm, height: 25 mm"; rate=1.6615381861427638 ;;
    *) shape="shape: prism, width: 50 mm, height: 100 mm"; rate=0.83076909307138191 ;;
  esac
  [ "$test" = triaxial ] &&
    confined=", confining_stress: $sigma_3 MPa, max_strain: 0.1, stop_fraction: 0.7"
  cat > "$file" <<YAML
material: {k_n: $k_n N/m, k_T: $(python3 -c "print(0.17 * $k_n)") N/m, R_n: $R_n N, R_T: $(python3 -c "print($ratio * $R_n)") N, friction: $mu, bond_shear_friction: $mu, rolling_friction: $rolling, flat_joint_elements: $elements, flat_joint_radius: $fj_radius, density: 2500 kg/m^3}
specimen: {packing: random, $shape, radius: $r m, radius_ratio: 1.5, bond_gap: $(python3 -c "print(2 * ($gamma - 1))"), slit_fraction: $slit, seed: $seed}
loading: {strain_rate: $rate, approach_factor: 4, control: ramp$confined}
damping: {local: 0.7}
time_step: {safety: 0.9, estimate: spectral}
output: {snapshot: false, plot: false}
YAML
}
jobs=()
for gamma in $gammas; do
  for ratio in $ratios; do
    for seed in $(seq 1 "$packings"); do
      for test in $tests; do
        name="g${gamma}_q${ratio}_s${seed}_$test"
        write_config "$test" "$gamma" "$ratio" "$seed" "$out/runs/$name.yaml"
        jobs+=("${test#prism_} $name")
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
