#!/usr/bin/env bash
# Cutting trends of docs/cutting.md: linear pick cuts in the calibrated sandstone at several
# depths of cut and attack angles, and two-pass disc cuts in the calibrated granite at several
# spacings; collects the mean forces next to Evans, Goktan and CSM into a CSV, fits the
# depth exponent, and plots both trends.
# STUDIES=resolution (not run by default, ~10 min) cuts 8 mm at particle radii 2.5, 2 and 1.6 mm
# (RADII=...) on two packings each (SEEDS=...); Huang's scaling keeps the macro properties.
# usage: [STUDIES="depth attack spacing"] [SPACINGS="40 60 80"] [REUSE=1] cutting-trends.sh
#        [ROCKDEM_BINARY] [OUTPUT_FOLDER] [THREADS]
# REUSE=1 keeps results already in OUTPUT_FOLDER and only collects and plots them.
# PICK_EXTRA and DISC_EXTRA: overrides for every pick cut and every disc cut (e.g.
#   DISC_EXTRA="--set rock.params=$PWD/data/benchmark/granite_stop51_free_ratio/granite.yaml";
#   no spaces inside values). They come after the study's own settings, and a key set twice
#   takes the last value, so do not set there what a study varies (depth, attack angle,
#   radius, spacing): the rows would still name the study's value.
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/cutting_trends}
threads=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
csv="$out/cutting_trends.csv"
echo "study,depth_m,attack_deg,spacing_m,F_cutting_N,F_normal_N,F_side_N,evans_N,goktan_N,csm_normal_N,csm_rolling_N,specific_energy_J_m3,wall_s,first_pass_cutting_N,first_pass_normal_N,radius_m,seed,spheres" > "$csv"
value() { grep -E "^  $2:|^$2:" "$1" | head -1 | sed -E 's/.*: ([-0-9.e+]+).*/\1/'; }
mean_of() {  # component of forces.mean
  sed -n 's/^  mean: {cutting: \([^,]*\), normal: \([^,]*\), side: \([^}]*\)}.*/\1 \2 \3/p' "$1" | head -1
}
first_pass_of() {  # cutting and normal mean of passes[0]
  sed -n 's/^    mean: {cutting: \([^,]*\), normal: \([^,]*\), side: .*/\1,\2/p' "$1" | head -1
}
cut() {  # result config options...: runs one case unless REUSE=1 and its result exists
  local result=$1; shift
  [[ ${REUSE:-0} == 1 && -f $result ]] && return 0
  "$rockdem" cut "$1" -o "$result" "${@:2}" > /dev/null
}
row() {  # study depth attack spacing result [radius_m seed]
  local f=$5
  read -r c n s < <(mean_of "$f")
  local evans goktan csmn csmr
  evans=$(value "$f" evans_cutting || true); goktan=$(value "$f" goktan_cutting || true)
  csmn=$(value "$f" csm_normal || true); csmr=$(value "$f" csm_rolling || true)
  echo "$1,$2,$3,$4,$c,$n,$s,${evans:-},${goktan:-},${csmn:-},${csmr:-},$(value "$f" specific_energy),$(sed -n 's/.*wall_seconds: \([0-9.e+]*\).*/\1/p' "$f" | head -1),$(first_pass_of "$f"),${6:-},${7:-},$(sed -n 's/^block: {particles: \([0-9]*\).*/\1/p' "$f")" >> "$csv"
}
studies=${STUDIES:-depth attack spacing}
wants() { [[ " $studies " == *" $1 "* ]]; }
pick="$root/cases/pick_sandstone/linear.yaml"
common="--set block.width=80mm --set block.height=40mm --set output.snapshots=0 --threads $threads"
pick_extra=${PICK_EXTRA:-}
disc_extra=${DISC_EXTRA:-}
wants depth && for d in 4 6 8 10; do
  cut "$out/depth_${d}mm.yaml" "$pick" $common --set motion.depth=${d}mm $pick_extra
  row depth "$(awk "BEGIN {print $d / 1000}")" 50 0 "$out/depth_${d}mm.yaml"
done
wants attack && [[ -f "$out/depth_8mm.yaml" ]] && row attack 0.008 50 0 "$out/depth_8mm.yaml"
wants attack && for a in 40 60; do
  cut "$out/attack_${a}.yaml" "$pick" $common --set motion.attack_angle=${a}deg $pick_extra
  row attack 0.008 "$a" 0 "$out/attack_${a}.yaml"
done
wants resolution && for r in ${RADII:-2.5 2.0 1.6}; do
  for seed in ${SEEDS:-1 2}; do
    f="$out/radius_${r}mm_seed${seed}.yaml"
    cut "$f" "$pick" $common --set rock.radius=${r}mm --set block.seed=$seed $pick_extra
    row resolution 0.008 50 0 "$f" "$(awk "BEGIN {print $r / 1000}")" "$seed"
  done
