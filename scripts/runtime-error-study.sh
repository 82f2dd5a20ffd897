#!/usr/bin/env bash
# Run time against error (docs/performance.md): UCS + Brazilian on the calibrated sandstone
# (data/params/sandstone.yaml) while one setting at a time departs from a base (resolution 10,
# dimensionless rate 2e-3, local damping 0.7, time-step safety 0.8). Rate, damping and safety
# are swept at resolution 10 against a converged reference at the same resolution and packing
# (rate 5e-4, safety 0.5); resolution is swept against the finest (18); two more packings at
# the base settings show the packing scatter. Each run uses one thread, two at a time. Writes
# study.csv, errors.csv and pareto.png into OUTPUT_FOLDER; finished runs are not repeated.
# usage: runtime-error-study.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [PARALLEL_RUNS]
set -euo pipefail
rockdem=$(realpath "${1:-build/rockdem}")
out=${2:-results/runtime-error}
jobs=${3:-2}
mkdir -p "$out"
cd "$out"

# The calibrated sandstone at resolution 14 (r0); other resolutions keep Huang's groups fixed:
# k ~ r and R ~ r^2, so the macro properties should not move except by resolution itself.
k_n0=94607867.384688929 k_T0=17349406.770282641 R_n0=368.77469570740487 R_T0=2950.1975359688781
rho=2500 D=0.05

# name resolution rate safety damping seed
cat > plan.txt <<'PLAN'
ref10 10 5e-4 0.5 0.7 1001
base10 10 2e-3 0.8 0.7 1001
rate1e-3 10 1e-3 0.8 0.7 1001
rate4e-3 10 4e-3 0.8 0.7 1001
rate8e-3 10 8e-3 0.8 0.7 1001
safety0.5 10 2e-3 0.5 0.7 1001
safety0.95 10 2e-3 0.95 0.7 1001
damping0.3 10 2e-3 0.8 0.3 1001
damping0.5 10 2e-3 0.8 0.5 1001
damping0.9 10 2e-3 0.8 0.9 1001
seed1002 10 2e-3 0.8 0.7 1002
seed1003 10 2e-3 0.8 0.7 1003
res8 8 2e-3 0.8 0.7 1001
res14 14 2e-3 0.8 0.7 1001
res18 18 2e-3 0.8 0.7 1001
PLAN

run_case() {
  read -r name res rate safety damping seed <<<"$1"
  [ -s "$name.csv" ] && return 0  # finished earlier: the study resumes
  local p
  p=$(awk -v res="$res" -v rate="$rate" -v D=$D -v rho=$rho -v kn=$k_n0 -v kt=$k_T0 \
        -v rn=$R_n0 -v rt=$R_T0 'BEGIN {
      r0 = D / 28; r = D / (2 * res); s = r / r0
      kn *= s; kt *= s; rn *= s * s; rt *= s * s
      beta = rn / (kn * r)
      ucs = rate * beta / (2 * D * sqrt(rho * r / kn))
      printf "%.17g %.17g %.17g %.17g %.17g %.17g %.17g", r, kn, kt, rn, rt, ucs, 2 * ucs }')
  read -r r kn kt rn rt ucs_rate br_rate <<<"$p"
  local common=(--set "material.k_n=$kn" --set "material.k_T=$kt" --set "material.R_n=$rn"
    --set "material.R_T=$rt" --set material.friction=0.5 --set "material.density=$rho"
    --set "specimen.radius=$r" --set specimen.radius_ratio=1.5 --set "specimen.seed=$seed"
    --set "damping.local=$damping" --set "time_step.safety=$safety"
    --set loading.approach_factor=4 --set loading.stop_fraction=0.7
    --set output.snapshot=false --set output.plot=false)
  cat > "$name.ucs_config.yaml" <<CFG
specimen: {packing: random, shape: cylinder, diameter: 50 mm, height: 100 mm}
CFG
  cat > "$name.br_config.yaml" <<CFG
specimen: {packing: random, shape: disc, diameter: 50 mm, height: 25 mm, flat_angle: 20}
CFG
  OMP_NUM_THREADS=1 "$rockdem" ucs "$name.ucs_config.yaml" "${common[@]}" \
    --set "loading.strain_rate=$ucs_rate" -o "$name.ucs.yaml" > "$name.ucs.log" 2>&1
  OMP_NUM_THREADS=1 "$rockdem" brazilian "$name.br_config.yaml" "${common[@]}" \
    --set "loading.strain_rate=$br_rate" -o "$name.br.yaml" > "$name.br.log" 2>&1
  v() { awk -v k="$2:" '$1 == k { print $2; exit }' "$1"; }
  local tu tb
  tu=$(awk '$1=="wall_seconds:"{w=$2} $1=="setup_seconds:"{s=$2} END{print w+s}' "$name.ucs.yaml")
  tb=$(awk '$1=="wall_seconds:"{w=$2} $1=="setup_seconds:"{s=$2} END{print w+s}' "$name.br.yaml")
  echo "$name,$res,$rate,$safety,$damping,$seed,$(v "$name.ucs.yaml" particles),$tu,$tb,$(v "$name.ucs.yaml" E),$(v "$name.ucs.yaml" nu),$(v "$name.ucs.yaml" sigma_c),$(v "$name.br.yaml" sigma_t)" > "$name.csv.tmp"
  mv "$name.csv.tmp" "$name.csv"
  echo "done: $name"
}
export -f run_case
export rockdem k_n0 k_T0 R_n0 R_T0 rho D
xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {} < plan.txt

