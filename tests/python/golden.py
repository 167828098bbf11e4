"""Readers for the golden files in tests/data (shared with the C++ suites)."""

from __future__ import annotations

import pathlib

import numpy as np


def load_uc(data: pathlib.Path) -> np.ndarray:
    return np.loadtxt(data / "golden_uc.csv", delimiter=",", skiprows=1)


def load_sim(data: pathlib.Path, mode: str) -> tuple[np.ndarray, float, np.ndarray]:
    rows, iae, theta = [], None, None
    for line in (data / f"golden_sim_{mode}.csv").read_text().splitlines()[1:]:
        if line.startswith("# iae,"):
            iae = float(line[6:])
        elif line.startswith("# theta,"):
            theta = np.array([float(v) for v in line[8:].split(",")])
        elif line:
            rows.append([float(v) for v in line.split(",")])
    return np.array(rows), iae, theta
