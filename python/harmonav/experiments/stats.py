"""The statistics the paper says it lacks: pairwise Wilcoxon signed-rank tests with Holm's
correction and a Friedman test across configurations (runs paired by their seed)."""

from __future__ import annotations

import itertools

import numpy as np

from ._rank_tests import friedman, rankdata, wilcoxon_p

__all__ = [
    "campaign_statistics_markdown",
    "friedman_test",
    "holm",
    "metric",
    "pairwise_wilcoxon",
    "stats_markdown",
]


def metric(record: dict, key: str) -> float:
    """The value of `key` in a run's record: a field ("test_iae"), or "env:WORLD" for the
    navigation IAE in that world (+inf when the run did not reach the goal, NaN when the
    world was not navigated)."""
    if key.startswith("env:"):
        from .navigation import environment_iae

        return environment_iae(record, key[4:])
    return float(record[key])


def _matrix(records: list[dict], names: list[str], key: str = "test_iae") -> tuple[np.ndarray, list[int]]:
    """(runs x configurations) of `key`, over the run indices every configuration has (NaN: not there)."""
    by = {
        n: {r["run"]: v for r in records if r["configuration"] == n if not np.isnan(v := metric(r, key))}
        for n in names
    }
    runs = sorted(set.intersection(*(set(v) for v in by.values()))) if by else []
    return np.array([[by[n][i] for n in names] for i in runs], dtype=float), runs


def _differences(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """x - y where +inf (a failed run) is worse than any finite value: two failures tie (0), a
    failure against a finite value differs by more than any finite difference."""
    with np.errstate(invalid="ignore"):
        d = np.where(np.isinf(x) & np.isinf(y), 0.0, x - y)
    finite = np.isfinite(d)
    big = (np.max(np.abs(d[finite])) if finite.any() else 0.0) + 1.0
    return np.where(finite, d, np.sign(np.nan_to_num(d, nan=0.0, posinf=1.0, neginf=-1.0)) * big)


def holm(pvalues: list[float]) -> list[float]:
    """Holm-Bonferroni adjusted p-values (step-down, monotone, capped at 1)."""
    p = np.asarray(pvalues, dtype=float)
    m = len(p)
    order = np.argsort(p, kind="stable")
    adjusted = np.empty(m)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[i]))
        adjusted[i] = running
    return adjusted.tolist()


def pairwise_wilcoxon(records: list[dict], names: list[str], key: str = "test_iae") -> list[dict]:
    """Every pair (A, B): two-sided Wilcoxon signed-rank test on the paired runs, Holm-adjusted.

    ``key``: see :func:`metric`; a run that failed (+inf) is worse than any that did not
    (:func:`_differences`)."""
    M, runs = _matrix(records, names, key)
    rows = []
    for a, b in itertools.combinations(range(len(names)), 2):
        x, y = M[:, a], M[:, b]
        d = _differences(x, y)
        if len(runs) < 2 or np.all(d == 0) or not np.all(np.isfinite(d)):
            p = 1.0
        else:
            # ties or zeros (failed runs on both sides, equal penalties): the normal approximation
            # with tie correction (the exact null does not hold, and a permutation test is slow)
            nz = d[d != 0]
            tied = len(nz) < len(d) or len(np.unique(np.abs(nz))) < len(nz)
            p = wilcoxon_p(d, "asymptotic" if tied else "auto")
        ma = float(np.median(x)) if len(x) else float("nan")
        mb = float(np.median(y)) if len(y) else float("nan")
        if ma != mb:
            better = names[a] if ma < mb else names[b]
        else:  # equal medians (for instance both runs failed more often than not): the signs decide
            sign = float(np.sum(np.sign(d)))
            better = names[a] if sign < 0 else names[b] if sign > 0 else "-"
        rows.append(
            {
                "a": names[a],
                "b": names[b],
                "median_a": ma,
                "median_b": mb,
                "p": p,
                "runs": len(runs),
                "better": better,
            }
        )
    for row, adj in zip(rows, holm([r["p"] for r in rows]), strict=True):
        row["p_holm"] = adj
    return rows


