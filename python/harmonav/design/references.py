"""Reference pairs (x_r(t), y_r(t)) from and to CSV files."""

from __future__ import annotations

import os

import numpy as np

from .. import ConfigError
from .._core.design import TrainingPath
from ..sim import Interpolation, Reference

__all__ = ["load_reference_pair_csv", "save_reference_pair_csv"]


def load_reference_pair_csv(
    path: str | os.PathLike, *, x0: float | None = None, y0: float | None = None
) -> TrainingPath:
    """Reads a reference pair: columns t, x, y [, vx, vy] (a header line naming them is optional).

    Without vx, vy the velocities come from a cubic spline through the samples. The
    robot starts at (x0, y0): from the arguments, else from a ``# x0=..., y0=...``
    comment line, else at the first point. t must be strictly increasing.
    """
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as fh:
            lines = fh.read().splitlines()
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read: {exc}") from None
    start: dict[str, float] = {}
    names: list[str] | None = None
    rows: list[list[float]] = []
    for number, raw in enumerate(lines, start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            for item in line[1:].split(","):
                key, eq, value = item.partition("=")
                if eq and key.strip() in ("x0", "y0"):
                    try:
                        start[key.strip()] = float(value)
                    except ValueError:
                        raise ConfigError(f"{path}: line {number}: {key.strip()} must be a number") from None
            continue
        cells = [c.strip() for c in line.split(",")]
        if names is None and not rows:
            try:
                [float(c) for c in cells]
            except ValueError:
                names = [c.lower() for c in cells]
                continue
        try:
            values = [float(c) for c in cells]
        except ValueError:
            raise ConfigError(f"{path}: line {number}: expected numbers, got '{line}'") from None
        rows.append(values)
    if len(rows) < 2:
        raise ConfigError(f"{path}: needs at least 2 rows of t, x, y")
    width = {len(r) for r in rows}
    if len(width) != 1:
        raise ConfigError(f"{path}: every row needs the same number of columns")
    data = np.array(rows, dtype=float)
    if names is None:
        names = ["t", "x", "y", "vx", "vy"][: data.shape[1]]
    if len(names) != data.shape[1]:
        raise ConfigError(f"{path}: the header names {len(names)} columns, the rows have {data.shape[1]}")
    col = {n: i for i, n in enumerate(names)}
    for need in ("t", "x", "y"):
        if need not in col:
            raise ConfigError(f"{path}: needs a column '{need}' (columns: {', '.join(names)})")
    if not np.isfinite(data).all():
        row = int(np.argwhere(~np.isfinite(data))[0, 0])
        raise ConfigError(f"{path}: row {row + 1} holds a value that is not a finite number")
    t = np.ascontiguousarray(data[:, col["t"]])
    if np.any(np.diff(t) <= 0):
        raise ConfigError(f"{path}: t must be strictly increasing")
    x = np.ascontiguousarray(data[:, col["x"]])
    y = np.ascontiguousarray(data[:, col["y"]])
    if "vx" in col and "vy" in col:
        vx = np.ascontiguousarray(data[:, col["vx"]])
        vy = np.ascontiguousarray(data[:, col["vy"]])
    else:
        vx = (
            Reference.samples(t=t, values=x, interpolation=Interpolation.cubic)
            .evaluate_many(t, 1)[:, 1]
            .copy()
        )
        vy = (
            Reference.samples(t=t, values=y, interpolation=Interpolation.cubic)
            .evaluate_many(t, 1)[:, 1]
            .copy()
        )
    x0 = float(x0 if x0 is not None else start.get("x0", x[0]))
    y0 = float(y0 if y0 is not None else start.get("y0", y[0]))
    return TrainingPath(t=t - t[0], x=x, y=y, vx=vx, vy=vy, x0=x0, y0=y0)


def save_reference_pair_csv(path: str | os.PathLike, pair: TrainingPath) -> None:
    """Writes t, x, y, vx, vy with the robot's start as a comment line, atomically."""
    path = os.fspath(path)
    data = np.column_stack([pair.t, pair.x, pair.y, pair.vx, pair.vy])
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(f"# x0={pair.x0!r}, y0={pair.y0!r}\n")
        fh.write("t,x,y,vx,vy\n")
        np.savetxt(fh, data, delimiter=",", fmt="%.17g")
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
