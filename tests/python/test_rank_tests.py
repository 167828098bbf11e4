"""The rank tests written out (harmonav.experiments._rank_tests) against SciPy's, over random
samples: with and without ties and zeros, small and large, near and far from significance."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import special, stats

from harmonav.experiments import _rank_tests as rt


def _close(a: float, b: float, rel: float = 1e-10, eps: float = 1e-300) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= rel * max(abs(a), abs(b)) + eps


def _samples(rng, n: int, tied: bool) -> np.ndarray:
    x = rng.normal(rng.uniform(-1, 1), 1.0, n)
    return np.round(x, 1) if tied else x


@pytest.mark.parametrize("seed", range(40))
def test_wilcoxon_matches_scipy(seed):
    rng = np.random.default_rng(seed)
    for n in (2, 3, 5, 8, 10, 13, 20, 30, 50, 51, 80):
        for tied in (False, True):
            d = _samples(rng, n, tied)
            if tied and n > 4:
                d[: n // 4] = 0.0  # zeros, dropped
            has_ties = len(np.unique(np.abs(d[d != 0]))) < np.count_nonzero(d) or np.any(d == 0)
            method = "asymptotic" if has_ties else "auto"
            if np.count_nonzero(d) == 0:
                continue
            ours = rt.wilcoxon_p(d, method)
            theirs = float(stats.wilcoxon(d, zero_method="wilcox", method=method).pvalue)
            assert _close(ours, theirs), (n, tied, ours, theirs)
            if not has_ties:
                # SciPy sums its null distribution in floating point: p of 1e-9 agree to 1e-15
                exact = float(stats.wilcoxon(d, method="exact").pvalue)
                assert _close(rt.wilcoxon_p(d, "exact"), exact, eps=1e-14), (n, exact)


def test_wilcoxon_extremes():
    d = np.arange(1.0, 21.0)  # every difference positive: the smallest exact p, 2 / 2^20
    assert rt.wilcoxon_p(d, "exact") == pytest.approx(2.0 / 2**20, rel=1e-14)
    assert rt.wilcoxon_p(np.array([1.0, -1.0]), "exact") == 1.0
    assert math.isnan(rt.wilcoxon_p(np.array([])))
    with pytest.raises(ValueError, match="method"):
        rt.wilcoxon_p(d, "permutation")


@pytest.mark.parametrize("seed", range(30))
def test_friedman_matches_scipy(seed):
    rng = np.random.default_rng(100 + seed)
    k, n = rng.integers(3, 19), rng.integers(2, 30)
    data = rng.normal(0.0, 1.0, (n, k)) + rng.uniform(0, 1.5) * np.arange(k) / k
    if seed % 2:
        data = np.round(data, 0)  # ties within blocks
    cols = [data[:, j] for j in range(k)]
    stat, p = rt.friedman(cols)
    ref = stats.friedmanchisquare(*cols)
    assert _close(stat, float(ref.statistic), 1e-12)
    assert _close(p, float(ref.pvalue)), (k, n, p, ref.pvalue)


@pytest.mark.parametrize("seed", range(30))
def test_brown_forsythe_matches_scipy(seed):
    rng = np.random.default_rng(200 + seed)
    x = rng.normal(0.0, 1.0, rng.integers(2, 40))
    y = rng.normal(0.0, rng.uniform(0.2, 5.0), rng.integers(2, 40))
    assert _close(rt.levene_median_p(x, y), float(stats.levene(x, y, center="median").pvalue))
    z = rng.normal(0.0, 2.0, 7)
    assert _close(rt.levene_median_p(x, y, z), float(stats.levene(x, y, z, center="median").pvalue))


def test_tails_match_scipy_special():
    for df in (1, 2, 3, 5, 17, 40, 101):
        for x in (1e-6, 0.1, 1.0, df - 1.0, df + 0.5, 3.0 * df, 10.0 * df + 50.0):
            if x > 0:
                assert _close(rt.chi2_sf(x, df), float(special.chdtrc(df, x)), 1e-10), (df, x)
    for d1, d2 in ((1, 1), (1, 8), (2, 18), (3, 60), (17, 5)):
        for x in (1e-4, 0.3, 1.0, 2.5, 9.0, 80.0):
            assert _close(rt.f_sf(x, d1, d2), float(special.fdtrc(d1, d2, x)), 1e-10), (d1, d2, x)
    assert rt.chi2_sf(0.0, 3) == 1.0 and rt.chi2_sf(math.inf, 3) == 0.0
    assert math.isnan(rt.f_sf(math.nan, 1, 2))


def test_rankdata_matches_scipy():
    rng = np.random.default_rng(7)
    a = np.round(rng.normal(0, 2, 200))
    assert np.array_equal(rt.rankdata(a), stats.rankdata(a))
