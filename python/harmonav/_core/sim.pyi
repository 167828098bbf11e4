"""
Plants, references, RK4 and the candidate controller simulation (Algorithm 1)
"""
from __future__ import annotations
import collections.abc
import harmonav._core.control
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CartPole', 'Duffing', 'Interpolation', 'Plant', 'Pose', 'Reference', 'ReferenceTable', 'SimulationOptions', 'SimulationResult', 'Traces', 'make_reference_table', 'simulate', 'simulate_ideal', 'unicycle_step']
class Duffing:
    """
    q'' = -damping q' - linear q - cubic q^3 + amplitude cos(omega t) + u
    """
    def __init__(self, *, damping: typing.SupportsFloat | typing.SupportsIndex = 0.1, linear: typing.SupportsFloat | typing.SupportsIndex = 0.0, cubic: typing.SupportsFloat | typing.SupportsIndex = 1.0, amplitude: typing.SupportsFloat | typing.SupportsIndex = 12.0, omega: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def amplitude(self) -> float:
        ...
    @amplitude.setter
    def amplitude(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cubic(self) -> float:
        ...
    @cubic.setter
    def cubic(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> float:
        ...
    @damping.setter
    def damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def linear(self) -> float:
        ...
    @linear.setter
    def linear(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega(self) -> float:
        ...
    @omega.setter
    def omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CartPole:
    """
    Inverted pendulum on a cart (Wang), q = (angle, angular rate)
    """
    def __init__(self, *, gravity: typing.SupportsFloat | typing.SupportsIndex = 9.8, cart_mass: typing.SupportsFloat | typing.SupportsIndex = 1.0, pole_mass: typing.SupportsFloat | typing.SupportsIndex = 0.1, half_length: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def cart_mass(self) -> float:
        ...
    @cart_mass.setter
    def cart_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gravity(self) -> float:
        ...
    @gravity.setter
    def gravity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def half_length(self) -> float:
        ...
    @half_length.setter
    def half_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pole_mass(self) -> float:
        ...
    @pole_mass.setter
    def pole_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Plant:
    """
    An n-th order SISO plant q^(n) = f(q, t) + b(q, t) u (eq. 4)
    """
    @staticmethod
    def cart_pole(params: CartPole = ...) -> Plant:
        ...
    @staticmethod
    def custom(*, order: typing.SupportsInt | typing.SupportsIndex, f: collections.abc.Callable, b: collections.abc.Callable, label: str = 'custom') -> Plant:
        """
        f(q, t) and b(q, t) from Python callables taking (ndarray q, float t)
        """
    @staticmethod
    def double_integrator() -> Plant:
        """
        q'' = u
        """
    @staticmethod
    def duffing(params: Duffing = ...) -> Plant:
        ...
    @staticmethod
    def integrator() -> Plant:
        """
        q' = u: one robot axis (eq. 23)
        """
    @staticmethod
    def linear(*, a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], b: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> Plant:
        """
        q^(n) = a^T q + b u
        """
    def __repr__(self) -> str:
        ...
    def b(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        ...
    def f(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def order(self) -> int:
        ...
class Interpolation:
    """
    Members:
    
      linear
    
      cubic
    """
    __members__: typing.ClassVar[dict[str, Interpolation]]
    cubic: typing.ClassVar[Interpolation]
    linear: typing.ClassVar[Interpolation]
    @typing.overload
    def __eq__(self, other: Interpolation) -> bool:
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
    def __ne__(self, other: Interpolation) -> bool:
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
class Reference:
    """
    A reference r_m(t) with its derivatives
    """
    @staticmethod
    def constant(*, value: typing.SupportsFloat | typing.SupportsIndex) -> Reference:
        ...
    @staticmethod
    def function(*, fn: collections.abc.Callable, label: str = 'function') -> Reference:
        """
        fn(t, max_derivative) -> sequence of r_m and its derivatives
        """
    @staticmethod
    def multisine(*, amplitudes: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], omegas: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], phases: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], offset: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Reference:
        ...
    @staticmethod
    def polynomial(*, coefficients: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> Reference:
        ...
    @staticmethod
    def samples(*, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], interpolation: Interpolation = Interpolation.cubic) -> Reference:
        ...
    @staticmethod
    def samples_with_derivatives(*, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> Reference:
        ...
    @staticmethod
    def sine(*, amplitude: typing.SupportsFloat | typing.SupportsIndex, omega: typing.SupportsFloat | typing.SupportsIndex, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, offset: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Reference:
        """
        offset + amplitude sin(omega t + phase)
        """
    def __repr__(self) -> str:
        ...
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex, max_derivative: typing.SupportsInt | typing.SupportsIndex = 1) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def evaluate_many(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], max_derivative: typing.SupportsInt | typing.SupportsIndex = 1) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
class ReferenceTable:
    """
    A reference evaluated once on a simulation's time grid
    """
    def __init__(self, *, reference: Reference, order: typing.SupportsInt | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, steps: typing.SupportsInt | typing.SupportsIndex, points_per_step: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def matrix(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def dt(self) -> float:
        ...
    @property
    def order(self) -> int:
        ...
    @property
    def points_per_step(self) -> int:
        ...
    @property
    def steps(self) -> int:
        ...
class SimulationOptions:
    """
    Settings of one candidate controller simulation
    """
    record: bool
    def __init__(self, *, t_final: typing.SupportsFloat | typing.SupportsIndex = 100.0, dt: typing.SupportsFloat | typing.SupportsIndex = 1.0, substeps: typing.SupportsInt | typing.SupportsIndex = 1, record: bool = False, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 1000000000.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def divergence_bound(self) -> float:
        ...
    @divergence_bound.setter
    def divergence_bound(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        sampling time [s]
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @q0.setter
    def q0(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def steps(self) -> int:
        ...
    @property
    def substeps(self) -> int:
        """
        RK4 steps per sampling step
        """
    @substeps.setter
    def substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_final(self) -> float:
        """
        plant simulation time PST [s]
        """
    @t_final.setter
    def t_final(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Traces:
    """
    Signals at the sampling instants (numpy views, no copies)
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    @property
    def e(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        plant state, (N+1, n)
        """
    @property
    def r(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        r_m and its derivatives, (N+1, n+1)
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N+1, rules)
        """
    @property
    def u(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def u_c(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def u_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def v_e(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class SimulationResult:
    def __repr__(self) -> str:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def diverged_step(self) -> int:
        ...
    @property
    def iae(self) -> float:
        """
        eq. (11); inf when diverged
        """
    @property
    def steps(self) -> int:
        ...
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        singletons at the end
        """
    @property
    def traces(self) -> Traces | None:
        """
        the signals at every sampling instant when the simulation ran with record=True, else None
        """
class Pose:
    """
    Robot pose: midpoint of the drive wheels and heading (eq. 1)
    """
    def __init__(self, *, x: typing.SupportsFloat | typing.SupportsIndex = 0.0, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, phi: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def phi(self) -> float:
        ...
    @phi.setter
    def phi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        ...
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        ...
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
def make_reference_table(controller: harmonav._core.control.AdaptiveFuzzyController, reference: Reference, options: SimulationOptions = ...) -> ReferenceTable:
    ...
@typing.overload
def simulate(controller: harmonav._core.control.AdaptiveFuzzyController, plant: Plant, reference: Reference, options: SimulationOptions = ...) -> SimulationResult:
    """
    Algorithm 1: simulates the controller on the plant tracking the reference; returns the IAE (eq. 11).
    
    Args:
        controller: the adaptive fuzzy controller; it is copied, so its own theta is not adapted.
        plant: the plant of eq. 1 (Plant.integrator(), Plant.linear(...), ...), integrated by RK4.
        reference: r_m(t) and its derivatives (Reference.sine(...), Reference.table(...), ...), or a
            ReferenceTable sampled beforehand by make_reference_table.
        options: PST (t_final), the sampling time dt, RK4 substeps, q0, and record=True to keep Traces.
    
    Returns:
        SimulationResult: the IAE, whether the run diverged, the final theta and, with record=True,
        the traces.
    
    Raises:
        ConfigError: a bad option, or a table or traces over their memory limits (docs/robustness.md).
    
    Releases the GIL: simulations in threads run in parallel (the controller, plant and reference are
    only read). Ctrl-C stops it (KeyboardInterrupt).
    """
@typing.overload
def simulate(controller: harmonav._core.control.AdaptiveFuzzyController, plant: Plant, reference: ReferenceTable, options: SimulationOptions = ...) -> SimulationResult:
    ...
def simulate_ideal(plant: Plant, k: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], reference: Reference, options: SimulationOptions = ...) -> SimulationResult:
    """
    the plant under the ideal control u* of eq. 5
    """
def unicycle_step(pose: Pose, v: typing.SupportsFloat | typing.SupportsIndex, omega: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 1) -> Pose:
    """
    eq. (1) integrated by RK4 with v and omega held
    """
