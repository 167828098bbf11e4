"""Writes the golden files shared by the C++ and Python suites.

The expected values are computed here from the paper's equations with an
implementation of its own (numpy only, no harmonav), so the suites compare the
library against an independent reading of eq. 7-9, 11 and Algorithm 1:

- golden_controller.json: a two-input controller (one absent inner MF);
- golden_uc.csv: u_c (eq. 7) at random inputs, saturation included;
- golden_sim_per_step.csv, golden_sim_continuous.csv: a closed-loop run on
  the robot-axis integrator q' = u (eq. 23) tracking a sine, with the
  supervisory control (eq. 8) and adaptation (eq. 9) on, per-step and
  continuous; the last line holds the IAE (eq. 11) and the final theta.

Run from the repository root: python tests/data/make_golden.py
"""

from __future__ import annotations

import json
import pathlib

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent

INNER = [[-0.6, 0.1, 0.45], [-0.3, 0.0, 0.7]]
FLAGS = [[1.0, 0.3, 0.8], [0.9, 0.6, 0.5]]  # input 0: MF at 0.1 absent
GAINS = [0.8, 1.6]
OUTPUT_GAIN = 1.3
K1, Q11 = 0.8, 2.0
P11 = Q11 / (2.0 * K1)  # n = 1: -2 k P = -Q
NU = 0.05
V_BAR = 0.02
RULES = 25
THETA0 = [round(np.sin(0.7 * rule) * 0.9 + 0.05 * rule - 0.6, 6) for rule in range(RULES)]
AMP, OMEGA, OFFSET = 0.8, 0.3, 0.2
DT, T_FINAL, Q0 = 0.5, 20.0, 0.3


def controller_json(mode: str) -> dict:
    return {
        "format": "harmonav.controller",
        "version": 1,
        "name": "golden",
        "order": 1,
        "inputs": [
            {
                "signal": "error",
                "derivative": 0,
                "gain": GAINS[0],
                "partition": {"type": "triangular", "inner_peaks": INNER[0], "inner_flags": FLAGS[0]},
            },
            {
                "signal": "reference",
                "derivative": 1,
                "gain": GAINS[1],
                "partition": {"type": "triangular", "inner_peaks": INNER[1], "inner_flags": FLAGS[1]},
            },
        ],
        "output_gain": OUTPUT_GAIN,
        "singletons": THETA0,
        "error_dynamics": {"k": [K1], "Q": [[Q11]]},
        "adaptation": {"enabled": True, "gain": NU, "mode": mode, "theta_bound": None},
        "supervisory": {"enabled": True, "v_bar": V_BAR, "f_upper": 0.0, "b_lower": 1.0},
        "fuzzy_control": {"enabled": True},
        "metadata": {"purpose": "golden file shared by the C++ and Python suites"},
    }


def memberships(i: int, x: float) -> np.ndarray:
    """Degrees of the 5 MFs of input i at scaled x: triangles between present neighbours."""
    peaks = np.array([-1.0, *INNER[i], 1.0])
    present = np.array([True, *[f >= 0.5 for f in FLAGS[i]], True])
    xs = min(max(x, -1.0), 1.0)
    mu = np.zeros(5)
    idx = np.flatnonzero(present)
    for a, b in zip(idx[:-1], idx[1:], strict=True):
        if peaks[a] <= xs <= peaks[b]:
            w = (xs - peaks[a]) / (peaks[b] - peaks[a])
            mu[a], mu[b] = 1.0 - w, w
            break
    return mu


def xi_of(x: np.ndarray) -> np.ndarray:
    m0 = memberships(0, GAINS[0] * x[0])
    m1 = memberships(1, GAINS[1] * x[1])
    alpha = np.outer(m0, m1).ravel()  # product t-norm, row-major
    return alpha / alpha.sum()


def u_c(x: np.ndarray, theta: np.ndarray) -> float:
    return OUTPUT_GAIN * float(theta @ xi_of(x))


def reference(t: float) -> tuple[float, float]:
    return OFFSET + AMP * np.sin(OMEGA * t), AMP * OMEGA * np.cos(OMEGA * t)


def control(q: float, t: float, theta: np.ndarray):
    r, rdot = reference(t)
    e = r - q
    x = np.array([e, rdot])
    uc = u_c(x, theta)
    v = 0.5 * P11 * e * e
    us = 0.0
    if v > V_BAR:  # eq. (8), f^U = 0, b_L = 1
        us = np.sign(e * P11) * (abs(uc) + abs(rdot) + abs(K1 * e))
    rate = NU * e * P11 * xi_of(x)  # eq. (9)
    return r, rdot, e, uc, us, v, rate


def simulate(mode: str) -> tuple[np.ndarray, float, np.ndarray]:
    steps = int(round(T_FINAL / DT))
    q, theta = Q0, np.array(THETA0, dtype=float)
    rows, iae = [], 0.0
    for k in range(steps + 1):
        t = k * DT
        r, rdot, e, uc, us, v, rate = control(q, t, theta)
        iae += abs(e) * DT
        rows.append([t, r, rdot, q, e, uc + us, uc, us, v])
        if k == steps:
            break
        if mode == "per_step":
            theta = theta + DT * rate
            q = q + DT * (uc + us)
        else:  # RK4 on (q, theta), control inside every stage, 2 substeps
            h = DT / 2
            for j in range(2):
                t0 = t + j * h

                def f(tt, y):
                    _, _, _, uc_, us_, _, rate_ = control(y[0], tt, y[1:])
                    return np.concatenate([[uc_ + us_], rate_])

                y = np.concatenate([[q], theta])
                k1 = f(t0, y)
                k2 = f(t0 + h / 2, y + h / 2 * k1)
                k3 = f(t0 + h / 2, y + h / 2 * k2)
                k4 = f(t0 + h, y + h * k3)
                y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
                q, theta = y[0], y[1:]
    return np.array(rows), iae, theta


def main() -> None:
    (HERE / "golden_controller.json").write_text(json.dumps(controller_json("per_step"), indent=2) + "\n")
    (HERE / "golden_controller_continuous.json").write_text(
        json.dumps(controller_json("continuous"), indent=2) + "\n"
    )
    rng = np.random.default_rng(20240611)
    lines = ["x0,x1,u_c"]
    theta = np.array(THETA0)
    for _ in range(200):
        x = np.array([rng.uniform(-2.0, 2.0), rng.uniform(-1.0, 1.0)])
        lines.append(f"{float(x[0])!r},{float(x[1])!r},{u_c(x, theta)!r}")
    (HERE / "golden_uc.csv").write_text("\n".join(lines) + "\n")
    for mode in ("per_step", "continuous"):
        rows, iae, theta_end = simulate(mode)
        out = ["t,r,rdot,q,e,u,u_c,u_s,v_e"]
        out += [",".join(repr(float(v)) for v in row) for row in rows]
        out.append("# iae," + repr(float(iae)))
        out.append("# theta," + ",".join(repr(float(v)) for v in theta_end))
        (HERE / f"golden_sim_{mode}.csv").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
