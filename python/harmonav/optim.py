"""Optimisers behind a batch Problem: HS (eq. 11-14), IHS (eq. 15-16), DyHS (eq. 17), GA and PSO."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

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
    name: str,
    *,
    size: int | None = None,
    iterations: int | None = None,
    settings: str = "default",
    **kwargs: Any,
) -> Optimizer:
    """An optimiser by name (one of :data:`OPTIMIZERS`, any case).

    Args:
        name: DyHS, HS, IHS, GA or PSO.
        size: the harmonies (HMS), individuals or particles; default: the optimiser's own default.
        iterations: the iterations to run; default: the optimiser's own default.
        settings: "default" (each optimiser's defaults) or "paper", the settings of the paper's
            design protocol (DyHS: :meth:`DyHSParams.paper`, bw 0.01 and HMCR from 0.7; the others
            keep their defaults, which the paper does not state).
        **kwargs: any other keyword argument of the optimiser's constructor; overrides either preset.

    Raises:
        ConfigError: an unknown name (field ``optimizer``) or a bad setting (its field).
    """
    from . import ConfigError

    classes = {"DYHS": DyHS, "HS": HS, "IHS": IHS, "GA": GA, "PSO": PSO}
    size_keyword = {"DYHS": "memory_size", "HS": "memory_size", "IHS": "memory_size", "GA": "population_size"}
    key = name.upper()
    if key not in classes:
        raise ConfigError(f"optimizer: unknown optimiser '{name}' (expected one of {', '.join(OPTIMIZERS)})")
    if settings not in SETTINGS:
        raise ConfigError(f"settings: expected one of {', '.join(SETTINGS)}, got '{settings}'")
    if key == "DYHS" and settings == "paper":
        preset = DyHSParams.paper()
        kwargs = {**{f: getattr(preset, f) for f in _DYHS_FIELDS}, **kwargs}
    if size is not None:
        kwargs[size_keyword.get(key, "swarm_size")] = size
    if iterations is not None:
        kwargs["iterations"] = iterations
    return classes[key](**kwargs)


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
