"""
Harmony encoding of controllers and the strategies BA, HASBA-Con, HASBA-Pref
"""
from __future__ import annotations
import collections.abc
import harmonav._core.control
import harmonav._core.fuzzy
import harmonav._core.optim
import harmonav._core.sim
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AxisControllerParams', 'AxisInputs', 'AxisSingletons', 'CandidateEvaluation', 'ControllerDesignProblem', 'DesignResult', 'EncodingParams', 'HarmonyEncoding', 'Strategy', 'Structure', 'TrainingCase', 'TrainingPath', 'TrainingPathParams', 'axis_base_controller', 'axis_controller', 'default_gain_range', 'design_controller', 'generate_training_path', 'paper_axis_params', 'strategy_from_string', 'structure_from_string']
class Structure:
    """
    Fixed (5 MFs per input, all present) or variable (free structural flags)
    
    Members:
    
      fixed
    
      variable
    """
    __members__: typing.ClassVar[dict[str, Structure]]
    fixed: typing.ClassVar[Structure]
    variable: typing.ClassVar[Structure]
    @typing.overload
    def __eq__(self, other: Structure) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Structure) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Strategy:
    """
    The strategies of sect. 3.3
    
    Members:
    
      ba : the optimiser alone, theta fixed during each simulation
    
      con : HASBA-Con: adapted by eq. 9, the adapted theta written back
    
      pref : HASBA-Pref: with and without adaptation, the better decides
    """
    __members__: typing.ClassVar[dict[str, Strategy]]
    ba: typing.ClassVar[Strategy]
    con: typing.ClassVar[Strategy]
    pref: typing.ClassVar[Strategy]
    @typing.overload
    def __eq__(self, other: Strategy) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Strategy) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class AxisInputs:
    """
    Signals feeding an axis controller's fuzzy system
    
    Members:
    
      error_reference : (e, r_m')
    
      state : q alone (the paper's state feedback)
    
      error : e alone
    """
    __members__: typing.ClassVar[dict[str, AxisInputs]]
    error: typing.ClassVar[AxisInputs]
    error_reference: typing.ClassVar[AxisInputs]
    state: typing.ClassVar[AxisInputs]
    @typing.overload
    def __eq__(self, other: AxisInputs) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: AxisInputs) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class EncodingParams:
    """
    Settings of the harmony encoding (eq. 10, 18-19)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['structure', 'fixed_inner_mfs', 'max_inner_mfs', 'min_gap', 'input_gain_min', 'input_gain_max', 'output_gain_min', 'output_gain_max', 'theta_limit', 'log_gains']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, structure: Structure = ..., fixed_inner_mfs: int = 3, max_inner_mfs: int = 4, min_gap: float = 0.02, input_gain_min: list = ..., input_gain_max: list = ..., output_gain_min: float = 0.02, output_gain_max: float = 2.0, theta_limit: float = 1.0, log_gains: bool = True) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            structure: fixed (fixed_inner_mfs inner MFs per input) or variable (structural flags decide).
            fixed_inner_mfs: inner MFs per input with the fixed structure (3: 5 MFs in all).
            max_inner_mfs: inner MFs per input with the variable structure (4: 2 to 6 MFs).
            min_gap: the smallest distance between neighbouring peaks after decoding (scaled units).
            input_gain_min: the lower end of each input's scaling gain range (empty: default_gain_range).
            input_gain_max: the upper end of each input's range (empty: default_gain_range).
            output_gain_min: the lower end of the output gain g_u's range.
            output_gain_max: the upper end of g_u's range.
            theta_limit: singletons in [-theta_limit, theta_limit].
            log_gains: gains encoded as log10(gain) (they span decades).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def fixed_inner_mfs(self) -> int:
        """
        inner MFs per input with the fixed structure (3: 5 MFs in all).
        """
    @fixed_inner_mfs.setter
    def fixed_inner_mfs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def input_gain_max(self) -> list[float]:
        """
        the upper end of each input's range (empty: default_gain_range).
        """
    @input_gain_max.setter
    def input_gain_max(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def input_gain_min(self) -> list[float]:
        """
        the lower end of each input's scaling gain range (empty: default_gain_range).
        """
    @input_gain_min.setter
    def input_gain_min(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def log_gains(self) -> bool:
        """
        gains encoded as log10(gain) (they span decades).
        """
    @log_gains.setter
    def log_gains(self, arg0: bool) -> None:
        ...
    @property
    def max_inner_mfs(self) -> int:
        """
        inner MFs per input with the variable structure (4: 2 to 6 MFs).
        """
    @max_inner_mfs.setter
    def max_inner_mfs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_gap(self) -> float:
        """
        the smallest distance between neighbouring peaks after decoding (scaled units).
        """
    @min_gap.setter
    def min_gap(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def output_gain_max(self) -> float:
        """
        the upper end of g_u's range.
        """
    @output_gain_max.setter
    def output_gain_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def output_gain_min(self) -> float:
        """
        the lower end of the output gain g_u's range.
        """
    @output_gain_min.setter
    def output_gain_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def structure(self) -> Structure:
        """
        fixed (fixed_inner_mfs inner MFs per input) or variable (structural flags decide).
        """
    @structure.setter
    def structure(self, arg0: Structure) -> None:
        ...
    @property
    def theta_limit(self) -> float:
        """
        singletons in [-theta_limit, theta_limit].
        """
    @theta_limit.setter
    def theta_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HarmonyEncoding:
    """
    Z = [flags | centres | gains | singletons] (eq. 10, 18-19) and its decoding
    """
    def __init__(self, *, inputs: collections.abc.Sequence[harmonav._core.control.InputSource], params: EncodingParams = ...) -> None:
        """
        inputs: what feeds each fuzzy input (InputSource); params: the encoding's settings.
        """
    def __repr__(self) -> str:
        ...
    def decode(self, z: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> harmonav._core.fuzzy.TSSystem:
        """
        the fuzzy system of harmony z
        """
    def decode_controller(self, z: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], base: harmonav._core.control.AdaptiveFuzzyController) -> harmonav._core.control.AdaptiveFuzzyController:
        """
        the controller of harmony z, everything else from base
        """
    def encode(self, system: harmonav._core.fuzzy.TSSystem) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The harmony of the TSSystem `system`.
        """
    def mf_counts(self, z: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> list[int]:
        """
        The MFs present per input in harmony z.
        """
    @property
    def bounds(self) -> harmonav._core.optim.Bounds:
        ...
    @property
    def centre_offset(self) -> int:
        ...
    @property
    def dimension(self) -> int:
        ...
    @property
    def flag_offset(self) -> int:
        ...
    @property
    def gain_offset(self) -> int:
        ...
    @property
    def inner_per_input(self) -> int:
        ...
    @property
    def input_count(self) -> int:
        ...
    @property
    def inputs(self) -> list[harmonav._core.control.InputSource]:
        ...
    @property
    def mf_per_input(self) -> int:
        ...
    @property
    def params(self) -> EncodingParams:
        ...
    @property
    def rule_count(self) -> int:
        ...
    @property
    def theta_offset(self) -> int:
        ...
    @property
    def variable_names(self) -> list[str]:
        ...
class AxisSingletons:
    """
    where an axis controller's singletons start
    
    Members:
    
      ideal : the ideal control u* = r_m' + k_1 e of eq. 5 at the rule peaks
    
      zeros : zero: left to adaptation or design
    """
    __members__: typing.ClassVar[dict[str, AxisSingletons]]
    ideal: typing.ClassVar[AxisSingletons]
    zeros: typing.ClassVar[AxisSingletons]
    @typing.overload
    def __eq__(self, other: AxisSingletons) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: AxisSingletons) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class AxisControllerParams:
    """
    Settings of one robot axis's controller
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['inputs', 'pole', 'adaptation_gain', 'adaptation_mode', 'supervisory', 'v_bar', 'name', 'mf_count', 'error_range', 'rate_range', 'state_range', 'singletons']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, inputs: AxisInputs = ..., pole: float = 1.0, adaptation_gain: float = 0.01, adaptation_mode: harmonav._core.control.AdaptationMode = ..., supervisory: bool = True, v_bar: float = 0.5, name: str = 'axis', mf_count: int = 5, error_range: float = 1.0, rate_range: float = 1.0, state_range: float = 10.0, singletons: AxisSingletons = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            inputs: the fuzzy inputs (AxisInputs).
            pole: k_1 of the error dynamics [1/s].
            adaptation_gain: nu of eq. 9 (0: adaptation off).
            adaptation_mode: how eq. 9 is integrated.
            supervisory: whether u_s of eq. 8 acts.
            v_bar: V-bar of eq. 8.
            name: free text, kept in controller files.
            mf_count: uniform MFs per input.
            error_range: e [m] mapped onto [-1, 1] (gain 1 / range).
            rate_range: r_m' [m/s] mapped onto [-1, 1].
            state_range: q [m] mapped onto [-1, 1].
            singletons: where the singletons start (the ideal control of eq. 5, or zero).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def adaptation_gain(self) -> float:
        """
        nu of eq. 9 (0: adaptation off).
        """
    @adaptation_gain.setter
    def adaptation_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def adaptation_mode(self) -> harmonav._core.control.AdaptationMode:
        """
        how eq. 9 is integrated.
        """
    @adaptation_mode.setter
    def adaptation_mode(self, arg0: harmonav._core.control.AdaptationMode) -> None:
        ...
    @property
    def error_range(self) -> float:
        """
        e [m] mapped onto [-1, 1] (gain 1 / range).
        """
    @error_range.setter
    def error_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inputs(self) -> AxisInputs:
        """
        the fuzzy inputs (AxisInputs).
        """
    @inputs.setter
    def inputs(self, arg0: AxisInputs) -> None:
        ...
    @property
    def mf_count(self) -> int:
        """
        uniform MFs per input.
        """
    @mf_count.setter
    def mf_count(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        free text, kept in controller files.
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def pole(self) -> float:
        """
        k_1 of the error dynamics [1/s].
        """
    @pole.setter
    def pole(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_range(self) -> float:
        """
        r_m' [m/s] mapped onto [-1, 1].
        """
    @rate_range.setter
    def rate_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def singletons(self) -> AxisSingletons:
        """
        where the singletons start (the ideal control of eq. 5, or zero).
        """
    @singletons.setter
    def singletons(self, arg0: AxisSingletons) -> None:
        ...
    @property
    def state_range(self) -> float:
        """
        q [m] mapped onto [-1, 1].
        """
    @state_range.setter
    def state_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def supervisory(self) -> bool:
        """
        whether u_s of eq. 8 acts.
        """
    @supervisory.setter
    def supervisory(self, arg0: bool) -> None:
        ...
    @property
    def v_bar(self) -> float:
        """
        V-bar of eq. 8.
        """
    @v_bar.setter
    def v_bar(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrainingPathParams:
    """
    Settings of the training reference generator
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['speed', 'planned_length', 'fraction', 'segments', 'max_curvature', 'goal_heading', 'goal_pull', 'replan_jump', 'start_offset', 'dt']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, speed: float = 0.15, planned_length: float = 3.0, fraction: float = 0.25, segments: int = 10, max_curvature: float = 1.0, goal_heading: float = 1.5707963267948966, goal_pull: float = 0.6, replan_jump: float = 0.05, start_offset: float = 0.3, dt: float = 1.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            speed: the robot's speed along the path [m/s].
            planned_length: the length of one planned path [m].
            fraction: the fraction of each planned path tracked before replanning (sect. 4.2).
            segments: planned paths (tracked fractions) in one reference.
            max_curvature: the largest path curvature [1/m].
            goal_heading: the direction of the goal [rad].
            goal_pull: curvature per radian of heading error turning the path toward the goal [1/m].
            replan_jump: the largest offset between a segment's end and the next one's start [m].
            start_offset: the robot starts this far behind the first point [m].
            dt: the sampling time [s].
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def dt(self) -> float:
        """
        the sampling time [s].
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fraction(self) -> float:
        """
        the fraction of each planned path tracked before replanning (sect. 4.2).
        """
    @fraction.setter
    def fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_heading(self) -> float:
        """
        the direction of the goal [rad].
        """
    @goal_heading.setter
    def goal_heading(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_pull(self) -> float:
        """
        curvature per radian of heading error turning the path toward the goal [1/m].
        """
    @goal_pull.setter
    def goal_pull(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_curvature(self) -> float:
        """
        the largest path curvature [1/m].
        """
    @max_curvature.setter
    def max_curvature(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def planned_length(self) -> float:
        """
        the length of one planned path [m].
        """
    @planned_length.setter
    def planned_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def replan_jump(self) -> float:
        """
        the largest offset between a segment's end and the next one's start [m].
        """
    @replan_jump.setter
    def replan_jump(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def segments(self) -> int:
        """
        planned paths (tracked fractions) in one reference.
        """
    @segments.setter
    def segments(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        the robot's speed along the path [m/s].
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_offset(self) -> float:
        """
        the robot starts this far behind the first point [m].
        """
    @start_offset.setter
    def start_offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrainingPath:
    """
    A sampled reference pair (x_r(t), y_r(t)) with velocities
    """
    def __init__(self, *, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], vx: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], vy: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], x0: typing.SupportsFloat | typing.SupportsIndex, y0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        t: the sample times [s] (>= 2); x, y: the reference positions [m]; vx, vy: their velocities
        [m/s]; x0, y0: the robot's start [m].
        """
    def __repr__(self) -> str:
        ...
    def x_reference(self) -> harmonav._core.sim.Reference:
        ...
    def y_reference(self) -> harmonav._core.sim.Reference:
        ...
    @property
    def duration(self) -> float:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def vx(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def vy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def x0(self) -> float:
        ...
    @property
    def y(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def y0(self) -> float:
        ...
class TrainingCase:
    """
    One training reference with its simulation settings
    """
    options: harmonav._core.sim.SimulationOptions
    reference: harmonav._core.sim.Reference
    def __init__(self, *, reference: harmonav._core.sim.Reference, options: harmonav._core.sim.SimulationOptions, weight: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        """
        reference: the sim.Reference tracked; options: its SimulationOptions; weight: its share of the cost.
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    @property
    def weight(self) -> float:
        ...
    @weight.setter
    def weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CandidateEvaluation:
    """
    One candidate under one strategy
    """
    def __repr__(self) -> str:
        ...
    @property
    def adapted(self) -> bool:
        ...
    @property
    def cost(self) -> float:
        ...
    @property
    def iae_adaptive(self) -> float:
        ...
    @property
    def iae_fixed(self) -> float:
        ...
    @property
    def simulations(self) -> int:
        ...
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class ControllerDesignProblem(harmonav._core.optim.Problem):
    """
    Design of one controller as an optim.Problem: harmony -> controller -> simulations -> IAE.
    Its calls release the GIL and are safe from many threads (the simulation counter is atomic).
    """
    def __init__(self, *, base: harmonav._core.control.AdaptiveFuzzyController, plant: harmonav._core.sim.Plant, cases: collections.abc.Sequence[TrainingCase], encoding: HarmonyEncoding, strategy: Strategy) -> None:
        """
        Args:
            base: the controller whose fuzzy system each harmony replaces.
            plant: the sim.Plant simulated.
            cases: the TrainingCase list (references and options).
            encoding: the HarmonyEncoding of the candidates.
            strategy: BA, HASBA-Con or HASBA-Pref (Strategy).
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def evaluate(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], int]:
        """
        the strategy on the rows of X: (costs, X with written-back theta, evaluations)
        """
    def evaluate_candidate(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], strategy: Strategy | None = None) -> CandidateEvaluation:
        """
        The CandidateEvaluation of harmony z under `strategy` (default: the problem's).
        """
    def training_iae(self, controller: harmonav._core.control.AdaptiveFuzzyController) -> float:
        """
        The weighted training IAE of `controller` over the cases.
        """
    @property
    def adaptive_base(self) -> harmonav._core.control.AdaptiveFuzzyController:
        ...
    @property
    def base(self) -> harmonav._core.control.AdaptiveFuzzyController:
        ...
    @property
    def encoding(self) -> HarmonyEncoding:
        ...
    @property
    def fixed_base(self) -> harmonav._core.control.AdaptiveFuzzyController:
        ...
    @property
    def simulations(self) -> int:
        ...
    @property
    def strategy(self) -> Strategy:
        ...
class DesignResult:
    """
    A designed controller
    """
    def __repr__(self) -> str:
        ...
    @property
    def active_rules(self) -> int:
        ...
    @property
    def adaptation_enabled(self) -> bool:
        ...
    @property
    def controller(self) -> harmonav._core.control.AdaptiveFuzzyController:
        ...
    @property
    def cost(self) -> float:
        ...
    @property
    def harmony(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def mf_counts(self) -> list[int]:
        ...
    @property
    def optimization(self) -> harmonav._core.optim.Result:
        ...
    @property
    def simulations(self) -> int:
        ...
    @property
    def training_iae(self) -> float:
        ...
def axis_base_controller(*, inputs: AxisInputs = ..., pole: float = 1.0, adaptation_gain: float = 0.01, adaptation_mode: harmonav._core.control.AdaptationMode = ..., supervisory: bool = True, v_bar: float = 0.5, name: str = 'axis', mf_count: int = 5, error_range: float = 1.0, rate_range: float = 1.0, state_range: float = 10.0, singletons: AxisSingletons = ...) -> harmonav._core.control.AdaptiveFuzzyController:
    """
    The base controller a design replaces the fuzzy system of: axis_controller with zero singletons.
    
    Args:
        inputs: the fuzzy inputs (AxisInputs).
        pole: k_1 of the error dynamics [1/s].
        adaptation_gain: nu of eq. 9 (0: adaptation off).
        adaptation_mode: how eq. 9 is integrated.
        supervisory: whether u_s of eq. 8 acts.
        v_bar: V-bar of eq. 8.
        name: free text, kept in controller files.
        mf_count: uniform MFs per input.
        error_range: e [m] mapped onto [-1, 1] (gain 1 / range).
        rate_range: r_m' [m/s] mapped onto [-1, 1].
        state_range: q [m] mapped onto [-1, 1].
        singletons: where the singletons start (the ideal control of eq. 5, or zero).
    
    Raises:
        ConfigError: a setting out of its range, naming the field and the value.
    """
def axis_controller(*, inputs: AxisInputs = ..., pole: float = 1.0, adaptation_gain: float = 0.01, adaptation_mode: harmonav._core.control.AdaptationMode = ..., supervisory: bool = True, v_bar: float = 0.5, name: str = 'axis', mf_count: int = 5, error_range: float = 1.0, rate_range: float = 1.0, state_range: float = 10.0, singletons: AxisSingletons = ...) -> harmonav._core.control.AdaptiveFuzzyController:
    """
    A controller for one robot axis q' = u (eq. 23).
    
    Args:
        inputs: the fuzzy inputs (AxisInputs).
        pole: k_1 of the error dynamics [1/s].
        adaptation_gain: nu of eq. 9 (0: adaptation off).
        adaptation_mode: how eq. 9 is integrated.
        supervisory: whether u_s of eq. 8 acts.
        v_bar: V-bar of eq. 8.
        name: free text, kept in controller files.
        mf_count: uniform MFs per input.
        error_range: e [m] mapped onto [-1, 1] (gain 1 / range).
        rate_range: r_m' [m/s] mapped onto [-1, 1].
        state_range: q [m] mapped onto [-1, 1].
        singletons: where the singletons start (the ideal control of eq. 5, or zero).
    
    Raises:
        ConfigError: a setting out of its range, naming the field and the value.
    """
def default_gain_range(source: harmonav._core.control.InputSource) -> tuple[float, float]:
    """
    The (min, max) scaling gain range of an input fed by `source` (an InputSource): error e [0.5, 20] 1/m,
    reference velocity r_m' [1, 50] s/m, state q or reference r_m [0.02, 2] 1/m, else [0.1, 10].
    """
def design_controller(problem: ControllerDesignProblem, optimizer: harmonav._core.optim.Optimizer, *, seed: typing.SupportsInt | typing.SupportsIndex = 0, threads: typing.SupportsInt | typing.SupportsIndex = 1, record_history: bool = True) -> DesignResult:
    """
    Runs the optimiser on the design problem and delivers the controller.
    
    Args:
        problem: the ControllerDesignProblem.
        optimizer: the optim.Optimizer (DyHS, HS, IHS, GA, PSO).
        seed: the random seed.
        threads: threads evaluating the candidates (0: one per core).
        record_history: keep the optimiser's history in the result.
    """
def generate_training_path(params: TrainingPathParams = ..., *, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> TrainingPath:
    """
    A reference pair like the image-plane planner's: params, its settings; seed, the random seed.
    """
def paper_axis_params(axis: str) -> AxisControllerParams:
    """
    The paper's settings of the x- or y-direction controller (sect. 4.4): AxisControllerParams()
    named "x" or "y" with adaptation gain nu_x = 0.01 or nu_y = 0.1.
    
    Args:
        axis: "x" or "y".
    
    Raises:
        ConfigError: another axis (field axis).
    """
def strategy_from_string(name: str) -> Strategy:
    """
    The Strategy of that `name`.
    """
def structure_from_string(name: str) -> Structure:
    """
    The Structure of that `name`.
    """
