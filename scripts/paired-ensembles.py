#!/usr/bin/env python3
"""Paired comparison of two cutting ensembles (CSV rows of scripts/cutting-ensemble.sh).

usage: scripts/paired-ensembles.py BASE.csv BASE_VARIANT OTHER.csv OTHER_VARIANT

Pairs the two variants' cuts on the packings both have, and prints for the mean cutting and
normal forces: each variant's mean +- standard error, the paired change (each packing's
ratio, then the average, +- its standard error and per-packing scatter), the ratio of the
means +- its standard error (both means' errors and their correlation) and the correlation
over the packings. Where both files have the disc's pass-1 columns (first_cutting_N,
first_normal_N), the same for pass 1 and for the two passes' mean per packing (the passes do
not interact at the disc case's 60 mm spacing: docs/cutting.md, "Stop 42"). docs/cutting.md,
"Stop 28", was made with
  scripts/paired-ensembles.py data/benchmark/cutting_ensemble_boundary150.csv nosleep \\
      data/benchmark/cutting_ensemble_absorbing150.csv absorbing
"""
import csv
import sys

from ensemble_stats import mean_sd, ratio_of_means


def rows(path, variant):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    return {int(r["seed"]): r for r in csv.DictReader(lines) if r["variant"] == variant}


def forces(passes):
    """(columns averaged per packing, label) of each force to compare."""
    last = [(("cutting_N",), "cutting"), (("normal_N",), "normal")]
    if not passes:
        return last
    return [
        (("cutting_N",), "cutting, last pass"),
        (("normal_N",), "normal, last pass"),
        (("first_cutting_N",), "cutting, pass 1"),
        (("first_normal_N",), "normal, pass 1"),
        (("cutting_N", "first_cutting_N"), "cutting, both passes"),
        (("normal_N", "first_normal_N"), "normal, both passes"),
    ]


def value(row, columns):
    return sum(float(row[c]) for c in columns) / len(columns)


def comparison(b, o, base_name, other_name):
    mb, _, eb = mean_sd(b)
    mo, _, eo = mean_sd(o)
    mr, sr, er = mean_sd([y / x - 1.0 for x, y in zip(b, o)])
    _, ratio_error, corr = ratio_of_means(b, o)
    return (f"{base_name} {mb / 1e3:.2f} +- {eb / 1e3:.2f} kN, {other_name} "
            f"{mo / 1e3:.2f} +- {eo / 1e3:.2f} kN; paired {100 * mr:+.1f} +- {100 * er:.1f} % "
            f"(per packing {100 * sr:.1f} %), ratio of means {100 * (mo / mb - 1):+.1f} +- "
            f"{100 * ratio_error:.1f} %, correlation {corr:.2f}")


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__)
    base, other = rows(argv[1], argv[2]), rows(argv[3], argv[4])
    seeds = sorted(set(base) & set(other))
    if len(seeds) < 2:
        sys.exit("paired-ensembles: fewer than two packings in common")
    print(f"{argv[4]} against {argv[2]}: {len(seeds)} packings, {seeds[0]}-{seeds[-1]}")
    paired_rows = [base[s] for s in seeds] + [other[s] for s in seeds]
    passes = all(r.get("first_cutting_N") for r in paired_rows)
    for columns, name in forces(passes):
        b = [value(base[s], columns) for s in seeds]
        o = [value(other[s], columns) for s in seeds]
        print(f"  {name}: " + comparison(b, o, argv[2], argv[4]))
    walls = [float(other[s]["wall_s"]) for s in seeds]
    print(f"  {argv[4]} wall per cut: {min(walls):.0f}-{max(walls):.0f} s, "
          f"mean {sum(walls) / len(walls):.0f} s")
    for column in ("side_clearance_m", "bottom_clearance_m"):
        v = [float(other[s][column]) * 1e3 for s in seeds if other[s].get(column)]
        if v:
            print(f"  {argv[4]} {column[:-2]}: {min(v):.1f} to {max(v):.1f} mm")


if __name__ == "__main__":
    main(sys.argv)
