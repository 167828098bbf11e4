"""Controller design (sect. 3, 4.4): the harmony encoding of eq. 10 and 18-19, the
strategies BA, HASBA-Con and HASBA-Pref, training references (generated, or recorded
from navigation runs: :class:`ReferenceSet`), the design protocols
(:meth:`Protocol.paper`, :meth:`Protocol.navigation`), designed pairs, and the
controllers that ship with harmonav.

The evaluation loop runs in C++ (:class:`ControllerDesignProblem`); this package
puts the pieces together.
"""

from .._core.design import (
    AxisInputs,
    CandidateEvaluation,
    ControllerDesignProblem,
    DesignResult,
    EncodingParams,
    HarmonyEncoding,
    Strategy,
    Structure,
    TrainingCase,
    TrainingPath,
    TrainingPathParams,
    axis_base_controller,
    default_gain_range,
    design_controller,
    generate_training_path,
    paper_axis_params,
)
from ..references import (
    ReferenceSet,
    load_reference_pair_csv,
    load_reference_set,
    packaged_reference_sets,
    reference_set_folder,
    save_reference_pair_csv,
)
from .protocol import (
    CONFIGURATIONS,
    Configuration,
    PairDesign,
    Protocol,
    configuration,
    design_axis,
    design_pair,
    distance_iae,
    evaluate_pair,
    reference_speed_of,
    training_cases,
)
from .shipped import SHIPPED_PROTOCOLS, shipped_configurations, shipped_controllers, shipped_path

__all__ = [
    "CONFIGURATIONS",
    "SHIPPED_PROTOCOLS",
    "AxisInputs",
    "CandidateEvaluation",
    "Configuration",
    "ControllerDesignProblem",
    "DesignResult",
    "EncodingParams",
    "HarmonyEncoding",
    "PairDesign",
    "Protocol",
    "ReferenceSet",
    "Strategy",
    "Structure",
    "TrainingCase",
    "TrainingPath",
    "TrainingPathParams",
    "axis_base_controller",
    "configuration",
    "default_gain_range",
    "design_axis",
    "design_controller",
    "design_pair",
    "evaluate_pair",
    "generate_training_path",
    "load_reference_pair_csv",
    "load_reference_set",
    "packaged_reference_sets",
    "paper_axis_params",
    "distance_iae",
    "reference_set_folder",
    "reference_speed_of",
    "save_reference_pair_csv",
    "shipped_configurations",
    "shipped_controllers",
    "shipped_path",
    "training_cases",
]
