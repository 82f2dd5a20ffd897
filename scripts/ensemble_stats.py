"""Statistics shared by the ensemble comparisons (paired-ensembles.py, trend-compare.py)."""
import math


def mean_sd(x):
    """(mean, standard deviation, standard error of the mean); no spread for one value."""
    m = sum(x) / len(x)
    if len(x) < 2:
        return m, 0.0, 0.0
    sd = math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))
    return m, sd, sd / math.sqrt(len(x))


def ratio_of_means(base, other):
    """(mean(other) / mean(base) - 1, the ratio's relative standard error, the correlation of
    the pairs). The error is first order in both means' relative errors, less their covariance
    over the pairs (the same packing cut twice)."""
    mb, sb, eb = mean_sd(base)
    mo, so, eo = mean_sd(other)
    corr = 0.0
    if len(base) > 1 and sb > 0 and so > 0:
        corr = sum((x - mb) * (y - mo) for x, y in zip(base, other)) / ((len(base) - 1) * sb * so)
    relative = (eb / mb) ** 2 + (eo / mo) ** 2 - 2 * corr * (eb / mb) * (eo / mo)
    return mo / mb - 1.0, math.sqrt(max(0.0, relative)), corr
