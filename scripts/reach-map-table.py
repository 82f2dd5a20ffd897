"""The reach map's table and plot from its RESULT files (scripts/reach-map.sh writes them).

usage: python3 scripts/reach-map-table.py OUT
Reads OUT/runs/g<gamma>_q<ratio>_s<seed>_{ucs,brazilian}.result.yaml (and _prism_ucs, _triaxial
with SIGMA_3, for the Hoek-Brown m); writes OUT/runs.csv (one
row per packing), OUT/map.md (per point: means, sigma_c/sigma_t with its standard error, the
discs that did not split from their centre) and OUT/map.png (gnuplot, where present).
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ensemble_stats import mean_sd  # noqa: E402

NAME = re.compile(
    r"g([0-9.]+)_q([0-9.]+)_s(\d+)_(ucs|brazilian|prism_ucs|triaxial)\.result\.yaml$")


def hoek_brown_m(sigma_c, sigma_3, sigma_1):
    """Intact Hoek-Brown m for sigma_1 at sigma_3 (calibrate/hoek_brown.hpp)."""
    deviator = (sigma_1 - sigma_3) / sigma_c
    return (deviator * deviator - 1.0) * sigma_c / sigma_3


def scalar(path, key):
    """A top-level scalar of a RESULT.yaml (the files are flat where these keys are)."""
    with open(path) as f:
        for line in f:
            if line.startswith(key + ":"):
                return line.split(":", 1)[1].split("#")[0].strip()
    return None


def main(out):
    runs = {}
    for name in sorted(os.listdir(os.path.join(out, "runs"))):
        m = NAME.match(name)
        if not m:
            continue
        gamma, ratio, seed, test = float(m[1]), float(m[2]), int(m[3]), m[4]
        path = os.path.join(out, "runs", name)
        row = runs.setdefault((gamma, ratio, seed), {})
        if test == "ucs":
            for key in ("sigma_c", "E", "nu", "bonds", "particles"):
                row[key] = float(scalar(path, key))
        elif test == "brazilian":
            row["sigma_t"] = float(scalar(path, "sigma_t"))
            row["centre_split"] = scalar(path, "centre_split") == "true"
        elif test == "prism_ucs":
            row["prism_sigma_c"] = float(scalar(path, "sigma_c"))
        else:
            row["sigma_1"] = float(scalar(path, "sigma_1"))
            row["sigma_3"] = float(scalar(path, "sigma_3"))
    with open(os.path.join(out, "runs.csv"), "w") as f:
        f.write("gamma,strength_ratio,seed,E_Pa,nu,sigma_c_Pa,sigma_t_Pa,centre_split\n")
        for (g, q, s), r in sorted(runs.items()):
            if "sigma_c" in r and "sigma_t" in r:
                f.write("%g,%g,%d,%.6g,%.5f,%.6g,%.6g,%d\n" % (
                    g, q, s, r["E"], r["nu"], r["sigma_c"], r["sigma_t"], r["centre_split"]))
    points = sorted({(g, q) for g, q, _ in runs})
    confined = any("sigma_1" in r for r in runs.values())
    lines = ["| γ | R_T/R_n | packings | coordination | E [GPa] | ν | σc [MPa] | σt [MPa] | "
             "σc/σt | off-centre discs |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- "
             "| --- |"]
    if confined:  # the prisms' Hoek-Brown m, sigma_1 at sigma_3 against the unconfined prism
        lines[0] += " Hoek–Brown m (prisms) |"
        lines[1] += " --- |"
    plot = []
    for g, q in points:
        rows = [r for (gg, qq, _), r in runs.items() if (gg, qq) == (g, q)
                and "sigma_c" in r and "sigma_t" in r]
        if not rows:
            continue
        split = [r for r in rows if r["centre_split"]]
        E = mean_sd([r["E"] / 1e9 for r in rows])
        nu = mean_sd([r["nu"] for r in rows])
        c = mean_sd([r["sigma_c"] / 1e6 for r in rows])
        t = mean_sd([r["sigma_t"] / 1e6 for r in split]) if split else (float("nan"), 0, 0)
        ratio = c[0] / t[0]
        error = ratio * ((c[2] / c[0]) ** 2 + (t[2] / t[0]) ** 2) ** 0.5
        z = sum(2 * r["bonds"] / r["particles"] for r in rows) / len(rows)
        lines.append("| %.2f | %g | %d | %.2f | %.2f ± %.2f | %.3f ± %.3f | %.1f ± %.1f | "
                     "%.2f ± %.2f | **%.2f ± %.2f** | %d |" % (
                         g, q, len(rows), z, E[0], E[2], nu[0], nu[2], c[0], c[2], t[0], t[2],
                         ratio, error, len(rows) - len(split)))
        if confined:
            both = [r for (gg, qq, _), r in runs.items() if (gg, qq) == (g, q)
                    and "sigma_1" in r and "prism_sigma_c" in r]
            m = mean_sd([hoek_brown_m(r["prism_sigma_c"], r["sigma_3"], r["sigma_1"])
                         for r in both]) if both else (float("nan"), 0, 0)
            lines[-1] += " %.1f ± %.1f |" % (m[0], m[2])
        plot.append((g, q, ratio, error))
    with open(os.path.join(out, "map.md"), "w") as f:
        f.write("\n".join(lines) + "\n\n(mean ± standard error over the packings; σt over the "
                "discs that split from their centre)\n")
    print("\n".join(lines))
    data = os.path.join(out, "map.dat")
    with open(data, "w") as f:
        for q in sorted({p[1] for p in plot}):
            for g, qq, ratio, error in plot:
                if qq == q:
                    f.write("%g %g %g\n" % (g, ratio, error))
            f.write("\n\n")
    ratios = sorted({p[1] for p in plot})
    script = ("set terminal pngcairo size 800,500; set output '%s'; set xlabel 'interaction "
              "range gamma'; set ylabel 'sigma_c / sigma_t'; set key top left; "
              "set yrange [0:*]; plot " % os.path.join(out, "map.png"))
    script += ", ".join("'%s' index %d with yerrorlines title 'R_T/R_n = %g'" % (data, k, q)
                        for k, q in enumerate(ratios))
    try:
        subprocess.run(["gnuplot", "-e", script], check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print("reach-map: no plot (%s)" % e, file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
