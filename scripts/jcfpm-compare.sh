#!/usr/bin/env bash
# Yade 2023's JCFpm and rockdem side by side on the same packings: Yade's own randomDensePack
# specimens (scripts/yade/jcfpm_pack.py: a 50 x 100 mm cylinder of mean radius 1.58 mm, a
# 50 x 25 mm disc on 20-degree flats of mean radius 1.0 mm), the UCS and the Brazilian test in
# both codes with matched micro-parameters (the settings of ../shared/peer-measurements.md's
# first row by default: contact modulus E_C, k_s/k_n 0.17, bond tension T and cohesion C,
# friction angle 30 degrees, density 2650 kg/m^3, local damping 0.4, interaction range GAMMA).
# rockdem gets JCFpm's parameters at the packing's mean radius r: k_n = E_C r, k_T = 0.17 k_n,
# R_n = T pi r^2, R_T = C pi r^2, friction = bond_shear_friction = tan 30, bond_gap =
# 2 (GAMMA - 1); JCFpm gives each pair its own k_n = 2 E_C r_i r_j/(r_i + r_j) and strengths
# from pi min(r_i, r_j)^2, rockdem every pair the same. Each code reports particle-steps per
# second on one thread in the same session. Writes OUT/compare_TAG.md. ENDS=strainer loads
# Yade's cylinder through UniaxialStrainer's driven end layers instead of platens.
# usage: [E_C=36.7e9] [T=43e6] [C=217e6] [GAMMA=1.329] scripts/jcfpm-compare.sh \
#        [ROCKDEM_BINARY] [OUT]
# needs yade (apt-get install yade; not a dependency of rockdem).
set -euo pipefail
rockdem=${1:-build/rockdem}
out=${2:-results/jcfpm_compare}
root=$(cd "$(dirname "$0")/.." && pwd)
E_C=${E_C:-36.7e9}; T=${T:-43e6}; C=${C:-217e6}; GAMMA=${GAMMA:-1.329}; ENDS=${ENDS:-platens}
ks_kn=0.17; phi=30; density=2650; damping=0.4; ucs_rate=2.0; disc_rate=2.0
command -v yade > /dev/null || { echo "jcfpm-compare: needs yade (apt-get install yade)" >&2; exit 2; }
mkdir -p "$out"
tag="E${E_C}_T${T}_C${C}_g${GAMMA}"
[ "$ENDS" = platens ] || tag="${tag}_$ENDS"
[ -s "$out/cylinder.txt" ] && [ -s "$out/disc.txt" ] ||
  (cd "$out" && yade -n -x -j1 "$root/scripts/yade/jcfpm_pack.py" "$out" > pack.log 2>&1)
for test in ucs brazilian; do
  packing=$([ "$test" = ucs ] && echo cylinder || echo disc)
  rate=$([ "$test" = ucs ] && echo $ucs_rate || echo $disc_rate)
  [ -s "$out/yade_${test}_$tag.yaml" ] ||
    yade -n -x -j1 "$root/scripts/yade/jcfpm_lab.py" "$test" "$out/$packing.txt" \
      "$out/yade_${test}_$tag.yaml" "$E_C" "$ks_kn" "$T" "$C" "$phi" "$density" "$GAMMA" \
      "$rate" "$damping" "$([ "$test" = ucs ] && echo "$ENDS" || echo platens)" \
      > "$out/yade_${test}_$tag.log" 2>&1
  r=$(awk '!/^#/ { s += $4; n++ } END { printf "%.9g", s / n }' "$out/$packing.txt")
  python3 - "$r" > "$out/rockdem_${test}_$tag.config.yaml" <<PY
import math, sys
r = float(sys.argv[1]); k_n = $E_C * r; mu = math.tan(math.radians($phi))
print("# JCFpm's parameters at the packing's mean radius %.6g m (scripts/jcfpm-compare.sh)" % r)
print("material: {k_n: %.9g N/m, k_T: %.9g N/m, R_n: %.9g N, R_T: %.9g N, friction: %.9g, "
      "bond_shear_friction: %.9g, density: $density kg/m^3}" % (
          k_n, $ks_kn * k_n, $T * math.pi * r * r, $C * math.pi * r * r, mu, mu))
print("specimen: {packing: file, file: $out/$packing.txt, bond_gap: %.9g}" % (2 * ($GAMMA - 1)))
print("loading: {strain_rate: $rate}")
print("damping: {local: $damping}")
print("output: {snapshot: false, plot: false}")
PY
  "$rockdem" "$test" "$out/rockdem_${test}_$tag.config.yaml" -o "$out/rockdem_${test}_$tag.yaml" \
    --threads 1 > "$out/rockdem_${test}_$tag.log" 2>&1
done
python3 - "$out" "$tag" <<'PY' | tee "$out/compare_$tag.md"
import sys
out, tag = sys.argv[1], sys.argv[2]
def read(path):
    values = {}
    for line in open(path):
        if ":" in line and not line.startswith(" "):
            key, value = line.split(":", 1)
            values[key.strip()] = value.split("#")[0].strip()
    return values
y_u, y_b = read("%s/yade_ucs_%s.yaml" % (out, tag)), read("%s/yade_brazilian_%s.yaml" % (out, tag))
r_u, r_b = read("%s/rockdem_ucs_%s.yaml" % (out, tag)), read("%s/rockdem_brazilian_%s.yaml" % (out, tag))
f = lambda v, s=1.0: float(v) / s
print("| | Yade 2023 JCFpm | rockdem |")
print("| --- | --- | --- |")
print("| cylinder: spheres, bonds | %s, %s | %s, %s |" % (y_u["spheres"], y_u["bonds"], r_u["particles"], r_u["bonds"]))
print("| E [GPa] | %.2f | %.2f |" % (f(y_u["E"], 1e9), f(r_u["E"], 1e9)))
print("| ν | %.3f | %.3f |" % (f(y_u["nu"]), f(r_u["nu"])))
print("| σc [MPa] | %.1f | %.1f |" % (f(y_u["sigma_c"], 1e6), f(r_u["sigma_c"], 1e6)))
print("| disc: spheres, bonds | %s, %s | %s, %s |" % (y_b["spheres"], y_b["bonds"], r_b["particles"], r_b["bonds"]))
print("| σt [MPa], k 2F/(πDt) | %.2f | %.2f |" % (f(y_b["sigma_t"], 1e6), f(r_b["sigma_t"], 1e6)))
print("| σc/σt | %.2f | %.2f |" % (f(y_u["sigma_c"]) / f(y_b["sigma_t"]), f(r_u["sigma_c"]) / f(r_b["sigma_t"])))
print("| UCS particle-steps/s, one thread | %.3g | %.3g |" % (f(y_u["particle_steps_per_second"]), f(r_u["particle_steps_per_second"])))
print("| Brazilian particle-steps/s, one thread | %.3g | %.3g |" % (f(y_b["particle_steps_per_second"]), f(r_b["particle_steps_per_second"])))
PY