def friedman_test(records: list[dict], names: list[str], key: str = "test_iae") -> dict:
    """Friedman test across the configurations (blocks: the run indices) and mean ranks
    (+inf, a failed run, ranks last in its block)."""
    M, runs = _matrix(records, names, key)
    nan = {"statistic": float("nan"), "p": float("nan"), "runs": len(runs), "mean_ranks": {}}
    if len(names) < 3 or len(runs) < 2:
        return nan
    ranks = np.apply_along_axis(rankdata, 1, M)
    if np.all(ranks == ranks[:, :1]):  # every block one tie (e.g. every run failed): nothing to test
        return {**nan, "mean_ranks": {n: float(r) for n, r in zip(names, ranks.mean(axis=0), strict=True)}}
    statistic, p = friedman([ranks[:, j] for j in range(len(names))])
    return {
        "statistic": statistic,
        "p": p,
        "runs": len(runs),
        "mean_ranks": {n: float(r) for n, r in zip(names, ranks.mean(axis=0), strict=True)},
    }


def stats_markdown(
    records: list[dict],
    names: list[str],
    alpha: float = 0.05,
    key: str = "test_iae",
    title: str = "",
    significant_only: bool = False,
) -> str:
    """Friedman and pairwise Wilcoxon-Holm results for one measure, as Markdown.

    ``significant_only``: the pairwise table lists only the pairs significant at `alpha`
    (and is left out when there are none), for a console."""
    f = friedman_test(records, names, key)
    lines = [f"### {title}", ""] if title else []
    lines += [
        f"Friedman test over {len(names)} configurations and {f['runs']} paired runs: "
        f"chi2 = {f['statistic']:.3f}, p = {f['p']:.3g}",
        "",
        "| configuration | mean rank (1 = best) |",
        "|---|---|",
    ]
    for n, r in sorted(f["mean_ranks"].items(), key=lambda kv: kv[1]):
        lines.append(f"| {n} | {r:.2f} |")
    pw = pairwise_wilcoxon(records, names, key)
    significant = [r for r in pw if r["p_holm"] < alpha]
    lines += [
        "",
        f"Pairwise Wilcoxon signed-rank tests (two-sided, Holm-corrected over {len(pw)} pairs), "
        f"{len(significant)} significant at {alpha}:",
    ]
    shown = significant if significant_only else pw
    if shown:
        lines += [
            "",
            "| A | B | median A | median B | p | p (Holm) | better |",
            "|---|---|---|---|---|---|---|",
        ]
    for r in sorted(shown, key=lambda r: r["p_holm"]):
        lines.append(
            f"| {r['a']} | {r['b']} | {r['median_a']:.4f} | {r['median_b']:.4f} | {r['p']:.3g} | "
            f"{r['p_holm']:.3g} | {r['better'] if r['p_holm'] < alpha else '(no difference shown)'} |"
        )
    return "\n".join(lines)


def campaign_statistics_markdown(
    records: list[dict],
    names: list[str],
    environments: tuple[str, ...] = (),
    alpha: float = 0.05,
    significant_only: bool = False,
) -> str:
    """The statistics of a campaign: on the test IAE (simulation case study) and, for each
    navigated environment, on the navigation IAE (a run that did not reach the goal counts
    as worse than any that did). ``significant_only``: see :func:`stats_markdown`."""
    from .navigation import ENVIRONMENT_LABELS

    measures = [("test_iae", "Simulation case study (test references)")] + [
        (f"env:{w}", f"{ENVIRONMENT_LABELS.get(w, w)} ({w}, navigation IAE; not reached = worst)")
        for w in environments
    ]
    parts = [stats_markdown(records, names, alpha, key, title, significant_only) for key, title in measures]
    return "\n\n".join(parts)
