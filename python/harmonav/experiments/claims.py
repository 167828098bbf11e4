"""The paper's claims of sect. 4.4-5, tested one by one on a campaign's runs.

Each claim becomes a family of paired comparisons over the runs (run i of every
configuration shares its seed), tested two-sided and Holm-corrected within the family:

1. *Fixed structure: HASBA-Pref best* (sect. 4.4, Table 2): DyHS-HASBA-Pref against each
   of the other 8 fixed-structure configurations, on the test IAE.
2. *Variable structure: PSOBA best, HASBA-Con second* (sect. 4.4): PSOBA-V against the other
   8 variable-structure configurations, and DyHS-HASBA-Con-V against the 7 below PSOBA-V.
3. *DyHS beats PSO and GA* (sect. 4.4, 5): each DyHS configuration against the PSO and the
   GA configuration of the same strategy and structure (12 pairs).
4. *HASBA-Pref most consistent* (sect. 4.5, Table 1): the standard deviation of DyHS-HASBA-Pref
   against each other DyHS configuration of Table 1 (Brown-Forsythe tests of equal spread).
5. *Variable structure uses fewer MFs and rules* (sect. 4.4): the active rules of every
   variable-structure design against the 25 of the fixed structure, per optimiser.

Verdicts: "supported" (every comparison in the claimed direction and significant after
Holm), "direction only" (every comparison in the claimed direction, not all significant),
"contradicted" (a comparison significant against the claim), "not reproduced" (otherwise:
some comparison goes the other way, not significantly). The effect size of a comparison
is the median of the paired differences (claim's side minus the other; negative favours
the claim for IAE), with the matched-pairs rank-biserial correlation r in [-1, 1]
(-1: the claim's side better in every run); for spread, the ratio of standard deviations;
for rules, the median active rules against 25.
"""

from __future__ import annotations

import csv
import io
import math

import numpy as np

from ._rank_tests import levene_median_p, rankdata, wilcoxon_p
from .stats import holm

__all__ = ["CLAIMS", "claims_csv", "claims_markdown", "evaluate_claims"]

#: (identifier, the paper's words, where)
CLAIMS = (
    ("fixed_pref_best", "fixed structure: HASBA-Pref best", "sect. 4.4, Table 2"),
    (
        "variable_psoba_best_con_second",
        "variable structure: PSOBA best, HASBA-Con second",
        "sect. 4.4, Table 2",
    ),
    ("dyhs_beats_pso_ga", "DyHS beats PSO and GA", "sect. 4.4, 5"),
    ("pref_most_consistent", "HASBA-Pref most consistent (smallest std. dev.)", "sect. 4.5, Table 1"),
    ("variable_fewer_rules", "variable structure uses fewer MFs and rules", "sect. 4.4"),
)

ALPHA = 0.05


def _runs(records: list[dict], name: str, key: str) -> dict[int, float]:
    return {r["run"]: float(r[key]) for r in records if r["configuration"] == name}


def _paired(records, a: str, b: str, key: str = "test_iae") -> tuple[np.ndarray, np.ndarray]:
    ra, rb = _runs(records, a, key), _runs(records, b, key)
    common = sorted(set(ra) & set(rb))
    return np.array([ra[i] for i in common]), np.array([rb[i] for i in common])


def _wilcoxon(d: np.ndarray) -> float:
    d = d[np.isfinite(d)]
    if len(d) < 2 or np.all(d == 0):
        return 1.0
    nz = d[d != 0]
    tied = len(nz) < len(d) or len(np.unique(np.abs(nz))) < len(nz)
    return wilcoxon_p(d, "asymptotic" if tied else "auto")


def _rank_biserial(d: np.ndarray) -> float:
    """Matched-pairs rank-biserial correlation: (sum of ranks of positive - negative) / total."""
    d = d[np.isfinite(d) & (d != 0)]
    if len(d) == 0:
        return 0.0
    ranks = rankdata(np.abs(d))
    return float((ranks[d > 0].sum() - ranks[d < 0].sum()) / ranks.sum())


