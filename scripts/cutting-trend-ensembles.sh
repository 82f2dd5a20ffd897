#!/usr/bin/env bash
# Cutting trends over block packings (docs/cutting.md, "Trends"): the single-cut trends of
# cutting-trends.sh scatter by 8-30 % between packings, so each point here is SEEDS cuts on
# packings 1..SEEDS, reported as mean +- standard error.
#   depth       linear pick cut (cases/pick_sandstone/linear.yaml, 150 mm wide block) at
#               DEPTHS (mm; default 4 6 8 10), attack 50 deg, radius 2 mm
#   attack      the same at 8 mm and ATTACKS (deg; default 40 50 60)
#   resolution  the same at 50 deg and RADII (mm; default 1.6 2 2.5; stop 17 added 1.25 on
#               packings 1-2), at each depth of RES_DEPTHS (mm; default 8; stop 18 added 4):
#               Huang's scaling keeps the rock's macro properties, only the grain size changes
#   depth_radii the depth study again at finer spheres: DEPTHS at each radius of DEPTH_RADII
#               (mm; default 1.6 1.25); reuses the resolution studies' cuts (same folders)
#   spacing     the disc case (cases/disc_granite/disc.yaml) at SPACINGS (mm; default 40 60 80)
#               and sphere radius SPACING_RADIUS (mm; default 2.5, stop 17's table; stop 40
#               added 2, written as cutting_spacing150_r2.csv). On the case's 150 mm block the
#               damage of an 80 mm spacing reaches the held sides (stop 52); SPACING_MARGIN
#               (mm) makes each block that much wider than its spacing instead, so that both
#               passes have the same rock beside them at every spacing (folders s<S>_m<M>,
#               files cutting_spacing_m<M>...)
#   disc_resolution  the disc case at its 60 mm spacing and DISC_RADII (mm; default 2.5 2; the
#               spacing study's radius, 2.5 mm, is its point; the case itself is at 2 mm since
#               stop 40, and every disc cut here names its radius)
# DISC_EXTRA (overrides for every disc cut): the disc case's tool is 2 x k_n since stop 39;
#   the stop-17/18 tables in docs/cutting.md were cut at 1 x, so
#   DISC_EXTRA="--set tool.stiffness_ratio=1" reproduces them. Set the radius through
#   DISC_RADII or SPACING_RADIUS, not DISC_EXTRA: a rock.radius there would win (a key set
#   twice takes the last value) while the folders and tables still named the other radius.
# PICK_EXTRA (overrides for every pick cut). Both cases step at the spectral estimate since
#   stop 49; the trend tables before it were cut with the element bound, so PICK_EXTRA and
#   DISC_EXTRA="--set time_step.estimate=element" reproduce them.
# The point the three pick studies share (8 mm, 50 deg, 2 mm) is cut once, in OUT/base.
# usage: [STUDIES="depth attack resolution depth_radii spacing disc_resolution"] [SEEDS=4] [DISC_SEEDS=3]
#        cutting-trend-ensembles.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [JOBS]
# Cuts already in OUTPUT_FOLDER are kept (an interrupted study resumes); COLLECT_ONLY=1 runs
# nothing and only collects, summarizes and plots what is there. Writes
# OUTPUT_FOLDER/cutting_<study>150.csv (one row per cut), <study>_summary.csv (means and
# standard errors) and, with gnuplot, cutting_<study>150.png.
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/trend_ensembles}
jobs=${3:-2}
seeds=${SEEDS:-4}
disc_seeds=${DISC_SEEDS:-3}
studies=${STUDIES:-depth attack resolution depth_radii spacing disc_resolution}
root=$(cd "$(dirname "$0")/.." && pwd)
ensemble="$root/scripts/cutting-ensemble.sh"
mkdir -p "$out"
wants() { [[ " $studies " == *" $1 "* ]]; }

