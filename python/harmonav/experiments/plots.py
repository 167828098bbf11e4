"""Campaign plots: convergence (median and interquartile band), box plots, the best controller."""

from __future__ import annotations

import numpy as np

from ..plots import plot_membership, plot_tracking, plt, save_figure

__all__ = ["plot_boxes", "plot_convergence", "plot_pair_tracking", "save_campaign_plots"]


#: Line colour per strategy, line style per structure, in the convergence plot.
_STRATEGY_COLOURS = {"ba": "tab:blue", "con": "tab:orange", "pref": "tab:green"}
_STRUCTURE_STYLES = {"fixed": "-", "variable": "--"}


def _split(name: str):
    """(optimiser, strategy, structure) of a configuration name, or (name, None, None)."""
    from ..design.protocol import configuration

    try:
        c = configuration(name)
    except ValueError:
        return name, None, None
    return c.optimizer, c.strategy, c.structure


def plot_convergence(records: list[dict], names: list[str], *, fig=None):
    """Best training cost (x + y) against evaluations, one panel per optimiser: the median
    over runs with its interquartile band, a colour per strategy (BA, HASBA-Con,
    HASBA-Pref), solid for fixed and dashed for variable structure. Each legend entry
    states the strategy's evaluation budget (evaluations at the end, median over runs)."""
    from ..design.protocol import _STRATEGY_NAMES

    groups: dict[str, list[str]] = {}
    for name in names:
        if any(r["configuration"] == name for r in records):
            groups.setdefault(_split(name)[0], []).append(name)
    panels = max(1, len(groups))
    fig = fig or plt.figure(figsize=(4.6 * panels, 4.8), layout="constrained")
    axes = fig.subplots(1, panels, squeeze=False, sharey=True)[0]
    for ax, (optimizer, members) in zip(axes, groups.items(), strict=False):
        for k, name in enumerate(members):
            recs = [r for r in records if r["configuration"] == name]
            curves = np.array([np.add(r["history_best_x"], r["history_best_y"]) for r in recs], dtype=float)
            evals = np.median(np.array([r["history_evaluations"] for r in recs], dtype=float), axis=0)
            med = np.median(curves, axis=0)
            lo, hi = np.percentile(curves, [25, 75], axis=0)
            _, strategy, structure = _split(name)
            colour = _STRATEGY_COLOURS.get(strategy, f"C{k}")
            style = _STRUCTURE_STYLES.get(structure, "-")
            label = f"{_STRATEGY_NAMES.get(strategy, name)}{'' if structure in (None, 'fixed') else ' (V)'}"
            label += f": {evals[-1]:,.0f} evals, {len(recs)} runs"
            ax.plot(evals, med, style, color=colour, label=label, lw=1.4)
            ax.fill_between(evals, lo, hi, color=colour, alpha=0.12, lw=0)
        ax.set_title(optimizer)
        ax.set_xlabel("evaluations (x and y designs)")
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize="x-small", loc="upper right")
    axes[0].set_ylabel("best training IAE, x + y")
    fig.suptitle(
        "convergence: median over runs, interquartile band (solid: fixed, dashed: variable structure)"
    )
    return fig


def _wants_log_axis(values: np.ndarray) -> bool:
    """A log axis where the spread calls for it: positive values whose largest is more
    than 20 times the third quartile (an outlier would squash the boxes)."""
    values = values[np.isfinite(values)]
    if len(values) < 2 or np.any(values <= 0):
        return False
    q3 = np.percentile(values, 75)
    return bool(values.max() > 20.0 * q3)


def plot_boxes(records: list[dict], names: list[str], *, fig=None):
    """Box plots of the final test IAE per configuration, on a log axis where an outlier
    would otherwise squash the boxes; infinite IAEs (diverged runs) are counted below
    their box instead of drawn."""
    fig = fig or plt.figure(figsize=(max(6, 0.6 * len(names) + 2), 4.8), layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    data = [np.array([r["test_iae"] for r in records if r["configuration"] == n], dtype=float) for n in names]
    finite = [d[np.isfinite(d)] for d in data]
    ax.boxplot(finite, showmeans=True)
    ax.set_xticks(range(1, len(names) + 1), names, rotation=60, ha="right", fontsize="small")
    log = _wants_log_axis(np.concatenate(finite) if finite else np.array([]))
    if log:
        ax.set_yscale("log")
    for k, d in enumerate(data, start=1):
        diverged = int(np.count_nonzero(~np.isfinite(d)))
        if diverged:
            ax.annotate(
                f"{diverged} diverged",
                (k, 0),
                xycoords=("data", "axes fraction"),
                xytext=(0, 3),
                textcoords="offset points",
                ha="center",
                fontsize="x-small",
                color="tab:red",
            )
    ax.set_ylabel("test IAE (path)" + (", log scale" if log else ""))
    ax.grid(alpha=0.3, axis="y", which="both")
    ax.set_title("final IAE on the test references")
    return fig


def plot_pair_tracking(pair, path, dt: float = 1.0, *, title: str = "", fig=None):
    """Top view: the reference path and the path the pair makes the robot travel."""
    from ..sim import Plant, SimulationOptions, simulate

    runs = []
    for ctrl, ref, q0 in ((pair.x, path.x_reference(), path.x0), (pair.y, path.y_reference(), path.y0)):
        runs.append(
            simulate(
                ctrl,
                Plant.integrator(),
                ref,
                SimulationOptions(t_final=path.duration, dt=dt, q0=np.array([q0]), record=True),
            )
        )
    fig = fig or plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(path.x, path.y, "k--", label="reference path")
    ax.plot(runs[0].traces.q[:, 0], runs[1].traces.q[:, 0], "o-", ms=2.5, label="travelled")
    ax.plot([path.x0], [path.y0], "gs", label="start")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(title or "tracking run")
    fig.tight_layout()
    return fig, runs


def save_campaign_plots(
    records: list[dict], names: list[str], out_dir, protocol, best_pairs: dict
) -> list[str]:
    """Writes convergence.png, boxes.png and, for each configuration in best_pairs, its
    MFs and tracking run. Returns the files written."""
    import os

    os.makedirs(out_dir, exist_ok=True)
    written = []
    p = os.path.join(out_dir, "convergence.png")
    save_figure(plot_convergence(records, names), p)
    written.append(p)
    p = os.path.join(out_dir, "boxes.png")
    save_figure(plot_boxes(records, names), p)
    written.append(p)
    test = protocol.test_paths()[0]
    for name, pair in best_pairs.items():
        slug = name.lower().replace(" ", "")
        for axis, ctrl in (("x", pair.x), ("y", pair.y)):
            p = os.path.join(out_dir, f"best-{slug}-mfs-{axis}.png")
            save_figure(plot_membership(ctrl), p)
            written.append(p)
        fig, runs = plot_pair_tracking(pair, test, protocol.dt, title=f"{name}: best run on a test path")
        p = os.path.join(out_dir, f"best-{slug}-tracking.png")
        save_figure(fig, p)
        written.append(p)
        p = os.path.join(out_dir, f"best-{slug}-tracking-x.png")
        save_figure(plot_tracking(runs[0], pair.x, title=f"{name}: x-direction controller"), p)
        written.append(p)
    return written
