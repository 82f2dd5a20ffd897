#!/usr/bin/env bash
# Ensemble of pick cuts (cases/pick_sandstone/linear.yaml, or CASE) over block packings, to
# compare scene choices by their mean forces with a standard error: one cut's mean force
# scatters by 8-30 % between packings (docs/cutting.md, "Stop 12"), so single cuts cannot
# show a few-per-cent effect.
# usage: scripts/cutting-ensemble.sh [ROCKDEM_BINARY] [OUTPUT_FOLDER] [SEEDS] [JOBS]
#   variants (VARIANTS, space-separated names): default (sleeping on, sides held),
#   nosleep (sleep.enabled=false), free (sides free, no sleeping), free_sleep (sides free),
#   bottom (held bottom layer BOTTOM_LAYER thick, e.g. 28mm: the same packing with its held
#   bottom higher), nosleep_bottom (the same without sleeping), absorbing (no sleeping,
#   viscoelastic boundary layers: block.boundary=absorbing), absorbing_sleep (sleeping on, absorbing layers), tool_kR
#   (sleeping on, the tool R times the rock's k_n: tool.stiffness_ratio=R, e.g. tool_k10).
#   WIDTH (metres or a unit without a space, e.g. 110mm) overrides the block width of every variant (70 mm in the case).
#   CASE (a case file relative to the repository, e.g. cases/pick_sandstone/pick.yaml, the drum
#   cut) replaces the linear cut.
#   EXTRA (overrides for every variant, e.g. "--set motion.depth=4mm"; no spaces inside values).
#   The cases step at the spectral estimate since stop 49; ensembles of earlier stops were cut
#   with the element bound, and EXTRA="--set time_step.estimate=element" reproduces them.
#   FIRST_SEED (default 1): the packings are FIRST_SEED .. FIRST_SEED + SEEDS - 1, so that an
#   ensemble can be extended into the same folder; the CSV and the means cover every cut there.
# Writes OUTPUT_FOLDER/ensemble.csv (one row per cut in the folder, whichever call made it: forces, wall time, how far the damage
# reached and how close it came to the held layers) and prints means and standard errors, and
# each variant paired against the first (per-packing ratio of the cutting force).
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/ensemble}
seeds=${3:-8}
jobs=${4:-2}
variants=${VARIANTS:-default nosleep free}
first=${FIRST_SEED:-1}
width_override=()
[ -n "${WIDTH:-}" ] && width_override=(--set "block.width=$WIDTH")
root=$(cd "$(dirname "$0")/.." && pwd)
case_file="$root/${CASE:-cases/pick_sandstone/linear.yaml}"
[ -f "$case_file" ] || { echo "cutting-ensemble: no case file $case_file" >&2; exit 2; }
mkdir -p "$out"
overrides() {
  case "$1" in
    default) echo "" ;;
    nosleep) echo "--set sleep.enabled=false" ;;
    free) echo "--set sleep.enabled=false --set block.hold_sides=false" ;;
    free_sleep) echo "--set block.hold_sides=false" ;;
    absorbing) echo "--set sleep.enabled=false --set block.boundary=absorbing" ;;
    absorbing_sleep) echo "--set block.boundary=absorbing" ;;
    tool_k*) echo "--set tool.stiffness_ratio=${1#tool_k}" ;;
    bottom) echo "--set block.bottom_layer=${BOTTOM_LAYER:?the bottom variants need BOTTOM_LAYER}" ;;
    nosleep_bottom) echo "--set sleep.enabled=false $(overrides bottom)" ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}