done
# The disc case's tool is 2 x k_n since stop 39 and its spheres 2 mm since stop 40;
# docs/cutting.md's single-cut spacing table was cut at 2.5 mm and 1 x (add
# --set tool.stiffness_ratio=1 below to reproduce it).
disc="$root/cases/disc_granite/disc.yaml"
wants spacing && for s in ${SPACINGS:-40 60 80}; do
  cut "$out/spacing_${s}mm.yaml" "$disc" --set motion.spacing=${s}mm --set rock.radius=2.5mm \
    --set block.width=150mm --set output.snapshots=0 --threads "$threads" $disc_extra
  row spacing 0.006 0 "$(awk "BEGIN {print $s / 1000}")" "$out/spacing_${s}mm.yaml"
done
# Depth exponent: least squares of log F_c against log d.
wants depth && awk -F, '$1=="depth" && $5>0 {x=log($2); y=log($5); n++; sx+=x; sy+=y; sxx+=x*x; sxy+=x*y}
  END {b=(n*sxy-sx*sy)/(n*sxx-sx*sx); printf "depth exponent of the mean cutting force: %.2f (%d depths; Evans and Goktan: 2)\n", b, n}' "$csv" | tee "$out/depth_exponent.txt"
plot_study() {  # study output title xlabel logscale(0/1) plot-command
  wants "$1" && grep -q "^$1," "$csv" || return 0
  gnuplot <<GP
set terminal pngcairo size 900,600
set datafile separator ','
set output '$out/$2'
set title '$3'
set xlabel '$4'; set ylabel 'force (kN)'; set key top left
$([[ $5 == 1 ]] && echo "set logscale xy")
plot $6
GP
}
if command -v gnuplot > /dev/null; then
  plot_study depth cutting_force_depth.png \
    'Linear pick cut in the calibrated sandstone: mean cutting force against depth' \
    'depth of cut (mm)' 1 "'$csv' using (strcol(1) eq \"depth\" ? 1000*\$2 : 1/0):(\$5/1000) with linespoints title 'DEM cutting', \
     '' using (strcol(1) eq \"depth\" ? 1000*\$2 : 1/0):(\$6/1000) with linespoints title 'DEM normal', \
     '' using (strcol(1) eq \"depth\" ? 1000*\$2 : 1/0):(\$8/1000) with lines title 'Evans', \
     '' using (strcol(1) eq \"depth\" ? 1000*\$2 : 1/0):(\$9/1000) with lines title 'Goktan'"
  plot_study attack cutting_force_attack.png 'Linear pick cut, 8 mm: mean forces against attack angle' \
    'attack angle (deg)' 0 "'$csv' using (strcol(1) eq \"attack\" ? \$3 : 1/0):(\$5/1000) with linespoints title 'DEM cutting', \
     '' using (strcol(1) eq \"attack\" ? \$3 : 1/0):(\$6/1000) with linespoints title 'DEM normal'"
  plot_study spacing disc_force_spacing.png \
    'Disc cutter, granite, 6 mm: mean forces of the second pass against spacing' 'spacing (mm)' 0 \
    "'$csv' using (strcol(1) eq \"spacing\" ? 1000*\$4 : 1/0):(\$6/1000) with linespoints title 'DEM normal, second pass', \
     '' using (strcol(1) eq \"spacing\" ? 1000*\$4 : 1/0):(\$15/1000) with points title 'DEM normal, first pass (intact rock)', \
     '' using (strcol(1) eq \"spacing\" ? 1000*\$4 : 1/0):(\$5/1000) with linespoints title 'DEM rolling, second pass', \
     '' using (strcol(1) eq \"spacing\" ? 1000*\$4 : 1/0):(\$10/1000) with lines title 'CSM normal', \
     '' using (strcol(1) eq \"spacing\" ? 1000*\$4 : 1/0):(\$11/1000) with lines title 'CSM rolling'"
  plot_study resolution cutting_force_resolution.png \
    'Linear pick cut, 8 mm: mean forces against particle radius (each packing a point)' \
    'particle radius (mm)' 0 "[1.4:2.7] [0:26] '$csv' using (strcol(1) eq \"resolution\" ? 1000*\$16 : 1/0):(\$5/1000) with points pt 7 title 'DEM cutting', \
     '' using (strcol(1) eq \"resolution\" ? 1000*\$16 : 1/0):(\$6/1000) with points pt 5 title 'DEM normal', \
     '' using (strcol(1) eq \"resolution\" ? 1000*\$16 : 1/0):(\$8/1000) with lines title 'Evans'"
fi
echo "trends: $csv"