echo "name,resolution,rate,safety,damping,seed,particles,ucs_seconds,brazilian_seconds,E,nu,sigma_c,sigma_t" > study.csv
while read -r name _; do cat "$name.csv"; done < plan.txt >> study.csv

# Errors against the reference of each sweep: ref10 for rate, safety, damping and seeds;
# res18 for resolution. Error measure: the largest of |dE/E|, |dnu|/0.23 x 0.02/0.01 (nu's
# tolerance scaled to E's), |dsigma_c/sigma_c|, |dsigma_t/sigma_t|.
awk -F, 'NR == FNR { if (FNR > 1) row[$1] = $0; next }
  FNR == 1 { print "name,sweep,seconds,err_E,err_nu,err_sigma_c,err_sigma_t,max_error"; next }
  { ref = ($1 ~ /^res/) ? "res18" : "ref10"; if ($1 == ref) next
    split(row[ref], R, ",")
    eE = ($10 - R[10]) / R[10]; enu = $11 - R[11]; ec = ($12 - R[12]) / R[12]; et = ($13 - R[13]) / R[13]
    m = 0; a[1] = eE; a[2] = enu * 2; a[3] = ec; a[4] = et
    for (k = 1; k <= 4; ++k) { x = a[k] < 0 ? -a[k] : a[k]; if (x > m) m = x }
    sweep = $1 ~ /^rate/ ? "rate" : $1 ~ /^safety/ ? "safety" : $1 ~ /^damping/ ? "damping" : \
            $1 ~ /^res/ ? "resolution" : "packing"
    printf "%s,%s,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f\n", $1, sweep, $8 + $9, eE, enu, ec, et, m }' \
  study.csv study.csv > errors.csv

if command -v gnuplot > /dev/null; then
  gnuplot <<'GP'
set terminal pngcairo size 900,600
set output 'pareto.png'
set datafile separator ','
set title 'Run time against error: calibrated sandstone, UCS + Brazilian, one thread'
set xlabel 'wall time of UCS + Brazilian [s]'
set ylabel 'largest error against the reference [%]'
set logscale x
set key top right
set grid
plot 'errors.csv' using (strcol(2) eq 'rate' ? $3 : 1/0):(100*$8) with points pt 7 ps 1.5 title 'loading rate', \
     '' using (strcol(2) eq 'safety' ? $3 : 1/0):(100*$8) with points pt 5 ps 1.5 title 'time-step safety', \
     '' using (strcol(2) eq 'damping' ? $3 : 1/0):(100*$8) with points pt 9 ps 1.5 title 'local damping', \
     '' using (strcol(2) eq 'packing' ? $3 : 1/0):(100*$8) with points pt 3 ps 1.5 title 'default settings (base10) and other packings: scatter', \
     '' using (strcol(2) eq 'resolution' ? $3 : 1/0):(100*$8) with points pt 13 ps 1.5 title 'resolution (against 18)', \
     '' using 3:(100*$8):1 with labels offset 0,0.9 font ',8' notitle
GP
fi
column -s, -t errors.csv
