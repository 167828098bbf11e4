"""Writing result files whole or not at all: a file is written next to its final name and
renamed over it, so that an interrupted or failing write leaves the old file (or none)."""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
from collections.abc import Iterator
from typing import IO

__all__ = [
    "atomic_open",
    "atomic_path",
    "finite_or_none",
    "write_json_atomic",
    "write_text_atomic",
]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[str]:
    """A temporary path beside `path`, with its extension (for writers that choose the format
    by it); renamed over `path` when the block ends without an exception, removed otherwise."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    suffix = os.path.splitext(path)[1]
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{os.path.basename(path)}.", suffix=f".tmp{suffix}")
    except OSError as exc:
        raise _named(exc, path) from None
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_umask())  # as a file opened for writing would be, not mkstemp's 0600
        os.replace(tmp, path)
    except OSError as exc:  # a full disk, a vanished folder: the error names the file being written
        raise _named(exc, path) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _named(exc: OSError, path: str) -> OSError:
    """`exc` naming `path` when it names no file (an OSError from write() or fsync())."""
    if exc.filename is not None:
        return exc
    return type(exc)(exc.errno, exc.strerror or str(exc), path)


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w") -> Iterator[IO]:
    """`open(path, mode)` ("w" or "wb") written atomically, flushed to disk before the rename."""
    if mode not in ("w", "wb"):
        raise ValueError(f"mode: expected 'w' or 'wb', got {mode!r}")
    with atomic_path(path) as tmp:
        with open(tmp, mode, **({} if "b" in mode else {"encoding": "utf-8", "newline": ""})) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Writes `text` to `path` (UTF-8) atomically."""
    with atomic_open(path) as f:
        f.write(text)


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
