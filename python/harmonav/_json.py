"""Reading JSON in Python by the rules of the C++ reader (harmonav/json.hpp): at most
``JSON_MAX_BYTES`` of text nested at most ``JSON_MAX_DEPTH`` levels (checked before the
recursive parser runs), duplicate keys refused, errors as :class:`harmonav.ConfigError`
naming the source, the field and a short value."""

from __future__ import annotations

import json
import os
import re

import numpy as np

from ._core import JSON_MAX_BYTES, JSON_MAX_DEPTH, ConfigError

__all__ = ["JSON_MAX_BYTES", "JSON_MAX_DEPTH", "load", "loads", "preview", "require_int"]

_STRING = re.compile(r'"[^"\\]*(?:\\.[^"\\]*)*"', re.S)
_CHUNK = 1 << 20


def preview(value) -> str:
    """A short description of a value for messages (as the C++ reader's)."""
    if isinstance(value, list):
        return f"an array of {len(value)} values" if value else "an empty array"
    if isinstance(value, dict):
        return f"an object of {len(value)} keys" if value else "an empty object"
    text = json.dumps(value) if isinstance(value, str | int | float | bool | type(None)) else repr(value)
    return text if len(text) <= 40 else text[:40] + "..."


def _depth(text: str) -> int:
    """The deepest nesting of objects and arrays, strings left out; linear, not recursive."""
    codes = np.frombuffer(_STRING.sub("", text).encode(), dtype=np.uint8)
    depth, deepest = 0, 0
    for start in range(0, len(codes), _CHUNK):  # in chunks: a few MB of work memory at most
        c = codes[start : start + _CHUNK]
        step = ((c == 91) | (c == 123)).astype(np.int32) - ((c == 93) | (c == 125))  # [{ and ]}
        running = np.cumsum(step, dtype=np.int64) + depth
        deepest = max(deepest, int(running.max()))
        depth = int(running[-1])
    return deepest


def _no_duplicates(pairs):
    out = {}
    for key, value in pairs:
        if key in out:
            raise ConfigError("(file)", f"duplicate key {preview(key)}")
        out[key] = value
    return out


def loads(text: str | bytes, *, source: str = "", allow_nan: bool = False):
    """Parses JSON text by the rules above; ``allow_nan`` accepts NaN and Infinity (which
    Python's own writer produces for non-finite floats)."""
    if isinstance(text, bytes | bytearray):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise ConfigError(
                "(file)", f"not UTF-8 text: {exc.reason} at byte {exc.start}", source=source
            ) from None
    if len(text) > JSON_MAX_BYTES:
        raise ConfigError(
            "(file)",
            f"is {len(text)} bytes, more than the limit of {JSON_MAX_BYTES} bytes for a JSON file",
            source=source,
        )
    if _depth(text) > JSON_MAX_DEPTH:
        raise ConfigError("(file)", f"nested deeper than {JSON_MAX_DEPTH} levels", source=source)

    def constant(name):
        if not allow_nan:
            raise ConfigError("(file)", f"{name} is not a JSON number")
        return float(name.replace("Infinity", "inf"))

    try:
        return json.loads(text, object_pairs_hook=_no_duplicates, parse_constant=constant)
    except json.JSONDecodeError as exc:
        raise ConfigError(
            "(file)", f"malformed JSON: {exc.msg} at line {exc.lineno}, column {exc.colno}", source=source
        ) from None
    except ConfigError as exc:
        raise ConfigError(exc.field, exc.message, source=source) from None


def load(path: str | os.PathLike, *, allow_nan: bool = False):
    """Reads and parses a JSON file; every error names the file."""
    path = os.fspath(path)
    try:
        size = os.path.getsize(path)
        if size > JSON_MAX_BYTES:
            raise ConfigError(
                "(file)",
                f"is {size} bytes, more than the limit of {JSON_MAX_BYTES} bytes for a JSON file",
                source=path,
            )
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as exc:
        raise ConfigError("", f"cannot read: {exc.strerror or exc}", source=path) from None
    return loads(data, source=path, allow_nan=allow_nan)


def require_int(value, field: str, lo: int, hi: int, *, source: str = "") -> int:
    """``value`` as an int in [lo, hi] (an integral float accepted, a bool not), else ConfigError."""
    ok = isinstance(value, int) and not isinstance(value, bool)
    if isinstance(value, float) and value.is_integer():
        value, ok = int(value), True
    if not ok or not lo <= value <= hi:
        raise ConfigError(field, f"must be an integer in [{lo}, {hi}], got {preview(value)}", source=source)
    return value
