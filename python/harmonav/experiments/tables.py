"""Tables 1 and 2: our numbers next to the paper's."""

from __future__ import annotations

import csv
import io
import math
from collections import Counter

import numpy as np

__all__ = [
    "PAPER_TABLE1",
    "PAPER_TABLE1_ENVIRONMENTS",
    "PAPER_TABLE2",
    "summarize",
    "table_csv",
    "table_markdown",
]

#: Table 1 of the paper, simulation case study: name -> (MFs x, MFs y, best IAE, average IAE, std. dev.)
PAPER_TABLE1 = {
    "DyHSBA": (5, 5, 1.0176, 1.5029, 0.3371),
    "DyHS-HASBA-Con": (5, 5, 0.9410, 1.2843, 0.3034),
    "DyHS-HASBA-Pref": (5, 5, 0.9031, 1.1250, 0.1500),
    "DyHSBA-V": (3, 5, 1.0179, 1.4897, 0.3170),
    "DyHS-HASBA-Con-V": (4, 4, 1.0016, 1.3210, 0.2328),
    "DyHS-HASBA-Pref-V": (4, 6, 1.0432, 1.3423, 0.2098),
}

#: Table 1 of the paper, real-life case study: world -> name -> (best IAE, average IAE, std. dev.);
#: the MF counts are those of the simulation case study (the same controllers).
PAPER_TABLE1_ENVIRONMENTS = {
    "environment_1": {
        "DyHSBA": (0.6356, 1.0791, 0.4267),
        "DyHS-HASBA-Con": (0.5761, 1.0522, 0.3984),
        "DyHS-HASBA-Pref": (0.5897, 1.0549, 0.3730),
        "DyHSBA-V": (0.6840, 1.1313, 0.4201),
        "DyHS-HASBA-Con-V": (0.6737, 1.0552, 0.3743),
        "DyHS-HASBA-Pref-V": (0.6174, 1.0065, 0.3464),
    },
    "environment_2": {
        "DyHSBA": (0.5551, 1.0794, 0.4178),
        "DyHS-HASBA-Con": (0.5818, 1.0889, 0.4079),
        "DyHS-HASBA-Pref": (0.4646, 0.9132, 0.3615),
        "DyHSBA-V": (0.8219, 1.1341, 0.4020),
        "DyHS-HASBA-Con-V": (0.7415, 1.0720, 0.3786),
        "DyHS-HASBA-Pref-V": (0.7096, 1.0474, 0.4031),
    },
}

#: Table 2 of the paper: name -> (MFs x, MFs y, best IAE simulation, env. I, env. II)
PAPER_TABLE2 = {
    "DyHSBA": (5, 5, 1.0176, 0.6356, 0.5551),
    "DyHS-HASBA-Con": (5, 5, 0.9410, 0.5761, 0.5818),
    "DyHS-HASBA-Pref": (5, 5, 0.9031, 0.5897, 0.4646),
    "PSOBA": (5, 5, 1.0153, 0.8488, 0.8325),
    "PSO-HASBA-Con": (5, 5, 1.6289, 0.8133, 0.6983),
    "PSO-HASBA-Pref": (5, 5, 0.9880, 0.6715, 0.6168),
    "GABA": (5, 5, 2.5849, 1.6276, 1.3656),
    "GA-HASBA-Con": (5, 5, 1.9328, 1.5091, 1.2647),
    "GA-HASBA-Pref": (5, 5, 1.4791, 1.4145, 1.1066),
    "DyHSBA-V": (3, 5, 1.0179, 0.6840, 0.8219),
    "DyHS-HASBA-Con-V": (4, 4, 1.0016, 0.6737, 0.7415),
    "DyHS-HASBA-Pref-V": (4, 6, 1.0432, 0.6174, 0.7096),
    "PSOBA-V": (4, 4, 0.9860, 0.8260, 0.9854),
    "PSO-HASBA-Con-V": (3, 5, 1.6280, 0.9003, 0.8887),
    "PSO-HASBA-Pref-V": (3, 6, 1.6004, 0.8434, 0.8444),
    "GABA-V": (5, 4, 1.8746, 0.8716, 0.8998),
    "GA-HASBA-Con-V": (5, 5, 1.2005, 0.9883, 0.9723),
    "GA-HASBA-Pref-V": (4, 4, 1.7710, 1.0791, 0.9707),
}


def _mf(counts: list[int]) -> int:
    """MFs of a controller with several inputs: the paper reports one count per controller;
    we report the count of its first input (the error e) and give all counts in the CSV."""
    return int(counts[0])


