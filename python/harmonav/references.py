"""Reference pairs (x_r(t), y_r(t)) and reference sets: the files shared by the design
(:mod:`harmonav.design`, which trains on them) and the navigation (:mod:`harmonav.nav.references`,
which records them from the loop). Below both: it imports neither.

A reference pair is a CSV file (t, x, y [, vx, vy], the robot's start as a comment); a
reference set is a folder of training and test pairs with a manifest (``references.json``,
format ``harmonav.reference_set``) saying at which sampling time, speed and first-step rate,
and for which robot, they were recorded.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass

import numpy as np

from . import ConfigError
from ._core.design import TrainingPath
from ._files import atomic_open
from ._json import load as read_json
from .sim import Interpolation, Reference

__all__ = [
    "MANIFEST",
    "ReferenceSet",
    "load_reference_pair_csv",
    "load_reference_set",
    "packaged_reference_sets",
    "reference_set_folder",
    "save_reference_pair_csv",
]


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
        raise ConfigError("", f"cannot read: {exc.strerror or exc}", source=path) from None
    except UnicodeDecodeError as exc:
        raise ConfigError(
            "(file)", f"not UTF-8 text: {exc.reason} at byte {exc.start}", source=path
        ) from None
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
                        raise ConfigError(
                            f"line {number}", f"{key.strip()} must be a number", source=path
                        ) from None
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
            raise ConfigError(f"line {number}", f"expected numbers, got '{line}'", source=path) from None
        rows.append(values)
    if len(rows) < 2:
        raise ConfigError("(file)", "needs at least 2 rows of t, x, y", source=path)
    width = {len(r) for r in rows}
    if len(width) != 1:
        raise ConfigError("(file)", "every row needs the same number of columns", source=path)
    data = np.array(rows, dtype=float)
    if names is None:
        names = ["t", "x", "y", "vx", "vy"][: data.shape[1]]
    if len(names) != data.shape[1]:
        raise ConfigError(
            "(file)", f"the header names {len(names)} columns, the rows have {data.shape[1]}", source=path
        )
    col = {n: i for i, n in enumerate(names)}
    for need in ("t", "x", "y"):
        if need not in col:
            raise ConfigError("(file)", f"needs a column '{need}' (columns: {', '.join(names)})", source=path)
    if not np.isfinite(data).all():
        row = int(np.argwhere(~np.isfinite(data))[0, 0])
        raise ConfigError("(file)", f"row {row + 1} holds a value that is not a finite number", source=path)
    t = np.ascontiguousarray(data[:, col["t"]])
    if np.any(np.diff(t) <= 0):
        raise ConfigError("(file)", "t must be strictly increasing", source=path)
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
    with atomic_open(path) as fh:
        fh.write(f"# x0={pair.x0!r}, y0={pair.y0!r}\n")
        fh.write("t,x,y,vx,vy\n")
        np.savetxt(fh, data, delimiter=",", fmt="%.17g")


#: The manifest of a reference set folder.
MANIFEST = "references.json"


@dataclass(frozen=True)
class ReferenceSet:
    """Training and test reference pairs recorded together (see :mod:`harmonav.nav.references`).

    ``sampling_time`` [s] and ``reference_speed`` [m/s] are the loop's dt and v_ref
    during the recording; a design on the set must use the same dt. ``first_step_rate``:
    whether the first step of each look saw the path's rate (the loop's setting during
    the recording); ``robot``: the robot file's object of the robot that was recorded
    (None for sets that do not say).
    """

    name: str
    folder: str
    manifest: dict
    training: tuple[TrainingPath, ...]
    test: tuple[TrainingPath, ...]

    @property
    def sampling_time(self) -> float:
        return float(self.manifest["sampling_time"])

    @property
    def reference_speed(self) -> float:
        return float(self.manifest["reference_speed"])

    @property
    def first_step_rate(self) -> bool:
        return bool(self.manifest.get("first_step_rate", False))

    @property
    def robot(self) -> dict | None:
        return self.manifest.get("robot")


def packaged_reference_sets() -> list[str]:
    """Names of the reference sets that ship with harmonav (``harmonav/data/references/NAME``)."""
    root = _packaged_root()
    return sorted(p.name for p in root.iterdir() if (p / MANIFEST).is_file()) if root.is_dir() else []


def _packaged_root():
    from importlib import resources
    from pathlib import Path

    return Path(str(resources.files("harmonav") / "data" / "references"))


def reference_set_folder(name: str | os.PathLike) -> str:
    """The folder of a reference set: a packaged set's name or a folder holding references.json."""
    text = os.fspath(name)
    if not text:
        raise ConfigError("references: empty name")
    if os.path.isfile(os.path.join(text, MANIFEST)):
        return os.path.abspath(text)
    packaged = _packaged_root() / text
    if (packaged / MANIFEST).is_file():
        return str(packaged)
    raise ConfigError(
        f"references: '{text}' is neither a folder with {MANIFEST} nor a packaged set "
        f"({', '.join(packaged_reference_sets()) or 'none'})"
    )


def load_reference_set(name: str | os.PathLike) -> ReferenceSet:
    """Reads a reference set (packaged name or folder); cached, so designs do not re-read it."""
    return _load_reference_set(reference_set_folder(name))


@functools.lru_cache(maxsize=8)
def _load_reference_set(folder: str) -> ReferenceSet:
    path = os.path.join(folder, MANIFEST)
    manifest = read_json(path)
    if not isinstance(manifest, dict) or manifest.get("format") != "harmonav.reference_set":
        raise ConfigError("format", "expected 'harmonav.reference_set'", source=path)
    for key in ("sampling_time", "reference_speed"):
        v = manifest.get(key)
        if not isinstance(v, int | float) or not (v > 0 and np.isfinite(v)):
            raise ConfigError(key, f"must be a number > 0, got {v!r}", source=path)
    if not isinstance(manifest.get("first_step_rate", False), bool):
        raise ConfigError(
            "first_step_rate", f"must be true or false, got {manifest['first_step_rate']!r}", source=path
        )
    if manifest.get("robot") is not None and not isinstance(manifest["robot"], dict):
        raise ConfigError("robot", f"must be a robot file's object, got {manifest['robot']!r}", source=path)
    sets = {}
    for role in ("training", "test"):
        entries = manifest.get(role)
        if not isinstance(entries, list) or not entries:
            raise ConfigError(role, "needs a list of at least one reference pair", source=path)
        pairs = []
        for i, e in enumerate(entries):
            if not isinstance(e, dict) or not isinstance(e.get("file"), str):
                raise ConfigError(f"{role}[{i}].file", "missing", source=path)
            pair = load_reference_pair_csv(os.path.join(folder, e["file"]))
            steps = np.diff(pair.t)
            if not np.allclose(steps, manifest["sampling_time"], rtol=0, atol=1e-9):
                raise ConfigError(
                    f"{path}: {role}[{i}] ({e['file']}): samples are not {manifest['sampling_time']} s apart"
                )
            pairs.append(pair)
        sets[role] = tuple(pairs)
    return ReferenceSet(
        name=os.path.basename(folder),
        folder=folder,
        manifest=manifest,
        training=sets["training"],
        test=sets["test"],
    )