def _better(records, a: str, b: str) -> dict:
    """The claim "a has a lower test IAE than b", tested on the paired runs."""
    x, y = _paired(records, a, b)
    d = x - y
    return {
        "comparison": f"{a} < {b}",
        "runs": len(d),
        "median_a": float(np.median(x)) if len(x) else math.nan,
        "median_b": float(np.median(y)) if len(y) else math.nan,
        "effect": float(np.median(d)) if len(d) else math.nan,
        "effect_name": "median paired difference of the test IAE",
        "r": _rank_biserial(d),
        "p": _wilcoxon(d),
        "in_direction": bool(len(d) and np.median(d) < 0),
    }


def _less_spread(records, a: str, b: str) -> dict:
    """The claim "a's test IAE varies less than b's" (Brown-Forsythe test of equal spread)."""
    x = np.array(list(_runs(records, a, "test_iae").values()))
    y = np.array(list(_runs(records, b, "test_iae").values()))
    sx = float(np.std(x, ddof=1)) if len(x) > 1 else math.nan
    sy = float(np.std(y, ddof=1)) if len(y) > 1 else math.nan
    p = levene_median_p(x, y) if len(x) > 1 and len(y) > 1 else 1.0
    return {
        "comparison": f"std {a} < std {b}",
        "runs": min(len(x), len(y)),
        "median_a": sx,
        "median_b": sy,
        "effect": sx / sy if sy > 0 else math.nan,
        "effect_name": "ratio of standard deviations",
        "r": math.nan,
        "p": 1.0 if not math.isfinite(p) else p,
        "in_direction": bool(sx < sy),
    }


def _fewer_rules(records, optimizer: str) -> dict:
    """The claim "variable-structure designs of this optimiser have fewer active rules than 25"."""
    rules = []
    for r in records:
        if r["configuration"].endswith("-V") and r["configuration"].startswith(optimizer):
            for axis in ("x", "y"):
                counts = r[f"mf_counts_{axis}"]
                rules.append(int(np.prod(counts)))
    rules = np.array(rules, dtype=float)
    d = rules - 25.0
    return {
        "comparison": f"active rules of {optimizer} variable designs < 25",
        "runs": len(rules),
        "median_a": float(np.median(rules)) if len(rules) else math.nan,
        "median_b": 25.0,
        "effect": float(np.median(d)) if len(d) else math.nan,
        "effect_name": "median active rules minus 25",
        "r": _rank_biserial(d),
        "p": _wilcoxon(d),
        "in_direction": bool(len(d) and np.median(d) < 0),
    }


def _verdict(rows: list[dict]) -> str:
    if not rows:
        return "no data"
    against = [r for r in rows if r["p_holm"] < ALPHA and not r["in_direction"]]
    if against:
        return "contradicted"
    if all(r["in_direction"] for r in rows):
        return "supported" if all(r["p_holm"] < ALPHA for r in rows) else "direction only"
    return "not reproduced"


def _family(rows: list[dict]) -> list[dict]:
    for row, adj in zip(rows, holm([r["p"] for r in rows]), strict=True) if rows else ():
        row["p_holm"] = adj
    return rows


