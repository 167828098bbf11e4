"""Ready-made controllers: starting points for design, demos and tests."""

from __future__ import annotations

import math

import numpy as np

from . import ConfigError
from .control import (
    AdaptationMode,
    AdaptationParams,
    AdaptiveFuzzyController,
    ErrorDynamics,
    InputSource,
    Signal,
    SupervisoryParams,
)
from .fuzzy import Partition, TSSystem

__all__ = ["axis_controller", "AXIS_INPUTS"]


def _require_positive(value, field: str, unit: str) -> None:
    if (
        isinstance(value, bool)
        or not isinstance(value, int | float)
        or not (math.isfinite(value) and value > 0)
    ):
        raise ConfigError(field, f"must be a finite number > 0 {unit}, got {value!r}")


#: Input layouts for a first-order robot axis (eq. 23, q' = u).
#:
#: ``error_reference``: (e, r_m'): the ideal control u* = r_m' + k_1 e of eq. 5 is a
#: function of exactly these two signals, so a 2-input TS system can represent it.
#: ``state``: the plant state q alone: the paper's reading of "state feedback"
#: controllers fed with x and y (text after eq. 25).
#: ``error``: e alone.
AXIS_INPUTS = ("error_reference", "state", "error")


def axis_controller(
    *,
    mf_count: int = 5,
    inputs: str = "error_reference",
    error_range: float = 1.0,
    rate_range: float = 1.0,
    state_range: float = 10.0,
    pole: float = 1.0,
    adaptation_gain: float = 0.01,
    adaptation_mode: AdaptationMode = AdaptationMode.per_step,
    supervisory: bool = True,
    v_bar: float = 0.5,
    singletons: str = "ideal",
    name: str = "axis",
) -> AdaptiveFuzzyController:
    """A controller for one robot axis q' = u (eq. 23: f = 0, b = 1).

    ``mf_count`` evenly spaced triangular MFs per input; the input gains map
    ``error_range`` [m], ``rate_range`` [m/s] and ``state_range`` [m] onto [-1, 1].
    ``singletons='ideal'`` starts theta at the ideal control u* = r_m' + k_1 e
    sampled at the rule peaks (only for the error-based layouts); ``'zeros'``
    starts from zero and leaves everything to adaptation or design.
    ``adaptation_gain`` is nu >= 0 of eq. 9; 0 switches adaptation off.
    """
    if inputs not in AXIS_INPUTS:
        raise ConfigError("inputs", f"expected one of {AXIS_INPUTS}, got '{inputs}'")
    if singletons not in ("ideal", "zeros"):
        raise ConfigError("singletons", f"expected 'ideal' or 'zeros', got '{singletons}'")
    for field, value in (
        ("error_range", error_range),
        ("rate_range", rate_range),
        ("state_range", state_range),
    ):
        _require_positive(value, field, "[m] or [m/s]")
    _require_positive(pole, "pole", "(k_1 of eq. 5)")
    if not (
        isinstance(adaptation_gain, int | float) and math.isfinite(adaptation_gain) and adaptation_gain >= 0
    ):
        raise ConfigError("adaptation_gain", f"must be >= 0 (0: no adaptation), got {adaptation_gain!r}")
    # Partition.uniform caps mf_count (MAX_MFS_PER_INPUT) before the rule grid is built: at most
    # MAX_MFS_PER_INPUT^2 = MAX_RULES singletons for the two-input layout
    k1 = float(pole)
    dynamics = ErrorDynamics(k=np.array([k1]), Q=np.array([[1.0]]))
    part = Partition.uniform(mf_count=mf_count)
    peaks = np.array(part.peaks)
    if inputs == "error_reference":
        parts = [part, part]
        sources = [
            InputSource(signal=Signal.error, derivative=0),
            InputSource(signal=Signal.reference, derivative=1),
        ]
        gains = np.array([1.0 / error_range, 1.0 / rate_range])
        e, rdot = np.meshgrid(peaks * error_range, peaks * rate_range, indexing="ij")
        ideal = (rdot + k1 * e).ravel()
    elif inputs == "error":
        parts = [part]
        sources = [InputSource(signal=Signal.error, derivative=0)]
        gains = np.array([1.0 / error_range])
        ideal = k1 * peaks * error_range
    else:
        parts = [part]
        sources = [InputSource(signal=Signal.state, derivative=0)]
        gains = np.array([1.0 / state_range])
        ideal = np.zeros(mf_count)
        if singletons == "ideal":
            raise ConfigError(
                "singletons", "'ideal' needs an error-based input layout; use 'zeros' with inputs='state'"
            )
    theta = ideal if singletons == "ideal" else np.zeros_like(ideal)
    return AdaptiveFuzzyController(
        fuzzy=TSSystem(inputs=parts, singletons=np.ascontiguousarray(theta, dtype=float), input_gains=gains),
        error_dynamics=dynamics,
        inputs=sources,
        adaptation=AdaptationParams(
            enabled=adaptation_gain > 0, gain=max(adaptation_gain, 1e-300), mode=adaptation_mode
        ),
        supervisory=SupervisoryParams(enabled=supervisory, v_bar=v_bar, f_upper=0.0, b_lower=1.0),
        name=name,
    )
