"""The rank tests the campaign statistics use, written out: the Wilcoxon signed-rank test (exact
null distribution, or the normal approximation with tie correction), the Friedman test, the
Brown-Forsythe test of equal spread (Levene's test about the median), and the tail
probabilities they need (normal, chi-squared, F).

They compute what ``scipy.stats.wilcoxon`` (zero_method="wilcox", correction=False),
``friedmanchisquare`` and ``levene(center="median")`` compute, to about 1e-12 relative
(tests/python/test_rank_tests.py compares them with SciPy over random samples), without
importing ``scipy.stats``: that import takes about 0.6 s, a share of the whole
``reproduce table2`` command's budget, and the calls about 1 ms each.
"""

from __future__ import annotations

import functools
import math

import numpy as np

__all__ = ["chi2_sf", "f_sf", "friedman", "levene_median_p", "normal_sf", "rankdata", "wilcoxon_p"]

_EPS = 1e-16
_TINY = 1e-300
_MAX_ITER = 1000


def normal_sf(z: float) -> float:
    """P(Z > z) for a standard normal Z."""
    return 0.5 * math.erfc(z / math.sqrt(2.0))


def _gamma_p_series(a: float, x: float) -> float:
    """The regularised lower incomplete gamma P(a, x) by its series (x < a + 1)."""
    term = total = 1.0 / a
    ap = a
    for _ in range(_MAX_ITER):
        ap += 1.0
        term *= x / ap
        total += term
        if abs(term) < abs(total) * _EPS:
            break
    return total * math.exp(-x + a * math.log(x) - math.lgamma(a))


def _lentz_step(an: float, bn: float, c: float, d: float) -> tuple[float, float, float]:
    """One term an / (bn + ...) of a continued fraction by the modified Lentz method: (c, d, the
    factor the value so far is multiplied by)."""
    d = bn + an * d
    d = _TINY if abs(d) < _TINY else d
    c = bn + an / c
    c = _TINY if abs(c) < _TINY else c
    d = 1.0 / d
    return c, d, d * c


def _gamma_q_fraction(a: float, x: float) -> float:
    """The regularised upper incomplete gamma Q(a, x) by its continued fraction (x >= a + 1)."""
    b = x + 1.0 - a
    c = 1.0 / _TINY
    d = 1.0 / b
    h = d
    for i in range(1, _MAX_ITER):
        b += 2.0
        c, d, delta = _lentz_step(-i * (i - a), b, c, d)
        h *= delta
        if abs(delta - 1.0) < _EPS:
            break
    return math.exp(-x + a * math.log(x) - math.lgamma(a)) * h


def chi2_sf(x: float, df: float) -> float:
    """P(X > x) for X chi-squared with `df` degrees of freedom."""
    if math.isnan(x) or not df > 0:
        return math.nan
    if x <= 0.0:
        return 1.0
    if math.isinf(x):
        return 0.0
    a, h = 0.5 * df, 0.5 * x
    return 1.0 - _gamma_p_series(a, h) if h < a + 1.0 else _gamma_q_fraction(a, h)


def _beta_fraction(a: float, b: float, x: float) -> float:
    """The continued fraction of the incomplete beta function (modified Lentz)."""
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c = 1.0
    d = 1.0 - qab * x / qap
    d = _TINY if abs(d) < _TINY else d
    d = 1.0 / d
    h = d
    for m in range(1, _MAX_ITER):
        m2 = 2 * m
        c, d, delta = _lentz_step(m * (b - m) * x / ((qam + m2) * (a + m2)), 1.0, c, d)
        h *= delta
        c, d, delta = _lentz_step(-(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)), 1.0, c, d)
        h *= delta
        if abs(delta - 1.0) < _EPS:
            break
    return h


