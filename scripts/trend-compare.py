#!/usr/bin/env python3
"""Compares one trend study cut twice (CSVs of scripts/cutting-trend-ensembles.sh, one row per
cut: the study's value, seed, forces...), point by point, on the packings both have.

usage: scripts/trend-compare.py OLD.csv NEW.csv

For every value of the study (depth, attack angle, spacing) and every force column both files
have (cutting_N or rolling_N, normal_N, and the disc's first_rolling_N, first_normal_N), prints
each file's mean +- standard error and the ratio of the means - 1 +- its standard error, which
counts both means' errors and their correlation over the packings (the same seed packs the same
block as long as the packing generator is unchanged). docs/cutting.md, "Stop 52", was made with
  scripts/trend-compare.py data/benchmark/cutting_depth150.csv \\
      data/benchmark/trends_stop52/cutting_depth150.csv
"""
import csv
import sys

from ensemble_stats import mean_sd, ratio_of_means

FORCES = ["cutting_N", "rolling_N", "normal_N", "first_rolling_N", "first_normal_N"]


def read(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    reader = csv.DictReader(lines)
    study = reader.fieldnames[0]
    table = {}
    for r in reader:
        table.setdefault(float(r[study]), {})[int(r["seed"])] = r
    return study, reader.fieldnames, table


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    study, old_fields, old = read(argv[1])
    _, new_fields, new = read(argv[2])
    columns = [c for c in FORCES if c in old_fields and c in new_fields]
    print(f"{study}: {argv[1]} -> {argv[2]}")
    for point in sorted(set(old) & set(new)):
        seeds = sorted(set(old[point]) & set(new[point]))
        for c in columns:
            a = [float(old[point][s][c]) for s in seeds]
            b = [float(new[point][s][c]) for s in seeds]
            (ma, _, ea), (mb, _, eb) = mean_sd(a), mean_sd(b)
            change, relative, _ = ratio_of_means(a, b)
            error = relative * (1.0 + change)  # of the ratio itself
            print(f"  {point:g}  {c:16s} old {ma / 1e3:7.2f} +- {ea / 1e3:5.2f} kN   "
                  f"new {mb / 1e3:7.2f} +- {eb / 1e3:5.2f} kN   "
                  f"change {100 * change:+6.1f} +- {100 * error:4.1f} %   ({len(seeds)} packings)")


if __name__ == "__main__":
    main(sys.argv)
