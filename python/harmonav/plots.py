"""Plots of controllers and tracking runs (matplotlib, no display needed)."""

from __future__ import annotations

import os

import matplotlib

if not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ._files import atomic_path  # noqa: E402
from .control import AdaptiveFuzzyController  # noqa: E402
from .fuzzy import TSSystem  # noqa: E402

__all__ = ["plot_membership", "plot_surface", "plot_tracking", "save_figure"]


def _system(obj) -> TSSystem:
    return obj.fuzzy if isinstance(obj, AdaptiveFuzzyController) else obj


def _input_labels(obj, count: int) -> list[str]:
    if isinstance(obj, AdaptiveFuzzyController):
        names = {"state": "q", "error": "e", "reference": "r_m"}
        return [names[s.signal.name] + "'" * s.derivative for s in obj.inputs]
    return [f"input {i + 1}" for i in range(count)]


def plot_membership(controller, *, points: int = 401, fig=None):
    """One panel per input: every MF over the scaled range [-1, 1] (absent MFs dashed)."""
    system = _system(controller)
    labels = _input_labels(controller, system.input_count)
    fig = fig or plt.figure(figsize=(4.0 * system.input_count, 3.0))
    axes = fig.subplots(1, system.input_count, squeeze=False)[0]
    for i, (part, ax) in enumerate(zip(system.inputs, axes, strict=True)):
        gain = system.input_gains[i]
        x = np.linspace(-1.2, 1.2, points)
        for j in range(part.size):
            mu = part.membership(j, x)
            style = "-" if part.active(j) else ":"
            ax.plot(x / gain, mu, style, label=f"MF{j}" + ("" if part.active(j) else " (absent)"))
        ax.set_xlabel(f"{labels[i]} (raw units)")
        ax.set_ylabel("membership")
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(f"{labels[i]}: {part.active_count} of {part.size} MFs present")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="small")
    fig.tight_layout()
    return fig


def plot_surface(controller, *, points: int = 61, inputs: tuple[int, int] = (0, 1), fixed=None, fig=None):
    """u_c over two inputs (the others held at ``fixed``, default 0), raw units."""
    system = _system(controller)
    labels = _input_labels(controller, system.input_count)
    fig = fig or plt.figure(figsize=(5.5, 4.5))
    if system.input_count == 1:
        ax = fig.add_subplot(1, 1, 1)
        x = np.linspace(-1.2, 1.2, points) / system.input_gains[0]
        u = system.evaluate_many(x.reshape(-1, 1))
        ax.plot(x, u)
        ax.set_xlabel(labels[0])
        ax.set_ylabel("u_c")
        ax.grid(alpha=0.3)
        return fig
    a, b = inputs
    base = np.zeros(system.input_count) if fixed is None else np.asarray(fixed, dtype=float)
    xa = np.linspace(-1.2, 1.2, points) / system.input_gains[a]
    xb = np.linspace(-1.2, 1.2, points) / system.input_gains[b]
    A, B = np.meshgrid(xa, xb, indexing="ij")
    X = np.tile(base, (A.size, 1))
    X[:, a] = A.ravel()
    X[:, b] = B.ravel()
    U = system.evaluate_many(np.ascontiguousarray(X)).reshape(A.shape)
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    ax.plot_surface(A, B, U, cmap="viridis", linewidth=0, antialiased=True)
    ax.set_xlabel(labels[a])
    ax.set_ylabel(labels[b])
    ax.set_zlabel("u_c")
    ax.set_title("control surface")
    return fig


def plot_tracking(result, controller: AdaptiveFuzzyController | None = None, *, title: str = "", fig=None):
    """Reference vs output, error, u_c and u_s, V_e against V-bar, theta over time."""
    tr = result.traces
    if tr is None:
        raise ValueError("the simulation was run without record=True: no traces to plot")
    fig = fig or plt.figure(figsize=(9, 11))
    axes = fig.subplots(5, 1, sharex=True)
    t = tr.t
    axes[0].plot(t, tr.r[:, 0], "k--", label="reference r_m")
    axes[0].plot(t, tr.q[:, 0], label="output q")
    axes[0].set_ylabel("position")
    axes[0].legend(fontsize="small")
    axes[1].plot(t, tr.e, color="tab:red")
    axes[1].axhline(0.0, color="k", lw=0.5)
    axes[1].set_ylabel("error e")
    axes[2].step(t, tr.u_c, where="post", label="u_c (fuzzy)")
    axes[2].step(t, tr.u_s, where="post", label="u_s (supervisory)")
    axes[2].set_ylabel("control")
    axes[2].legend(fontsize="small")
    axes[3].plot(t, tr.v_e, label="V_e")
    if controller is not None and controller.supervisory.enabled:
        axes[3].axhline(controller.supervisory.v_bar, color="tab:red", ls="--", label="V-bar")
    axes[3].set_ylabel("V_e")
    axes[3].legend(fontsize="small")
    if tr.theta.shape[1]:
        axes[4].plot(t, tr.theta, lw=0.8)
    axes[4].set_ylabel("theta")
    axes[4].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    iae = "inf (diverged)" if result.diverged else f"{result.iae:.4g}"
    fig.suptitle(title or f"tracking run, IAE = {iae}")
    fig.tight_layout()
    return fig


def save_figure(fig, path: str | os.PathLike, *, dpi: int = 120) -> None:
    """Saves atomically (temporary file then rename) and closes the figure."""
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=dpi)
    finally:
        plt.close(fig)
