"""
The stable adaptive fuzzy tracking controller (eq. 3-9)
"""
from __future__ import annotations
import collections.abc
import harmonav._core.fuzzy
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AdaptationMode', 'AdaptationParams', 'AdaptiveFuzzyController', 'CONTROLLER_FORMAT_VERSION', 'ControlSignal', 'ControllerPair', 'ErrorDynamics', 'InputSource', 'Signal', 'SupervisoryParams', 'ideal_control']
class Signal:
    """
    Which signal feeds a fuzzy input
    
    Members:
    
      state : q^(d), a plant state
    
      error : e^(d) = r_m^(d) - q^(d)
    
      reference : r_m^(d)
    """
    __members__: typing.ClassVar[dict[str, Signal]]
    error: typing.ClassVar[Signal]
    reference: typing.ClassVar[Signal]
    state: typing.ClassVar[Signal]
    @typing.overload
    def __eq__(self, other: Signal) -> bool:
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
    def __ne__(self, other: Signal) -> bool:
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
class InputSource:
    """
    One fuzzy input: a signal and its derivative order
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['signal', 'derivative']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, signal: Signal = ..., derivative: int = 0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            signal: the Signal (state q, error e or reference r_m).
            derivative: its derivative order d (0: the signal itself).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def derivative(self) -> int:
        """
        its derivative order d (0: the signal itself).
        """
    @derivative.setter
    def derivative(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def signal(self) -> Signal:
        """
        the Signal (state q, error e or reference r_m).
        """
    @signal.setter
    def signal(self, arg0: Signal) -> None:
        ...
class AdaptationMode:
    """
    How eq. 9 is integrated
    
    Members:
    
      per_step : once per sampling step, control held (Algorithm 1)
    
      continuous : inside every RK4 stage, with the plant (Wang)
    """
    __members__: typing.ClassVar[dict[str, AdaptationMode]]
    continuous: typing.ClassVar[AdaptationMode]
    per_step: typing.ClassVar[AdaptationMode]
    @typing.overload
    def __eq__(self, other: AdaptationMode) -> bool:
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
    def __ne__(self, other: AdaptationMode) -> bool:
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
class AdaptationParams:
    """
    eq. (9): theta' = nu e^T p_n xi
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['enabled', 'gain', 'mode', 'theta_bound']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, enabled: bool = True, gain: float = 0.01, mode: AdaptationMode = ..., theta_bound: float = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            enabled: whether theta adapts.
            gain: nu, the adaptation gain (> 0).
            mode: how eq. 9 is integrated (AdaptationMode: per step, or continuous with the plant).
            theta_bound: a bound on |theta_l| kept by projection (inf: none).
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
    def enabled(self) -> bool:
        """
        whether theta adapts.
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def gain(self) -> float:
        """
        nu, the adaptation gain (> 0).
        """
    @gain.setter
    def gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode(self) -> AdaptationMode:
        """
        how eq. 9 is integrated (AdaptationMode: per step, or continuous with the plant).
        """
    @mode.setter
    def mode(self, arg0: AdaptationMode) -> None:
        ...
    @property
    def theta_bound(self) -> float:
        """
        a bound on |theta_l| kept by projection (inf: none).
        """
    @theta_bound.setter
    def theta_bound(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SupervisoryParams:
    """
    eq. (8): u_s = I* sgn(e^T P b_c) [|u_c| + (f^U + |r_m^(n)| + |k^T e|) / b_L]
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['enabled', 'v_bar', 'f_upper', 'b_lower']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, enabled: bool = True, v_bar: float = 1.0, f_upper: float = 0.0, b_lower: float = 1.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            enabled: whether u_s acts.
            v_bar: V-bar, u_s acts when V_e = e^T P e / 2 exceeds it.
            f_upper: f^U, a bound on |f(q)| of the plant.
            b_lower: b_L, a lower bound of the plant's b (0 < b_L <= b).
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
    def b_lower(self) -> float:
        """
        b_L, a lower bound of the plant's b (0 < b_L <= b).
        """
    @b_lower.setter
    def b_lower(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        whether u_s acts.
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def f_upper(self) -> float:
        """
        f^U, a bound on |f(q)| of the plant.
        """
    @f_upper.setter
    def f_upper(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_bar(self) -> float:
        """
        V-bar, u_s acts when V_e = e^T P e / 2 exceeds it.
        """
    @v_bar.setter
    def v_bar(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ControlSignal:
    """
    The values of one control evaluation
    """
    def __repr__(self) -> str:
        ...
    @property
    def e(self) -> float:
        ...
    @property
    def ep(self) -> float:
        """
        e^T p_n
        """
    @property
    def ok(self) -> bool:
        ...
    @property
    def u(self) -> float:
        ...
    @property
    def u_c(self) -> float:
        ...
    @property
    def u_s(self) -> float:
        ...
    @property
    def v_e(self) -> float:
        ...
class ErrorDynamics:
    """
    Desired error dynamics e^(n) + k_n e^(n-1) + ... + k_1 e = 0 and P solving
    Lambda^T P + P Lambda = -Q
    """
    @staticmethod
    def from_P(*, k: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> ErrorDynamics:
        """
        Error dynamics with a given P (Q follows from it).
        
        Args:
            k: (k_1, ..., k_n), the coefficients of a Hurwitz polynomial (eq. 5).
            P: the symmetric positive definite (n, n) Lyapunov matrix.
        """
    @staticmethod
    def gains_for_repeated_pole(*, n: typing.SupportsInt | typing.SupportsIndex, pole: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        k for (s + pole)^n
        """
    def __init__(self, *, k: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        """
        Args:
            k: (k_1, ..., k_n), the coefficients of a Hurwitz polynomial (eq. 5).
            Q: a symmetric positive definite (n, n) matrix; P solves Lambda^T P + P Lambda = -Q.
        
        Raises:
            ConfigError: k not Hurwitz, Q not symmetric positive definite or of the wrong size.
        """
    def __repr__(self) -> str:
        ...
    def lyapunov_value(self, e: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> float:
        """
        V_e = e^T P e / 2
        """
    def poles(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        roots as (n, 2) real and imaginary parts
        """
    def residual(self) -> float:
        """
        ||Lambda^T P + P Lambda + Q|| / ||Q||
        """
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def Q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def companion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def k(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def order(self) -> int:
        ...
    @property
    def p_n(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        last column of P (eq. 9)
        """
class AdaptiveFuzzyController:
    """
    u = u_c(x | theta) + u_s(q) with theta adapted by eq. 9 (sect. 2).
    Its calls hold the GIL: threads sharing one controller take turns, and step()
    adapts the one theta they share. sim.simulate() only reads it (its own theta
    per run), so simulations of one controller in threads go in parallel.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def from_json(text: str, source: str = '') -> AdaptiveFuzzyController:
        """
        Parses a controller file's text; `source` names it in errors.
        """
    @staticmethod
    def load(path: str) -> AdaptiveFuzzyController:
        """
        Reads the controller file at `path`.
        """
    def __copy__(self) -> AdaptiveFuzzyController:
        ...
    def __deepcopy__(self, memo: dict) -> AdaptiveFuzzyController:
        ...
    def __eq__(self, arg0: AdaptiveFuzzyController) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, *, fuzzy: harmonav._core.fuzzy.TSSystem, error_dynamics: ErrorDynamics, inputs: collections.abc.Sequence[InputSource], adaptation: AdaptationParams = ..., supervisory: SupervisoryParams = ..., fuzzy_enabled: bool = True, name: str = '') -> None:
        """
        A stable adaptive fuzzy tracking controller, u = u_c + u_s (eq. 6).
        
        Args:
            fuzzy: the zero-order Takagi-Sugeno system u_c(x | theta) (eq. 7); its singletons are theta's start.
            error_dynamics: k of the Hurwitz polynomial (eq. 5) with Q and the Lyapunov P.
            inputs: what feeds each fuzzy input (InputSource: state, error or reference, and a derivative).
            adaptation: the adaptation law of eq. 9 (gain nu, per step or continuous, optional bound).
            supervisory: the supervisory control of eq. 8 (V-bar, f^U, b_L).
            fuzzy_enabled: False leaves the supervisory control alone (u_c = 0).
            name: free text, kept in controller files.
        
        Raises:
            ConfigError: inputs that do not match the fuzzy system or the plant order.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def evaluate(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], r: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> ControlSignal:
        """
        The control law with the current theta, without adapting: q, the plant state (n values);
        r, the reference r_m and its n derivatives (n + 1 values). Returns a ControlSignal.
        """
    def reset(self) -> None:
        """
        restore theta to the fuzzy system's singletons
        """
    def save(self, path: str) -> None:
        """
        Writes the controller file to `path`, atomically.
        """
    def set_theta(self, theta: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> None:
        """
        Sets the working singletons theta (one per rule).
        """
    def step(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], r: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex) -> ControlSignal:
        """
        u at one sampling instant from plant state q (n) and reference r (n + 1 values:
        r_m and its n derivatives), then theta adapted over dt (per-step law)
        """
    def to_json(self, *, indent: typing.SupportsInt | typing.SupportsIndex = 2) -> str:
        """
        The controller file's text (docs/controller-format.md); indent: spaces (-1: one line).
        """
    def with_adaptation(self, adaptation: AdaptationParams) -> AdaptiveFuzzyController:
        """
        A copy with another adaptation law (AdaptationParams).
        """
    def with_fuzzy_enabled(self, enabled: bool) -> AdaptiveFuzzyController:
        """
        A copy with the fuzzy control u_c enabled or not (False: u_c = 0).
        """
    def with_singletons(self, theta: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> AdaptiveFuzzyController:
        """
        A copy whose fuzzy system has the singletons theta (one per rule).
        """
    def with_supervisory(self, supervisory: SupervisoryParams) -> AdaptiveFuzzyController:
        """
        A copy with another supervisory control (SupervisoryParams).
        """
    @property
    def adaptation(self) -> AdaptationParams:
        ...
    @property
    def error_dynamics(self) -> ErrorDynamics:
        ...
    @property
    def fuzzy(self) -> harmonav._core.fuzzy.TSSystem:
        ...
    @property
    def fuzzy_enabled(self) -> bool:
        ...
    @property
    def inputs(self) -> list[InputSource]:
        ...
    @property
    def metadata_json(self) -> str:
        """
        free-form JSON object text stored with the controller; checked when set (ConfigError unless
        it is a JSON object), kept compact with sorted keys
        """
    @metadata_json.setter
    def metadata_json(self, arg1: str) -> None:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def order(self) -> int:
        ...
    @property
    def supervisory(self) -> SupervisoryParams:
        ...
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        the working (adapted) singletons; saved, pickled, copied and compared with the
        controller (the file's "theta", when it differs from the designed singletons)
        """
class ControllerPair:
    """
    The robot's x- and y-direction controllers (sect. 4.4)
    """
    x: AdaptiveFuzzyController
    y: AdaptiveFuzzyController
    @staticmethod
    def from_json(text: str, source: str = '') -> ControllerPair:
        """
        Parses a pair file's text; `source` names it in errors.
        """
    @staticmethod
    def load(path: str) -> ControllerPair:
        """
        Reads the pair file at `path`.
        """
    def __getstate__(self) -> str:
        ...
    def __init__(self, *, x: AdaptiveFuzzyController, y: AdaptiveFuzzyController, metadata_json: str = '{}') -> None:
        """
        Args:
            x: the x-direction controller.
            y: the y-direction controller.
            metadata_json: a JSON object's text kept with the pair (what it was designed for).
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def save(self, path: str) -> None:
        """
        Writes the pair file to `path`, atomically.
        """
    def to_json(self, *, indent: typing.SupportsInt | typing.SupportsIndex = 2) -> str:
        """
        The pair file's text; indent: spaces (-1: one line).
        """
    @property
    def metadata_json(self) -> str:
        ...
def ideal_control(*, f: typing.SupportsFloat | typing.SupportsIndex, b: typing.SupportsFloat | typing.SupportsIndex, r: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], e: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], k: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> float:
    """
    eq. (5): u* = (-f + r_m^(n) + k^T e) / b.
    
    Args:
        f: f(q), the plant's drift at the state.
        b: b(q), the plant's input gain.
        r: r_m and its n derivatives (n + 1 values).
        e: the error and its n - 1 derivatives (n values).
        k: (k_1, ..., k_n) of eq. 5.
    """
CONTROLLER_FORMAT_VERSION: int = 1