run_one() {  # variant seed
  local result="$out/$1_seed$2.yaml"
  [ -s "$result" ] && return 0
  # shellcheck disable=SC2046
  "$rockdem" cut "$case_file" -o "$result" --seed "$2" \
    --set output.snapshots=0 --set output.plot=false $(overrides "$1") $WIDTH_SET $EXTRA_SET --threads 1 \
    > "$out/$1_seed$2.log" 2>&1
}
export -f run_one overrides
WIDTH_SET="${width_override[*]:-}"
EXTRA_SET="${EXTRA:-}"
export rockdem out root case_file WIDTH_SET EXTRA_SET BOTTOM_LAYER
# Packing by packing, every variant of one packing before the next: an ensemble stopped early
# still holds complete pairs for a paired comparison.
for s in $(seq "$first" $((first + seeds - 1))); do for v in $variants; do echo "$v $s"; done; done |
  xargs -P "$jobs" -n 2 bash -c 'run_one "$0" "$1"'
# The steady part's mean forces ("  mean: {cutting: C, normal: N, side: S}" under forces:) and
# the wall time ("cost: {..., wall_seconds: W, ...}").
forces() { sed -n 's/^  mean: {cutting: \([^,]*\), normal: \([^,]*\), side: \([^}]*\)}.*/\1,\2,\3/p' "$1" | head -1; }
wall() { sed -n 's/^cost: .*wall_seconds: \([^,]*\),.*/\1/p' "$1"; }
# Where the bonds broke ("damage_zone:" block): lateral_max, depth_max, side and bottom clearance.
damage() {
  awk '/^damage_zone:/ { on = 1; next } on && !/^  / { on = 0 }
    on { v[$1] = $2 } END { printf "%s,%s,%s,%s", v["lateral_max:"], v["depth_max:"],
      v["side_clearance:"], v["bottom_clearance:"] }' "$1"
}
# Every cut in the folder goes into the CSV, the named variants first: an ensemble extended one
# variant at a time still yields the whole table.
collected=$variants
for f in "$out"/*_seed*.yaml; do
  [ -e "$f" ] || continue
  v=$(basename "$f")
  v=${v%_seed*}
  case " $collected " in *" $v "*) ;; *) collected="$collected $v" ;; esac
done
echo "variant,seed,cutting_N,normal_N,side_N,wall_s,damage_lateral_m,damage_depth_m,side_clearance_m,bottom_clearance_m" \
  > "$out/ensemble.csv.tmp"
for v in $collected; do
  for f in $(ls "$out/${v}"_seed*.yaml | sort -V); do
    s=${f##*_seed}
    s=${s%.yaml}
    echo "$v,$s,$(forces "$f"),$(wall "$f"),$(damage "$f")" >> "$out/ensemble.csv.tmp"
  done
done
mv "$out/ensemble.csv.tmp" "$out/ensemble.csv"
awk -F, 'NR > 1 { n[$1]++; c[$1] += $3; cc[$1] += $3 * $3; m[$1] += $4; mm[$1] += $4 * $4 }
  END { for (v in n) { mc = c[v] / n[v]; mn = m[v] / n[v];
    sc = sqrt((cc[v] / n[v] - mc * mc) * n[v] / (n[v] - 1) / n[v]);
    sn = sqrt((mm[v] / n[v] - mn * mn) * n[v] / (n[v] - 1) / n[v]);
    printf "%-10s n=%d cutting %.0f +- %.0f N (s.e.), normal %.0f +- %.0f N\n", v, n[v], mc, sc, mn, sn } }' \
  "$out/ensemble.csv"
# Paired against the first variant: each packing's relative difference of the mean cutting force,
# then their mean and standard error (the packings' own scatter cancels in part).
first_variant=${variants%% *}
awk -F, -v base="$first_variant" 'NR > 1 { c[$1, $2] = $3; seen[$1] = 1; seeds[$2] = 1 }
  END { for (v in seen) { if (v == base) continue; n = 0; s = 0; ss = 0
      for (k in seeds) if (((base, k) in c) && ((v, k) in c) && c[base, k] != 0) {
        d = c[v, k] / c[base, k] - 1; n++; s += d; ss += d * d }
      if (n < 2) continue
      md = s / n; se = sqrt((ss / n - md * md) * n / (n - 1) / n)
      printf "%-10s against %s, paired over %d packings: cutting %+.1f +- %.1f %% (s.e.)\n",
        v, base, n, 100 * md, 100 * se } }' "$out/ensemble.csv"