# folder for a pick cut at depth (mm), attack (deg), radius (mm); the shared point is 'base'
pick_folder() {
  if [[ $1 == 8 && $2 == 50 && $3 == 2 ]]; then echo "$out/base"; else echo "$out/d$1_a$2_r$3"; fi
}
run_pick() {  # depth attack radius
  [[ ${COLLECT_ONLY:-0} == 1 ]] && return 0
  local extra="${PICK_EXTRA:-}"
  [[ $1 != 8 ]] && extra+=" --set motion.depth=$1mm"
  [[ $2 != 50 ]] && extra+=" --set motion.attack_angle=$2deg"
  [[ $3 != 2 ]] && extra+=" --set rock.radius=$3mm"
  EXTRA="$extra" WIDTH=150mm VARIANTS=default bash "$ensemble" "$rockdem" "$(pick_folder "$@")" \
    "$seeds" "$jobs" > /dev/null
}
# folder for a disc cut at spacing (mm) and radius (mm, 2.5 unless given)
disc_folder() {  # spacing [radius [spacing]]
  local margin=""
  [[ -n ${SPACING_MARGIN:-} && ${3:-} == spacing ]] && margin="_m$SPACING_MARGIN"
  if [[ ${2:-2.5} == 2.5 ]]; then echo "$out/s$1$margin"; else echo "$out/s$1${margin}_r$2"; fi
}
run_disc() {  # spacing [radius [spacing: the spacing study, whose block follows SPACING_MARGIN]]
  [[ ${COLLECT_ONLY:-0} == 1 ]] && return 0
  # The radius is always named: the case's own is 2 mm since stop 40, the tables' default 2.5.
  local extra="--set motion.spacing=$1mm --set rock.radius=${2:-2.5}mm ${DISC_EXTRA:-}"
  [[ -n ${SPACING_MARGIN:-} && ${3:-} == spacing ]] &&
    extra+=" --set block.width=$(($1 + SPACING_MARGIN))mm"
  CASE=cases/disc_granite/disc.yaml EXTRA="$extra" VARIANTS=default \
    bash "$ensemble" "$rockdem" "$(disc_folder "$@")" "$disc_seeds" "$jobs" > /dev/null
}

# One number from a result file: "  key: value" or "key: value" (first match).
value() { grep -E "^ *$2:" "$1" | head -1 | sed -E 's/^[^:]*: ([-0-9.e+]+).*/\1/'; }
last_mean() {  # cutting,normal,side of forces.mean (the last pass's steady part)
  sed -n 's/^  mean: {cutting: \([^,]*\), normal: \([^,]*\), side: \([^}]*\)}.*/\1,\2,\3/p' "$1" | head -1
}
first_pass_mean() {  # cutting,normal of passes[0]
  sed -n 's/^    mean: {cutting: \([^,]*\), normal: \([^,]*\), side: .*/\1,\2/p' "$1" | head -1
}
wall() { sed -n 's/^cost: .*wall_seconds: \([^,]*\),.*/\1/p' "$1"; }
spheres() { sed -n 's/^block: {particles: \([0-9]*\).*/\1/p' "$1"; }
seed_of() { local s=${1##*_seed}; echo "${s%.yaml}"; }
results_in() { find -L "$1" -maxdepth 1 -name 'default_seed*.yaml' 2> /dev/null | sort -V; }

pick_rows() {  # label folder: label,seed,cutting,normal,side,evans,goktan,spheres,wall
  for f in $(results_in "$2"); do
    echo "$1,$(seed_of "$f"),$(last_mean "$f"),$(value "$f" evans_cutting),$(value "$f" goktan_cutting),$(spheres "$f"),$(wall "$f")"
  done
}
disc_rows() {  # label folder
  for f in $(results_in "$2"); do
    echo "$1,$(seed_of "$f"),$(last_mean "$f"),$(first_pass_mean "$f"),$(value "$f" csm_rolling),$(value "$f" csm_normal),$(spheres "$f"),$(wall "$f")"
  done
}
# Means and standard errors of columns 3 and 4 per label (column 1), with the mean of COLUMNS
# (space-separated column numbers) appended: label,n,mean3,se3,mean4,se4[,mean of each]
summarize() {  # csv columns...
  local csv=$1; shift
  awk -F, -v cols="$*" 'NR > 1 && $1 !~ /^#/ {
      l = $1; if (!(l in n)) order[++k] = l; n[l]++
      a[l] += $3; aa[l] += $3 * $3; b[l] += $4; bb[l] += $4 * $4
      m = split(cols, c, " "); for (q = 1; q <= m; q++) x[l, q] += $(c[q]) }
    END { for (o = 1; o <= k; o++) { l = order[o]; N = n[l]
      ma = a[l] / N; mb = b[l] / N
      sa = N > 1 ? sqrt((aa[l] - N * ma * ma) / (N - 1) / N) : 0
      sb = N > 1 ? sqrt((bb[l] - N * mb * mb) / (N - 1) / N) : 0
      line = sprintf("%s,%d,%.6g,%.6g,%.6g,%.6g", l, N, ma, sa, mb, sb)
      for (q = 1; q <= m; q++) line = line sprintf(",%.6g", x[l, q] / N)
      print line } }' "$csv"
}
fit_exponent() {  # csv [column]: least squares of log(column, default 3: cutting) on log(column 1)
  awk -F, -v c="${2:-3}" 'NR > 1 && $c > 0 { x = log($1); y = log($c); n++; sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y }
    END { if (n < 3) { print "exponent: too few cuts"; exit }
      b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = (sy - b * sx) / n
      r = syy - 2 * a * sy - 2 * b * sxy + n * a * a + 2 * a * b * sx + b * b * sxx
      se = sqrt(r / (n - 2) / (sxx - sx * sx / n))
      printf "exponent %.2f +- %.2f (%d cuts)\n", b, se, n }' "$1"
}
plot() {  # png title xlabel plot-arguments; only where the study has cuts
  command -v gnuplot > /dev/null || return 0
  [[ $(wc -l < "${1%.png}.csv") -gt 1 ]] || return 0  # the study's CSV: a header and its cuts
  gnuplot << GP
set terminal pngcairo size 900,600
set datafile separator ','
set output '$1'
set title '$2'
set xlabel '$3'; set ylabel 'force (kN)'; set key top left
plot $4
GP
}
pick_header="label,seed,cutting_N,normal_N,side_N,evans_N,goktan_N,spheres,wall_s"

pick_study() {  # study label-values (depth|attack|radius): runs, collects, summarizes, plots
  local study=$1 csv="$out/cutting_${1}150.csv" summary="$out/${1}_summary.csv"; shift
  # The fixed value comes from the study's name (resolution_d4: 4 mm deep, depth_r1.6: r = 1.6
  # mm), not from the caller's loop variable.
  local depth=8 radius=2
  [[ $study == resolution_d* ]] && depth=${study#resolution_d}
  [[ $study == depth_r* ]] && radius=${study#depth_r}
  echo "${pick_header/label/$study}" > "$csv"
  for v in "$@"; do
    case $study in
      depth) run_pick "$v" 50 2; pick_rows "$v" "$(pick_folder "$v" 50 2)" ;;
      attack) run_pick 8 "$v" 2; pick_rows "$v" "$(pick_folder 8 "$v" 2)" ;;
      resolution*) run_pick "$depth" 50 "$v"; pick_rows "$v" "$(pick_folder "$depth" 50 "$v")" ;;
      depth_r*) run_pick "$v" 50 "$radius"; pick_rows "$v" "$(pick_folder "$v" 50 "$radius")" ;;
    esac >> "$csv"
  done
  echo "$study,n,cutting_N,cutting_se_N,normal_N,normal_se_N,evans_N,goktan_N,spheres,wall_s" > "$summary"
  summarize "$csv" 6 7 8 9 >> "$summary"
  echo "== $study"; column -s, -t "$summary"
}

