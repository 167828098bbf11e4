"""Closed-loop throughput of the candidate controller simulation (Algorithm 1).

The paper's configuration: a 2-input controller with 5 triangular MFs per input
(25 rules), supervisory control (eq. 8) and per-step adaptation (eq. 9) on, the
robot-axis integrator q' = u (eq. 23), 1 s sampling time. Measured side by side
in one run:

- harmonav through the Python bindings, one call simulating a whole run
  (reference evaluated inside, and on a prebuilt ReferenceTable);
- the same loop in plain Python;
- the same loop in numpy, vectorised across a batch of controllers (10 by default: one
  harmony memory; --batches 1,10,100,1000 for several), counted per controller-step.

Usage: python bench/core/bench_closed_loop.py [--steps N] [--batches B,...] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import time

import numpy as np

from harmonav import presets
from harmonav.sim import Plant, Reference, SimulationOptions, make_reference_table, simulate

AMP, OMEGA = 1.0, 0.05


def best_of(fn, repeat: int) -> float:
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def controller():
    return presets.axis_controller(
        mf_count=5, adaptation_gain=0.01, supervisory=True, v_bar=0.5, singletons="ideal"
    )


def harmonav_run(steps: int, table: bool):
    c = controller()
    options = SimulationOptions(t_final=float(steps), dt=1.0)
    ref = Reference.sine(amplitude=AMP, omega=OMEGA)
    plant = Plant.integrator()
    if table:
        tab = make_reference_table(c, ref, options)
        return lambda: simulate(c, plant, tab, options)
    return lambda: simulate(c, plant, ref, options)


def parameters():
    c = controller()
    fz = c.fuzzy
    peaks = [np.array(p.peaks) for p in fz.inputs]
    return (
        peaks,
        np.array(fz.input_gains),
        np.array(fz.singletons),
        float(c.error_dynamics.P[0, 0]),
        float(c.error_dynamics.k[0]),
        c.supervisory.v_bar,
        c.adaptation.gain,
    )


def python_loop(steps: int) -> float:
    """Algorithm 1 step by step in plain Python; returns the IAE."""
    peaks, gains, theta0, P, k1, v_bar, nu = parameters()
    theta = list(theta0)
    p0, p1 = list(peaks[0]), list(peaks[1])
    g0, g1 = float(gains[0]), float(gains[1])
    q, iae, dt = 0.0, 0.0, 1.0

    def fire(p, x):
        x = -1.0 if x < -1.0 else (1.0 if x > 1.0 else x)
        i = 0
        while i < len(p) - 2 and x >= p[i + 1]:
            i += 1
        w = (x - p[i]) / (p[i + 1] - p[i])
        return i, 1.0 - w, w

    for k in range(steps + 1):
        t = k * dt
        r = AMP * math.sin(OMEGA * t)
        rd = AMP * OMEGA * math.cos(OMEGA * t)
        e = r - q
        i, a0, a1 = fire(p0, g0 * e)
        j, b0, b1 = fire(p1, g1 * rd)
        rules = (i * 5 + j, i * 5 + j + 1, (i + 1) * 5 + j, (i + 1) * 5 + j + 1)
        xi = (a0 * b0, a0 * b1, a1 * b0, a1 * b1)
        s = xi[0] + xi[1] + xi[2] + xi[3]
        uc = sum(theta[rl] * x / s for rl, x in zip(rules, xi, strict=True))
        v = 0.5 * P * e * e
        us = 0.0
        if v > v_bar:
            us = math.copysign(1.0, e * P) * (abs(uc) + abs(rd) + abs(k1 * e))
        iae += abs(e) * dt
        if k == steps:
            break
        f = dt * nu * e * P / s
        for rl, x in zip(rules, xi, strict=True):
            theta[rl] += f * x
        q += dt * (uc + us)
    return iae


def numpy_batch(steps: int, batch: int = 10) -> float:
    """The same loop vectorised across `batch` controllers; returns the mean IAE."""
    peaks, gains, theta0, P, k1, v_bar, nu = parameters()
    theta = np.tile(theta0, (batch, 1))
    pk = [np.tile(p, (batch, 1)) for p in peaks]
    q = np.zeros(batch)
    iae = np.zeros(batch)
    rows = np.arange(batch)
    dt = 1.0

    def fire(p, x):
        x = np.clip(x, -1.0, 1.0)
        i = np.minimum((x[:, None] >= p[:, 1:-1]).sum(axis=1), p.shape[1] - 2)
        lo, hi = p[rows, i], p[rows, i + 1]
        w = (x - lo) / (hi - lo)
        return i, 1.0 - w, w

    for k in range(steps + 1):
        t = k * dt
        r = AMP * math.sin(OMEGA * t)
        rd = AMP * OMEGA * math.cos(OMEGA * t)
        e = r - q
        i, a0, a1 = fire(pk[0], gains[0] * e)
        j, b0, b1 = fire(pk[1], np.full(batch, gains[1] * rd))
        rules = np.stack([i * 5 + j, i * 5 + j + 1, (i + 1) * 5 + j, (i + 1) * 5 + j + 1], axis=1)
        xi = np.stack([a0 * b0, a0 * b1, a1 * b0, a1 * b1], axis=1)
        xi /= xi.sum(axis=1, keepdims=True)
        uc = (theta[rows[:, None], rules] * xi).sum(axis=1)
        v = 0.5 * P * e * e
        us = np.where(v > v_bar, np.sign(e * P) * (np.abs(uc) + abs(rd) + np.abs(k1 * e)), 0.0)
        iae += np.abs(e) * dt
        if k == steps:
            break
        np.add.at(theta, (rows[:, None], rules), (dt * nu * e * P)[:, None] * xi)
        q = q + dt * (uc + us)
    return float(iae.mean())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=2_000_000, help="sampling steps of the harmonav runs")
    ap.add_argument("--slow-steps", type=int, default=20_000, help="steps of the Python and numpy runs")
    ap.add_argument(
        "--batches", default="10", help="numpy batch sizes (controllers per vectorised run), comma-separated"
    )
    ap.add_argument("--json", default="", help="write the figures to this JSON file")
    args = ap.parse_args()

    # the implementations agree (same IAE on the same run)
    n = 2000
    c = controller()
    ref = simulate(
        c, Plant.integrator(), Reference.sine(amplitude=AMP, omega=OMEGA), SimulationOptions(t_final=n)
    )
    assert abs(python_loop(n) - ref.iae) < 1e-9 * max(1.0, ref.iae), (python_loop(n), ref.iae)
    assert abs(numpy_batch(n) - ref.iae) < 1e-9 * max(1.0, ref.iae)

    steps = args.steps
    t_ref = best_of(harmonav_run(steps, table=False), 5)
    t_tab = best_of(harmonav_run(steps, table=True), 5)
    slow = args.slow_steps
    t_py = best_of(lambda: python_loop(slow), 3)
    batches = [int(b) for b in args.batches.split(",")]
    for b in batches:  # identical controllers: every member of the batch has the run's IAE
        assert abs(
            numpy_batch(200, b)
            - simulate(
                c,
                Plant.integrator(),
                Reference.sine(amplitude=AMP, omega=OMEGA),
                SimulationOptions(t_final=200),
            ).iae
        ) < 1e-9 * max(1.0, ref.iae)
    t_np = {b: best_of(lambda b=b: numpy_batch(slow, b), 3) for b in batches}

    rate_ref = steps / t_ref
    rate_tab = steps / t_tab
    rate_py = slow / t_py
    rate_np = {b: b * slow / t for b, t in t_np.items()}  # controller-steps
    rows = [
        ("harmonav, reference evaluated inside (steps/s)", rate_ref),
        ("harmonav, prebuilt ReferenceTable (steps/s)", rate_tab),
        ("plain Python loop (steps/s)", rate_py),
    ] + [(f"numpy, batch of {b} controllers (controller-steps/s)", r) for b, r in rate_np.items()]
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, one core used")
    for name, rate in rows:
        print(f"{name:55s} {rate:14,.0f}")
    print(f"ratio harmonav / plain Python:        {rate_ref / rate_py:8.0f}x")
    for b, r in rate_np.items():
        print(f"ratio harmonav / numpy batch of {b}: {rate_ref / r:8.1f}x (per controller-step)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({name: rate for name, rate in rows}, f, indent=2)


if __name__ == "__main__":
    main()
