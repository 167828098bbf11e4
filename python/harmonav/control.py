"""The stable adaptive fuzzy tracking controller (sect. 2, eq. 3-9) and its file format."""

from ._core.control import (
    CONTROLLER_FORMAT_VERSION,
    AdaptationMode,
    AdaptationParams,
    AdaptiveFuzzyController,
    ControllerPair,
    ControlSignal,
    ErrorDynamics,
    InputSource,
    Signal,
    SupervisoryParams,
    ideal_control,
)

__all__ = [
    "CONTROLLER_FORMAT_VERSION",
    "AdaptationMode",
    "AdaptationParams",
    "AdaptiveFuzzyController",
    "ControlSignal",
    "ControllerPair",
    "ErrorDynamics",
    "InputSource",
    "Signal",
    "SupervisoryParams",
    "ideal_control",
]