def evaluate_claims(records: list[dict]) -> list[dict]:
    """Every claim of :data:`CLAIMS` on the campaign's records: one dict per claim with its
    verdict and its comparisons (each with effect, r, p and Holm-corrected p)."""
    names = sorted({r["configuration"] for r in records})
    have = set(names)
    fixed = [n for n in names if not n.endswith("-V")]
    variable = [n for n in names if n.endswith("-V")]
    out = []
    for ident, words, where in CLAIMS:
        rows: list[dict] = []
        if ident == "fixed_pref_best" and "DyHS-HASBA-Pref" in have:
            rows = [_better(records, "DyHS-HASBA-Pref", n) for n in fixed if n != "DyHS-HASBA-Pref"]
        elif ident == "variable_psoba_best_con_second" and {"PSOBA-V", "DyHS-HASBA-Con-V"} <= have:
            rows = [_better(records, "PSOBA-V", n) for n in variable if n != "PSOBA-V"]
            rows += [
                _better(records, "DyHS-HASBA-Con-V", n)
                for n in variable
                if n not in ("PSOBA-V", "DyHS-HASBA-Con-V")
            ]
        elif ident == "dyhs_beats_pso_ga":
            for n in names:
                if n.startswith("DyHS"):
                    for other in ("PSO", "GA"):
                        m = other + n[len("DyHS") :]
                        if m in have:
                            rows.append(_better(records, n, m))
        elif ident == "pref_most_consistent" and "DyHS-HASBA-Pref" in have:
            rows = [
                _less_spread(records, "DyHS-HASBA-Pref", n)
                for n in names
                if n.startswith("DyHS") and n != "DyHS-HASBA-Pref" and not n.endswith("-V")
            ]
            rows += (
                [
                    _less_spread(records, "DyHS-HASBA-Pref-V", n)
                    for n in names
                    if n.startswith("DyHS") and n.endswith("-V") and n != "DyHS-HASBA-Pref-V"
                ]
                if "DyHS-HASBA-Pref-V" in have
                else []
            )
        elif ident == "variable_fewer_rules":
            rows = [
                _fewer_rules(records, o)
                for o in ("DyHS", "PSO", "GA")
                if any(n.startswith(o) for n in variable)
            ]
        _family(rows)
        out.append(
            {"claim": ident, "words": words, "where": where, "verdict": _verdict(rows), "comparisons": rows}
        )
    return out


def _fmt(v: float, digits: int = 4) -> str:
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.{digits}g}"


def claims_markdown(budgets: dict[str, list[dict]]) -> str:
    """The claims under each budget ({"equal iterations": claims, "equal evaluations": claims}):
    a summary table (one row per claim, a verdict column per budget, where it changes), then each
    budget's comparisons."""
    labels = list(budgets)
    first = budgets[labels[0]]
    lines = [
        "| claim | paper | " + " | ".join(f"verdict ({b})" for b in labels) + " | verdict changes |",
        "|---|---|" + "---|" * (len(labels) + 1),
    ]
    for k, c in enumerate(first):
        verdicts = [budgets[b][k]["verdict"] for b in labels]
        changes = "yes" if len(set(verdicts)) > 1 else "no"
        lines.append(f"| {c['words']} | {c['where']} | " + " | ".join(verdicts) + f" | {changes} |")
    for b in labels:
        lines += [
            "",
            f"**{b}** (two-sided paired tests, Holm-corrected within each claim; effect: see the column)",
            "",
            "| claim | comparison | runs | A | B | effect | r | p | p (Holm) | in the claim's direction |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for c in budgets[b]:
            for r in c["comparisons"]:
                lines.append(
                    f"| {c['claim']} | {r['comparison']} | {r['runs']} | {_fmt(r['median_a'])} | "
                    f"{_fmt(r['median_b'])} | {_fmt(r['effect'])} ({r['effect_name']}) | {_fmt(r['r'], 2)} | "
                    f"{_fmt(r['p'], 3)} | {_fmt(r['p_holm'], 3)} | {'yes' if r['in_direction'] else 'no'} |"
                )
    return "\n".join(lines)


def claims_csv(budgets: dict[str, list[dict]]) -> str:
    """One row per comparison: budget, claim, verdict, comparison, runs, A, B, effect, r, p, p_holm, direction."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(
        [
            "budget",
            "claim",
            "words",
            "verdict",
            "comparison",
            "runs",
            "a",
            "b",
            "effect",
            "effect_name",
            "r",
            "p",
            "p_holm",
            "in_direction",
        ]
    )
    for b, claims in budgets.items():
        for c in claims:
            for r in c["comparisons"]:
                w.writerow(
                    [
                        b,
                        c["claim"],
                        c["words"],
                        c["verdict"],
                        r["comparison"],
                        r["runs"],
                        r["median_a"],
                        r["median_b"],
                        r["effect"],
                        r["effect_name"],
                        r["r"],
                        r["p"],
                        r["p_holm"],
                        int(r["in_direction"]),
                    ]
                )
    return out.getvalue()
