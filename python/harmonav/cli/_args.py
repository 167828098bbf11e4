"""Argument types of the command line: each refuses a bad value with a one-line message
(argparse then exits with status 2), before anything runs."""

from __future__ import annotations

import argparse
import math

__all__ = [
    "MAX_SEED",
    "count",
    "finite",
    "fraction",
    "integer",
    "non_negative",
    "positive",
    "seed",
    "threads",
]

MAX_SEED = 2**64 - 1  #: seeds are unsigned 64-bit integers, as in the C++ core


def _int(text: str) -> int:
    try:
        return int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got '{text}'") from None


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got '{text}'")
    return value


def integer(lo: int, hi: int):
    """An integer in [lo, hi]."""

    def parse(text: str) -> int:
        value = _int(text)
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"must lie in [{lo}, {hi}], got {value}")
        return value

    parse.__name__ = "integer"
    return parse


def seed(text: str) -> int:
    """A seed: an integer in [0, 2^64 - 1]."""
    value = _int(text)
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"must lie in [0, 2^64 - 1], got {value}")
    return value


def count(text: str) -> int:
    """An integer >= 1 (runs, iterations, sizes), at most 10^9."""
    return integer(1, 10**9)(text)


def threads(text: str) -> int:
    """Threads or processes: 0 (one per core) to 1024."""
    return integer(0, 1024)(text)


def finite(text: str) -> float:
    """Any finite number."""
    return _float(text)


def positive(text: str) -> float:
    """A finite number > 0."""
    value = _float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def non_negative(text: str) -> float:
    """A finite number >= 0."""
    value = _float(text)
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def fraction(text: str) -> float:
    """A number in (0, 1]."""
    value = _float(text)
    if not 0 < value <= 1:
        raise argparse.ArgumentTypeError(f"must lie in (0, 1], got {text}")
    return value
