"""Ready-made controllers: starting points for design, demos and tests.

The construction is C++'s ``harmonav::design::axis_controller``, the one builder of the
design's base controller, the navigation's preset pair (``nav::default_controller_pair``)
and this module; the defaults come from a default-built ``AxisControllerParams``.
"""

from __future__ import annotations

from . import ConfigError
from ._core.design import AxisControllerParams, AxisInputs, AxisSingletons
from ._core.design import axis_controller as _axis_controller
from .control import AdaptationMode, AdaptiveFuzzyController

__all__ = ["axis_controller", "AXIS_INPUTS"]


#: Input layouts for a first-order robot axis (eq. 23, q' = u).
#:
#: ``error_reference``: (e, r_m'): the ideal control u* = r_m' + k_1 e of eq. 5 is a
#: function of exactly these two signals, so a 2-input TS system can represent it.
#: ``state``: the plant state q alone: the paper's reading of "state feedback"
#: controllers fed with x and y (text after eq. 25).
#: ``error``: e alone.
AXIS_INPUTS = tuple(AxisInputs.__members__)


_D = AxisControllerParams()  # the defaults: a default-built C++ struct


def axis_controller(
    *,
    mf_count: int = _D.mf_count,
    inputs: str = _D.inputs.name,
    error_range: float = _D.error_range,
    rate_range: float = _D.rate_range,
    state_range: float = _D.state_range,
    pole: float = _D.pole,
    adaptation_gain: float = _D.adaptation_gain,
    adaptation_mode: AdaptationMode = _D.adaptation_mode,
    supervisory: bool = _D.supervisory,
    v_bar: float = _D.v_bar,
    singletons: str = _D.singletons.name,
    name: str = _D.name,
) -> AdaptiveFuzzyController:
    """A controller for one robot axis q' = u (eq. 23: f = 0, b = 1).

    ``mf_count`` evenly spaced triangular MFs per input; the input gains map
    ``error_range`` [m], ``rate_range`` [m/s] and ``state_range`` [m] onto [-1, 1].
    ``singletons='ideal'`` starts theta at the ideal control u* = r_m' + k_1 e
    sampled at the rule peaks (only for the error-based layouts); ``'zeros'``
    starts from zero and leaves everything to adaptation or design.
    ``adaptation_gain`` 0 switches adaptation (eq. 9) off.
    """
    if inputs not in AxisInputs.__members__:
        raise ConfigError("inputs", f"expected one of {AXIS_INPUTS}, got '{inputs}'")
    if singletons not in AxisSingletons.__members__:
        raise ConfigError("singletons", f"expected 'ideal' or 'zeros', got '{singletons}'")
    return _axis_controller(
        inputs=AxisInputs.__members__[inputs],
        pole=pole,
        adaptation_gain=adaptation_gain,
        adaptation_mode=adaptation_mode,
        supervisory=supervisory,
        v_bar=v_bar,
        name=name,
        mf_count=mf_count,
        error_range=error_range,
        rate_range=rate_range,
        state_range=state_range,
        singletons=AxisSingletons.__members__[singletons],
    )
