"""Optimisers behind a batch Problem: HS (eq. 11-14), IHS (eq. 15-16), DyHS (eq. 17), GA and PSO."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ._core.optim import (
    GA,
    HS,
    IHS,
    PSO,
    Bounds,
    DyHS,
    DyHSParams,
    FunctionProblem,
    GAParams,
    HSParams,
    IHSParams,
    IterationRecord,
    MergeRule,
    Optimizer,
    Problem,
    PSOParams,
    Result,
    TestFunction,
    TestProblem,
    default_bounds,
)

__all__ = [
    "GA",
    "HS",
    "IHS",
    "PSO",
    "Bounds",
    "DyHS",
    "DyHSParams",
    "FunctionProblem",
    "GAParams",
    "HSParams",
    "IHSParams",
    "IterationRecord",
    "MergeRule",
    "OPTIMIZERS",
    "SETTINGS",
    "Optimizer",
    "PSOParams",
    "Problem",
    "Result",
    "TestFunction",
    "TestProblem",
    "default_bounds",
    "make_optimizer",
    "minimize",
]

#: Optimiser names accepted by :func:`make_optimizer`.
OPTIMIZERS = ("DyHS", "HS", "IHS", "GA", "PSO")


#: Settings presets of :func:`make_optimizer`.
SETTINGS = ("default", "paper")

_DYHS_FIELDS = ("hmcr_min", "hmcr_max", "par_min", "par_max", "bandwidth", "merge")


def make_optimizer(
    name: str, *, size: int = 10, iterations: int = 200, settings: str = "default", **kwargs
) -> Optimizer:
    """An optimiser by name with ``size`` harmonies / individuals / particles.

    ``settings``: "default" (each optimiser's defaults) or "paper", the settings of the paper's
    design protocol (DyHS: :meth:`DyHSParams.paper`, bw 0.01 and HMCR from 0.7; the others keep
    their defaults, which the paper does not state). Keyword arguments override either."""
    from . import ConfigError

    if settings not in SETTINGS:
        raise ConfigError(f"settings: expected one of {', '.join(SETTINGS)}, got '{settings}'")
    key = name.upper()
    if key == "DYHS":
        if settings == "paper":
            preset = DyHSParams.paper()
            kwargs = {**{f: getattr(preset, f) for f in _DYHS_FIELDS}, **kwargs}
        return DyHS(memory_size=size, iterations=iterations, **kwargs)
    if key == "HS":
        return HS(memory_size=size, iterations=iterations, **kwargs)
    if key == "IHS":
        return IHS(memory_size=size, iterations=iterations, **kwargs)
    if key == "GA":
        return GA(population_size=size, iterations=iterations, **kwargs)
    if key == "PSO":
        return PSO(swarm_size=size, iterations=iterations, **kwargs)

    raise ConfigError(f"optimizer: unknown optimiser '{name}' (expected one of {', '.join(OPTIMIZERS)})")


def minimize(
    cost: Callable[[np.ndarray], float] | Callable[[np.ndarray], np.ndarray],
    lower,
    upper,
    *,
    optimizer: Optimizer | None = None,
    batch: bool = False,
    seed: int = 0,
) -> Result:
    """Minimise a Python function over the box [lower, upper].

    ``cost(x)`` takes one (d,) array and returns a float, or with ``batch=True``
    ``cost(X)`` takes an (m, d) array (one candidate per row) and returns m costs.
    The optimiser defaults to DyHS with its default settings.
    """
    bounds = Bounds(lower=np.asarray(lower, dtype=float), upper=np.asarray(upper, dtype=float))
    problem = FunctionProblem(bounds=bounds, cost=cost, batch=batch)
    return (optimizer or DyHS()).minimize(problem, seed=seed)
