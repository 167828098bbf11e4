"""Writing result files whole or not at all: a file is written next to its final name and
renamed over it, so that an interrupted or failing write leaves the old file (or none)."""

from __future__ import annotations

import json
import math
import os
import tempfile

__all__ = ["finite_or_none", "write_json_atomic", "write_text_atomic"]


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Writes `text` to `path` (UTF-8) atomically."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{os.path.basename(path)}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def finite_or_none(value):
    """`value`, with NaN and infinite floats (at any depth of dicts and lists) as None: JSON has no NaN."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(v) for v in value]
    return value


def write_json_atomic(path: str | os.PathLike, data, *, indent: int = 2) -> None:
    """Writes `data` as JSON (non-finite floats as null) to `path` atomically."""
    write_text_atomic(path, json.dumps(finite_or_none(data), indent=indent, allow_nan=False) + "\n")
