#!/usr/bin/env python3
"""Rows of data/benchmark/cutting_estimate_cases.csv from one ensemble folder.

usage: scripts/ensemble-result-rows.py FOLDER VARIANT_IN_FOLDER ROW_NAME

FOLDER is scripts/cutting-ensemble.sh's output. Each row takes the ensemble.csv columns and
adds from that cut's RESULT.yaml the first pass's mean forces (disc cuts, which make two
passes), the deepest tool overlap, the spheres and the steps. Prints CSV rows without a header.
"""
import csv
import re
import sys


def field(pattern, text):
    match = re.search(pattern, text)
    if not match:
        sys.exit(f"ensemble-result-rows: no match for {pattern!r}")
    return match


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    folder, variant, name = sys.argv[1:4]
    with open(f"{folder}/ensemble.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["variant"] == variant]
    for r in rows:
        with open(f"{folder}/{variant}_seed{r['seed']}.yaml") as f:
            result = f.read()
        passes = re.findall(r"\n  - y: [^\n]*\n    travel: [^\n]*\n    mean: \{cutting: ([^,]+), "
                            r"normal: ([^,]+),", result)
        first = passes[0] if len(passes) > 1 else ("", "")
        print(",".join([name, r["seed"], r["cutting_N"], r["normal_N"], r["side_N"], r["wall_s"],
                        r["damage_lateral_m"], r["damage_depth_m"], r["side_clearance_m"],
                        r["bottom_clearance_m"], first[0], first[1],
                        field(r"deepest_overlap: ([0-9.e+-]+)", result).group(1),
                        field(r"block: \{particles: (\d+)", result).group(1),
                        field(r"cost: \{steps: (\d+)", result).group(1)]))


if __name__ == "__main__":
    main()