# The value lists split into words on purpose.
# shellcheck disable=SC2086
wants depth && {
  pick_study depth ${DEPTHS:-4 6 8 10}
  echo "cutting force against depth: $(fit_exponent "$out/cutting_depth150.csv") (Evans and Goktan: 2)" |
    tee "$out/depth_exponent.txt"
  plot "$out/cutting_depth150.png" \
    'Linear pick cut, 150 mm block: mean forces against depth (mean +- s.e. over packings)' \
    'depth of cut (mm)' "[3:11] [0:] '$out/depth_summary.csv' every ::1 using 1:(\$3/1e3):(\$4/1e3) with yerrorlines title 'DEM cutting', \
      '' every ::1 using 1:(\$5/1e3):(\$6/1e3) with yerrorlines title 'DEM normal', \
      '' every ::1 using 1:(\$7/1e3) with lines title 'Evans', '' every ::1 using 1:(\$8/1e3) with lines title 'Goktan'"
}
# shellcheck disable=SC2086
wants attack && {
  pick_study attack ${ATTACKS:-40 50 60}
  plot "$out/cutting_attack150.png" \
    'Linear pick cut, 8 mm, 150 mm block: mean forces against attack angle (mean +- s.e.)' \
    'attack angle (deg)' "[35:65] [0:] '$out/attack_summary.csv' every ::1 using 1:(\$3/1e3):(\$4/1e3) with yerrorlines title 'DEM cutting', \
      '' every ::1 using 1:(\$5/1e3):(\$6/1e3) with yerrorlines title 'DEM normal'"
}
# shellcheck disable=SC2086
wants resolution && for res_depth in ${RES_DEPTHS:-8}; do
  # The 8 mm study keeps its stop-17 file names; other depths carry theirs (resolution_d4).
  name=resolution
  [[ $res_depth != 8 ]] && name=resolution_d$res_depth
  pick_study "$name" ${RADII:-1.6 2 2.5}
  plot "$out/cutting_${name}150.png" \
    "Linear pick cut, $res_depth mm, 150 mm block: mean forces against particle radius (mean +- s.e.)" \
    'particle radius (mm)' "[0.8:2.7] [0:] '$out/${name}_summary.csv' every ::1 using 1:(\$3/1e3):(\$4/1e3) with yerrorlines title 'DEM cutting', \
      '' every ::1 using 1:(\$5/1e3):(\$6/1e3) with yerrorlines title 'DEM normal', \
      '' every ::1 using 1:(\$7/1e3) with lines title 'Evans'"
