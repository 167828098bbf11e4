"""Campaign plots: convergence (median and interquartile band), box plots, the best controller."""

from __future__ import annotations

import numpy as np

from ..plots import plot_membership, plot_tracking, plt, save_figure

__all__ = ["plot_boxes", "plot_convergence", "plot_pair_tracking", "save_campaign_plots"]


def plot_convergence(records: list[dict], names: list[str], *, fig=None):
    """Best training cost (x + y) against evaluations: median over runs with the interquartile band."""
    fig = fig or plt.figure(figsize=(8, 5))
    ax = fig.add_subplot(1, 1, 1)
    for name in names:
        recs = [r for r in records if r["configuration"] == name]
        if not recs:
            continue
        curves = np.array([np.add(r["history_best_x"], r["history_best_y"]) for r in recs], dtype=float)
        evals = np.median(np.array([r["history_evaluations"] for r in recs], dtype=float), axis=0)
        med = np.median(curves, axis=0)
        lo, hi = np.percentile(curves, [25, 75], axis=0)
        (line,) = ax.plot(evals, med, label=name, lw=1.2)
        ax.fill_between(evals, lo, hi, color=line.get_color(), alpha=0.15)
    ax.set_xlabel("evaluations (x and y designs)")
    ax.set_ylabel("best training IAE, x + y")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="x-small", ncol=2)
    ax.set_title("convergence: median over runs, interquartile band")
    fig.tight_layout()
    return fig


def plot_boxes(records: list[dict], names: list[str], *, fig=None):
    """Box plots of the final test IAE per configuration."""
    fig = fig or plt.figure(figsize=(max(6, 0.6 * len(names) + 2), 4.5))
    ax = fig.add_subplot(1, 1, 1)
    data = [[r["test_iae"] for r in records if r["configuration"] == n] for n in names]
    ax.boxplot(data, showmeans=True)
    ax.set_xticks(range(1, len(names) + 1), names, rotation=60, ha="right", fontsize="small")
    ax.set_ylabel("test IAE (path)")
    ax.grid(alpha=0.3, axis="y")
    ax.set_title("final IAE on the test references")
    fig.tight_layout()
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