#: The navigation IAE of the environment columns (docs/design.md, "The navigation IAE"):
#: "iae_path", the distance to the planned path (the paper's "between the planned path and the
#: actual path traversed"), reported beside "iae" (axes: |r_x - x| + |r_y - y|).
NAVIGATION_MEASURE = "iae_path"


def _environment_stats(recs: list[dict], world: str) -> dict:
    """Navigation IAE in `world` over the runs that reached the goal (path IAE: best, average,
    std. dev.; axes IAE: best, average); the count that did."""
    navigated = [r["environments"][world] for r in recs if world in (r.get("environments") or {})]
    reached = [e for e in navigated if e["success"]]
    ok = np.array([e[NAVIGATION_MEASURE] for e in reached], dtype=float)
    axes = np.array([e["iae"] for e in reached], dtype=float)
    outcomes = Counter(e["outcome"] for e in navigated)
    nan = float("nan")
    return {
        f"{world}_navigated": len(navigated),
        f"{world}_reached": int(len(ok)),
        f"{world}_best_iae": float(np.min(ok)) if len(ok) else nan,
        f"{world}_average_iae": float(np.mean(ok)) if len(ok) else nan,
        f"{world}_std_iae": float(np.std(ok, ddof=1)) if len(ok) > 1 else nan,
        f"{world}_best_axes_iae": float(np.min(axes)) if len(axes) else nan,
        f"{world}_average_axes_iae": float(np.mean(axes)) if len(axes) else nan,
        f"{world}_outcomes": " ".join(f"{k}:{v}" for k, v in sorted(outcomes.items())),
    }


def summarize(records: list[dict], order: list[str], environments: tuple[str, ...] = ()) -> list[dict]:
    """Per configuration: runs, best / average / std. dev. (ddof 1) / median of the test IAE,
    the MF counts of the best run, mean training cost and evaluations; for each environment,
    best / average / std. dev. of the navigation IAE over the runs that reached the goal and
    how many did."""
    rows = []
    for name in order:
        recs = sorted((r for r in records if r["configuration"] == name), key=lambda r: r["run"])
        if not recs:
            continue
        iae = np.array([r["test_iae"] for r in recs], dtype=float)
        best = recs[int(np.argmin(iae))]
        # the pair to ship is chosen on the training cost alone, not on the test references
        trained = recs[int(np.argmin([r["training_cost_x"] + r["training_cost_y"] for r in recs]))]
        mfx = Counter(tuple(r["mf_counts_x"]) for r in recs)
        row = {
            "configuration": name,
            "runs": len(recs),
            "mfs_x": _mf(best["mf_counts_x"]),
            "mfs_y": _mf(best["mf_counts_y"]),
            "mf_counts_x": "x".join(str(v) for v in best["mf_counts_x"]),
            "mf_counts_y": "x".join(str(v) for v in best["mf_counts_y"]),
            "best_iae": float(np.min(iae)),
            "average_iae": float(np.mean(iae)),
            "std_iae": float(np.std(iae, ddof=1)) if len(iae) > 1 else float("nan"),
            "median_iae": float(np.median(iae)),
            "best_run": int(best["run"]),
            "best_seed": int(best["seed"]),
            "ship_seed": int(trained["seed"]),
            "training_cost": float(np.mean([r["training_cost_x"] + r["training_cost_y"] for r in recs])),
            "evaluations": int(np.mean([r["evaluations"] for r in recs])),
            "simulations": int(np.mean([r["simulations"] for r in recs])),
            "seconds": float(np.mean([r["seconds"] for r in recs])),
            "common_mfs_x": "x".join(str(v) for v in mfx.most_common(1)[0][0]),
        }
        for w in environments:
            row.update(_environment_stats(recs, w))
        rows.append(row)
    return rows


def _fmt(v) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.4f}"


def _reached(r: dict, w: str) -> str:
    n = r.get(f"{w}_navigated", 0)
    return f"{r[f'{w}_reached']}/{n}" if n else "-"


def _paper_cells(p, idx) -> str:
    return " | ".join(str(p[i]) if i < 2 else _fmt(p[i]) for i in idx) if p else " | ".join("-" for _ in idx)


