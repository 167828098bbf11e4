"""Plants, references, RK4 and the candidate controller simulation (Algorithm 1, eq. 11)."""

from ._core.sim import (
    CartPole,
    Duffing,
    Interpolation,
    Plant,
    Pose,
    Reference,
    ReferenceTable,
    SimulationOptions,
    SimulationResult,
    Traces,
    make_reference_table,
    simulate,
    simulate_ideal,
    unicycle_step,
)

__all__ = [
    "CartPole",
    "Duffing",
    "Interpolation",
    "Plant",
    "Pose",
    "Reference",
    "ReferenceTable",
    "SimulationOptions",
    "SimulationResult",
    "Traces",
    "make_reference_table",
    "simulate",
    "simulate_ideal",
    "unicycle_step",
]
