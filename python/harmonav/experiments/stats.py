"""The statistics the paper says it lacks: pairwise Wilcoxon signed-rank tests with Holm's
correction and a Friedman test across configurations (runs paired by their seed)."""

from __future__ import annotations

import itertools

import numpy as np
from scipy import stats

__all__ = ["friedman_test", "holm", "pairwise_wilcoxon", "stats_markdown"]


def _matrix(records: list[dict], names: list[str], key: str = "test_iae") -> tuple[np.ndarray, list[int]]:
    """(runs x configurations) of `key`, over the run indices every configuration has."""
    by = {n: {r["run"]: r[key] for r in records if r["configuration"] == n} for n in names}
    runs = sorted(set.intersection(*(set(v) for v in by.values()))) if by else []
    return np.array([[by[n][i] for n in names] for i in runs], dtype=float), runs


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
    """Every pair (A, B): two-sided Wilcoxon signed-rank test on the paired runs, Holm-adjusted."""
    M, runs = _matrix(records, names, key)
    rows = []
    for a, b in itertools.combinations(range(len(names)), 2):
        x, y = M[:, a], M[:, b]
        d = x - y
        if len(runs) < 2 or np.all(d == 0) or not np.all(np.isfinite(d)):
            p = 1.0
        else:
            p = float(stats.wilcoxon(x, y, zero_method="wilcox", alternative="two-sided").pvalue)
        rows.append(
            {
                "a": names[a],
                "b": names[b],
                "median_a": float(np.median(x)) if len(x) else float("nan"),
                "median_b": float(np.median(y)) if len(y) else float("nan"),
                "p": p,
                "runs": len(runs),
            }
        )
    for row, adj in zip(rows, holm([r["p"] for r in rows]), strict=True):
        row["p_holm"] = adj
        row["better"] = row["a"] if row["median_a"] < row["median_b"] else row["b"]
    return rows


def friedman_test(records: list[dict], names: list[str], key: str = "test_iae") -> dict:
    """Friedman test across the configurations (blocks: the run indices) and mean ranks."""
    M, runs = _matrix(records, names, key)
    if len(names) < 3 or len(runs) < 2:
        return {"statistic": float("nan"), "p": float("nan"), "runs": len(runs), "mean_ranks": {}}
    res = stats.friedmanchisquare(*[M[:, j] for j in range(len(names))])
    ranks = np.apply_along_axis(stats.rankdata, 1, M).mean(axis=0)
    return {
        "statistic": float(res.statistic),
        "p": float(res.pvalue),
        "runs": len(runs),
        "mean_ranks": {n: float(r) for n, r in zip(names, ranks, strict=True)},
    }


def stats_markdown(records: list[dict], names: list[str], alpha: float = 0.05) -> str:
    f = friedman_test(records, names)
    lines = [
        f"Friedman test over {len(names)} configurations and {f['runs']} paired runs: "
        f"chi2 = {f['statistic']:.3f}, p = {f['p']:.3g}",
        "",
        "| configuration | mean rank (1 = best) |",
        "|---|---|",
    ]
    for n, r in sorted(f["mean_ranks"].items(), key=lambda kv: kv[1]):
        lines.append(f"| {n} | {r:.2f} |")
    pw = pairwise_wilcoxon(records, names)
    significant = [r for r in pw if r["p_holm"] < alpha]
    lines += [
        "",
        f"Pairwise Wilcoxon signed-rank tests (two-sided, Holm-corrected over {len(pw)} pairs), "
        f"{len(significant)} significant at {alpha}:",
        "",
        "| A | B | median A | median B | p | p (Holm) | better |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in sorted(pw, key=lambda r: r["p_holm"]):
        lines.append(
            f"| {r['a']} | {r['b']} | {r['median_a']:.4f} | {r['median_b']:.4f} | {r['p']:.3g} | "
            f"{r['p_holm']:.3g} | {r['better'] if r['p_holm'] < alpha else '(no difference shown)'} |"
        )
    return "\n".join(lines)