def table_markdown(rows: list[dict], table: int, environments: tuple[str, ...] = ()) -> str:
    """Markdown in the paper's columns, with the paper's numbers alongside.

    Table 1: the simulation case study, then one section per environment (best, average,
    std. dev. of the navigation IAE over the runs that reached the goal, and how many did),
    as the paper's "Real-life case study" rows. Table 2: best IAE in the simulation and in
    each environment."""
    from .navigation import ENVIRONMENT_LABELS

    if table == 1:
        head = (
            "| Control Strategy | MFs x | MFs y | Best IAE | Ave. IAE | Std. Dev. | runs |"
            " paper MFs x | paper MFs y | paper Best | paper Ave. | paper Std. |"
        )
        lines = [
            "**Simulation case study** (test references, distance IAE: eq. 11 on the distance to the reference point)",
            "",
            head,
            "|" + "---|" * 12,
        ]
        for r in rows:
            p = PAPER_TABLE1.get(r["configuration"])
            lines.append(
                f"| {r['configuration']} | {r['mfs_x']} | {r['mfs_y']} | {_fmt(r['best_iae'])} | "
                f"{_fmt(r['average_iae'])} | {_fmt(r['std_iae'])} | {r['runs']} | {_paper_cells(p, range(5))} |"
            )
        for w in environments:
            paper_env = PAPER_TABLE1_ENVIRONMENTS.get(w, {})
            lines += [
                "",
                f"**Navigation case study: {ENVIRONMENT_LABELS.get(w, w)}** ({w}, simulated; path IAE, the "
                "distance to the planned path, of the runs that reached the goal; beside it the axes IAE)",
                "",
                "| Control Strategy | MFs x | MFs y | Best IAE | Ave. IAE | Std. Dev. | reached | Best axes IAE |"
                " Ave. axes IAE | paper Best | paper Ave. | paper Std. |",
                "|" + "---|" * 12,
            ]
            for r in rows:
                p = paper_env.get(r["configuration"])
                paper = " | ".join(_fmt(v) for v in p) if p else "- | - | -"
                lines.append(
                    f"| {r['configuration']} | {r['mfs_x']} | {r['mfs_y']} | {_fmt(r.get(f'{w}_best_iae'))} | "
                    f"{_fmt(r.get(f'{w}_average_iae'))} | {_fmt(r.get(f'{w}_std_iae'))} | {_reached(r, w)} | "
                    f"{_fmt(r.get(f'{w}_best_axes_iae'))} | {_fmt(r.get(f'{w}_average_axes_iae'))} | {paper} |"
                )
        return "\n".join(lines)
    env_heads = "".join(
        f" Best {ENVIRONMENT_LABELS.get(w, w).replace('Environment', 'Env.')} (path / axes) | reached |"
        for w in environments
    )
    head = (
        "| Control Strategy | MFs x | MFs y | Best IAE (sim., distance) | Ave. IAE | Std. Dev. | runs |"
        + env_heads
        + " paper MFs x | paper MFs y | paper Best IAE (sim.) | paper Env.-I | paper Env.-II |"
    )
    lines = [head, "|" + "---|" * (12 + 2 * len(environments))]
    for r in rows:
        p = PAPER_TABLE2.get(r["configuration"])
        env_cells = "".join(
            f" {_fmt(r.get(f'{w}_best_iae'))} / {_fmt(r.get(f'{w}_best_axes_iae'))} | {_reached(r, w)} |"
            for w in environments
        )
        lines.append(
            f"| {r['configuration']} | {r['mfs_x']} | {r['mfs_y']} | {_fmt(r['best_iae'])} | "
            f"{_fmt(r['average_iae'])} | {_fmt(r['std_iae'])} | {r['runs']} |{env_cells} {_paper_cells(p, range(5))} |"
        )
    return "\n".join(lines)


def table_csv(rows: list[dict], table: int) -> str:
    """Every column of :func:`summarize` and the paper's numbers (Table 1: also its environment rows)."""
    out = io.StringIO()
    fields = list(rows[0].keys()) if rows else ["configuration"]
    if table == 1:
        extra = ["paper_mfs_x", "paper_mfs_y", "paper_best_iae", "paper_average_iae", "paper_std_iae"]
        for w in PAPER_TABLE1_ENVIRONMENTS:
            extra += [f"paper_{w}_best_iae", f"paper_{w}_average_iae", f"paper_{w}_std_iae"]
    else:
        extra = ["paper_mfs_x", "paper_mfs_y", "paper_best_iae", "paper_env1_best_iae", "paper_env2_best_iae"]
    w = csv.writer(out, lineterminator="\n")
    w.writerow(fields + extra)
    for r in rows:
        name = r["configuration"]
        if table == 1:
            p = list(PAPER_TABLE1.get(name, (None,) * 5))
            for env in PAPER_TABLE1_ENVIRONMENTS.values():
                p += list(env.get(name, (None,) * 3))
        else:
            p = list(PAPER_TABLE2.get(name, (None,) * 5))
        w.writerow([r[f] for f in fields] + p)
    return out.getvalue()