def _betainc(a: float, b: float, x: float) -> float:
    """The regularised incomplete beta function I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    front = math.exp(
        math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    )
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _beta_fraction(a, b, x) / a
    return 1.0 - front * _beta_fraction(b, a, 1.0 - x) / b


def f_sf(x: float, dfn: float, dfd: float) -> float:
    """P(F > x) for F with (dfn, dfd) degrees of freedom."""
    if math.isnan(x) or not (dfn > 0 and dfd > 0):
        return math.nan
    if x <= 0.0:
        return 1.0
    if math.isinf(x):
        return 0.0
    return _betainc(0.5 * dfd, 0.5 * dfn, dfd / (dfd + dfn * x))


def _tie_groups(sorted_values: np.ndarray) -> np.ndarray:
    """The sizes of the runs of equal values in a sorted array."""
    if sorted_values.size == 0:
        return np.zeros(0, dtype=np.int64)
    starts = np.flatnonzero(np.r_[True, sorted_values[1:] != sorted_values[:-1]])
    return np.diff(np.r_[starts, sorted_values.size])


def rankdata(a) -> np.ndarray:
    """Ranks 1..n of `a`, ties given the mean of their ranks."""
    a = np.asarray(a, dtype=float).ravel()
    order = np.argsort(a, kind="mergesort")
    sizes = _tie_groups(a[order])
    ends = np.cumsum(sizes)
    mean_rank = ends - 0.5 * (sizes - 1)
    ranks = np.empty(a.size)
    ranks[order] = np.repeat(mean_rank, sizes)
    return ranks


@functools.lru_cache(maxsize=64)
def _signed_rank_counts(n: int) -> tuple[int, ...]:
    """For each rank sum 0..n(n+1)/2 the number of the 2^n sign patterns of ranks 1..n giving it."""
    counts = [1] + [0] * (n * (n + 1) // 2)
    top = 0
    for k in range(1, n + 1):
        top += k
        for s in range(top, k - 1, -1):
            counts[s] += counts[s - k]
    return tuple(counts)


def wilcoxon_p(d, method: str = "auto") -> float:
    """Two-sided p of the Wilcoxon signed-rank test of the differences `d` (zeros dropped).

    ``method``: "exact" (the exact null distribution of the positive rank sum; it holds without
    ties), "asymptotic" (the normal approximation with tie correction, no continuity
    correction) or "auto" (exact up to 50 differences when there are neither ties nor zeros,
    else asymptotic; SciPy's "auto" runs a permutation test on tied samples of 13 or fewer,
    which the callers here never ask for)."""
    d = np.asarray(d, dtype=float).ravel()
    if d.size == 0 or np.isnan(d).any():
        return math.nan
    zeros = int(np.count_nonzero(d == 0))
    nz = d[d != 0]
    n = nz.size
    ranks = rankdata(np.abs(nz))
    r_plus = float(ranks[nz > 0].sum())
    ties = _tie_groups(np.sort(np.abs(nz)))
    if method == "auto":
        method = "exact" if d.size <= 50 and zeros == 0 and not (ties > 1).any() else "asymptotic"
    if method == "exact":
        counts = _signed_rank_counts(n)
        total = 2**n
        lo, hi = math.ceil(r_plus), math.floor(r_plus)
        cdf = sum(counts[: lo + 1]) / total  # P(T <= ceil(r+))
        sf = sum(counts[hi:]) / total  # P(T >= floor(r+))
        return min(1.0, 2.0 * min(sf, cdf))
    if method != "asymptotic":
        raise ValueError(f"method must be 'auto', 'exact' or 'asymptotic', got {method!r}")
    mean = n * (n + 1) * 0.25
    var = (n * (n + 1) * (2 * n + 1) - float(np.sum(ties.astype(float) ** 3 - ties)) / 2.0) / 24.0
    if not var > 0:
        return math.nan
    z = (r_plus - mean) / math.sqrt(var)
    return 2.0 * normal_sf(abs(z))


def friedman(columns) -> tuple[float, float]:
    """(statistic, p) of the Friedman test: `columns` the k treatments, each over the same n blocks."""
    data = np.column_stack([np.asarray(c, dtype=float) for c in columns])
    n, k = data.shape
    if k < 3:
        raise ValueError(f"the Friedman test needs at least 3 treatments, got {k}")
    ranks = np.apply_along_axis(rankdata, 1, data)
    ties = sum(
        float(np.sum(t * (t * t - 1.0))) for t in (_tie_groups(np.sort(row)).astype(float) for row in data)
    )
    c = 1.0 - ties / (k * (k * k - 1) * n)
    ssbn = float(np.sum(ranks.sum(axis=0) ** 2))
    with np.errstate(divide="ignore", invalid="ignore"):
        statistic = float(np.float64(12.0 / (k * n * (k + 1)) * ssbn - 3 * n * (k + 1)) / np.float64(c))
    return statistic, chi2_sf(statistic, k - 1)


def levene_median_p(*samples) -> float:
    """p of the Brown-Forsythe test (Levene's about each sample's median) that the samples' spreads are equal."""
    samples = [np.asarray(s, dtype=float).ravel() for s in samples]
    k = len(samples)
    if k < 2:
        raise ValueError("the test needs at least two samples")
    sizes = [s.size for s in samples]
    total = sum(sizes)
    z = [np.abs(s - np.median(s)) for s in samples]
    zbar_i = [float(np.mean(zi)) for zi in z]
    zbar = sum(ni * zb for ni, zb in zip(sizes, zbar_i, strict=True)) / total
    numer = (total - k) * sum(ni * (zb - zbar) ** 2 for ni, zb in zip(sizes, zbar_i, strict=True))
    denom = (k - 1.0) * sum(float(np.sum((zi - zb) ** 2)) for zi, zb in zip(z, zbar_i, strict=True))
    if not denom > 0 or not math.isfinite(numer):
        return math.nan
    return f_sf(numer / denom, k - 1.0, float(total - k))