done
# shellcheck disable=SC2086
wants depth_radii && {
  curves=""
  combined="$out/cutting_depth_radii150.csv"  # every radius's cuts, radius first
  echo "radius,${pick_header/label/depth}" > "$combined"
  : > "$out/depth_radii_exponents.txt"
  for radius in ${DEPTH_RADII:-1.6 1.25}; do
    pick_study "depth_r$radius" ${DEPTHS:-4 6 8 10}
    csv="$out/cutting_depth_r${radius}150.csv"
    tail -n +2 "$csv" | sed "s/^/$radius,/" >> "$combined"
    echo "r = $radius mm: against depth: cutting force $(fit_exponent "$csv"), normal force $(fit_exponent "$csv" 4)" |
      tee -a "$out/depth_radii_exponents.txt"
    curves+="'$out/depth_r${radius}_summary.csv' every ::1 using 1:(\$3/1e3):(\$4/1e3) with yerrorlines title 'DEM cutting, r = $radius mm', "
  done
  [[ -f $out/depth_summary.csv ]] &&
    curves+="'$out/depth_summary.csv' every ::1 using 1:(\$3/1e3):(\$4/1e3) with yerrorlines title 'DEM cutting, r = 2 mm', "
  first=$(set -- ${DEPTH_RADII:-1.6 1.25}; echo "$1")
  plot "$out/cutting_depth_radii150.png" \
    'Linear pick cut, 150 mm block: mean cutting force against depth at several sphere radii' \
    'depth of cut (mm)' "[3:11] [0:] $curves '$out/depth_r${first}_summary.csv' every ::1 using 1:(\$7/1e3) with lines title 'Evans'"
}
wants spacing && {
  radius=${SPACING_RADIUS:-2.5}
  tag=$([[ $radius == 2.5 ]] || echo "_r$radius")
  block=150  # the case's block, or _m<M> with SPACING_MARGIN
  [[ -n ${SPACING_MARGIN:-} ]] && block=_m$SPACING_MARGIN
  csv="$out/cutting_spacing$block$tag.csv"
  echo "spacing,seed,rolling_N,normal_N,side_N,first_rolling_N,first_normal_N,csm_rolling_N,csm_normal_N,spheres,wall_s" > "$csv"
  for s in ${SPACINGS:-40 60 80}; do
    run_disc "$s" "$radius" spacing
    disc_rows "$s" "$(disc_folder "$s" "$radius" spacing)" >> "$csv"
  done
  summary="$out/spacing${block/150/}${tag}_summary.csv"
  echo "spacing,n,rolling_N,rolling_se_N,normal_N,normal_se_N,first_rolling_N,first_normal_N,csm_rolling_N,csm_normal_N,wall_s" > "$summary"
  summarize "$csv" 6 7 8 9 11 >> "$summary"
  echo "== spacing (second pass; first pass in intact rock)"; column -s, -t "$summary"
  plot "$out/cutting_spacing$block$tag.png" \
    "Disc cutter, granite, 6 mm, r = $radius mm${SPACING_MARGIN:+, block S + $SPACING_MARGIN mm}: forces against spacing (mean +- s.e.)" \
    'spacing (mm)' "[35:85] [0:] '$summary' every ::1 using 1:(\$5/1e3):(\$6/1e3) with yerrorlines title 'DEM normal, second pass', \
      '' every ::1 using 1:(\$8/1e3) with points pt 7 title 'DEM normal, first pass (mean)', \
      '' every ::1 using 1:(\$3/1e3):(\$4/1e3) with yerrorlines title 'DEM rolling, second pass', \
      '' every ::1 using 1:(\$10/1e3) with lines title 'CSM normal', '' every ::1 using 1:(\$9/1e3) with lines title 'CSM rolling'"
}
wants disc_resolution && {
  csv="$out/cutting_disc_resolution150.csv"
  echo "radius,seed,rolling_N,normal_N,side_N,first_rolling_N,first_normal_N,csm_rolling_N,csm_normal_N,spheres,wall_s" > "$csv"
  for r in ${DISC_RADII:-2.5 2}; do
    run_disc 60 "$r"
    disc_rows "$r" "$(disc_folder 60 "$r")" >> "$csv"
  done
  summary="$out/disc_resolution_summary.csv"
  echo "radius,n,rolling_N,rolling_se_N,normal_N,normal_se_N,first_rolling_N,first_normal_N,csm_rolling_N,csm_normal_N,spheres,wall_s" > "$summary"
  summarize "$csv" 6 7 8 9 10 11 >> "$summary"
  echo "== disc resolution (60 mm spacing; second pass, first pass in intact rock)"
  column -s, -t "$summary"
}
echo "trend ensembles: $out"
