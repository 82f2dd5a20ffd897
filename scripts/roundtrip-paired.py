#!/usr/bin/env python3
"""The round trip's recovery, paired packing by packing.

usage: scripts/roundtrip-paired.py TRUTH.yaml PARAMS.yaml

TRUTH.yaml is `rockdem verify`'s report on the picked micro-parameters
(data/benchmark/roundtrip_truth.yaml), PARAMS.yaml the calibration made from it
(data/params/roundtrip.yaml). scripts/roundtrip-benchmark.sh verifies the calibration on the
truth's own packings, so each packing's change from the picked to the recovered rock cancels
that packing's draw: the paired mean and its standard error say how far the recovered rock is
from the picked one, which is what the round trip asks. PARAMS.yaml's own `noise:` block
compares the verification with the target as if that were exact, which for a round trip counts
the truth's packing noise twice. E and nu are paired with the full tests' values
(`achieved.elastic_packings.full_E`, `full_nu`) where the file has elastic packings.
Standard library only.
"""
import math
import re
import sys


def achieved_values(path):
    """{key: [per-packing values]} from the file's top-level `achieved:` block."""
    text = open(path).read()
    block = re.search(r"^achieved:\n((?:  .*\n)+)", text, re.M)
    if not block:
        sys.exit(f"{path}: no achieved: block")
    values = {}
    for line in block.group(1).splitlines():
        key = re.match(r"  (\w+): \{", line)
        if not key:
            continue
        for name, listed in re.findall(r"(\w+): \[([^\]]*)\]", line):
            numbers = [float(v) for v in listed.split(",") if v.strip()]
            values[key.group(1) if name == "values" else name] = numbers
    return values


def tolerances(path):
    line = re.search(r"^tolerance: \{([^}]*)\}", open(path).read(), re.M)
    return {k: float(v) for k, v in re.findall(r"(\w+): ([0-9.e+-]+)", line.group(1))}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    truth, recovered = achieved_values(sys.argv[1]), achieved_values(sys.argv[2])
    tolerance = tolerances(sys.argv[2])
    print("property   paired change (mean +- standard error)   per packing   resolves   within")
    print("  (resolves: two standard errors fit the tolerance; within: the mean and two standard")
    print("   errors lie inside it)")
    for key in ("E", "nu", "sigma_c", "sigma_t"):
        picked = truth[key]
        rec = recovered.get("full_" + key, recovered[key])[: len(picked)]
        if len(rec) < len(picked) or len(picked) < 2:
            sys.exit(f"{key}: {len(picked)} truth values against {len(rec)} recovered")
        absolute = key == "nu"
        change = [(b - a) if absolute else (b / a - 1.0) for a, b in zip(picked, rec)]
        n = len(change)
        mean = sum(change) / n
        sd = math.sqrt(sum((c - mean) ** 2 for c in change) / (n - 1))
        se = sd / math.sqrt(n)
        scale, unit = (1.0, "") if absolute else (100.0, " %")
        resolves = "yes" if 2 * se <= tolerance[key] else "no"
        within = "yes" if abs(mean) + 2 * se <= tolerance[key] else "no"
        print(f"{key:9s}  {scale * mean:+.4g} +- {scale * se:.3g}{unit} over {n} packings"
              f"   {scale * sd:.3g}{unit}   {resolves}   {within}")


if __name__ == "__main__":
    main()
