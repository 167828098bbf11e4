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
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['damping', 'linear', 'cubic', 'amplitude', 'omega']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, damping: float = 0.1, linear: float = 0.0, cubic: float = 1.0, amplitude: float = 12.0, omega: float = 1.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            damping: the coefficient of q'.
            linear: the coefficient of q.
            cubic: the coefficient of q^3.
            amplitude: the forcing's amplitude.
            omega: the forcing's angular frequency [rad/s].
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def amplitude(self) -> float:
        """
        the forcing's amplitude.
        """
    @amplitude.setter
    def amplitude(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cubic(self) -> float:
        """
        the coefficient of q^3.
        """
    @cubic.setter
    def cubic(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> float:
        """
        the coefficient of q'.
        """
    @damping.setter
    def damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def linear(self) -> float:
        """
        the coefficient of q.
        """
    @linear.setter
    def linear(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega(self) -> float:
        """
        the forcing's angular frequency [rad/s].
        """
    @omega.setter
    def omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CartPole:
    """
    Inverted pendulum on a cart (Wang), q = (angle, angular rate)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['gravity', 'cart_mass', 'pole_mass', 'half_length']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, gravity: float = 9.8, cart_mass: float = 1.0, pole_mass: float = 0.1, half_length: float = 0.5) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            gravity: g [m/s^2].
            cart_mass: m_c [kg].
            pole_mass: m [kg].
            half_length: l, half the pole's length [m].
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def cart_mass(self) -> float:
        """
        m_c [kg].
        """
    @cart_mass.setter
    def cart_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gravity(self) -> float:
        """
        g [m/s^2].
        """
    @gravity.setter
    def gravity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def half_length(self) -> float:
        """
        l, half the pole's length [m].
        """
    @half_length.setter
    def half_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pole_mass(self) -> float:
        """
        m [kg].
        """
    @pole_mass.setter
    def pole_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Plant:
    """
    An n-th order SISO plant q^(n) = f(q, t) + b(q, t) u (eq. 4)
    """
    @staticmethod
    def cart_pole(params: CartPole = ...) -> Plant:
        """
        The inverted pendulum on a cart; params: its masses and length (CartPole).
        """
    @staticmethod
    def custom(*, order: typing.SupportsInt | typing.SupportsIndex, f: collections.abc.Callable, b: collections.abc.Callable, label: str = 'custom') -> Plant:
        """
        A plant of any order from Python callables.
        
        Args:
            order: n, the plant's order (q has n values).
            f: f(q, t), called with an ndarray q and a float t, returning a float.
            b: b(q, t), the input gain, likewise.
            label: the plant's name (in reprs and results).
        """
    @staticmethod
    def double_integrator() -> Plant:
        """
        q'' = u
        """
    @staticmethod
    def duffing(params: Duffing = ...) -> Plant:
        """
        The forced Duffing oscillator; params: its coefficients (Duffing).
        """
    @staticmethod
    def integrator() -> Plant:
        """
        q' = u: one robot axis (eq. 23)
        """
    @staticmethod
    def linear(*, a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], b: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> Plant:
        """
        q^(n) = a^T q + b u; a: the n coefficients (the order is its length), b: the input gain.
        """
    def __repr__(self) -> str:
        ...
    def b(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        b(q, t) of eq. 4 at the state q (n values) and the time t [s].
        """
    def f(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        f(q, t) of eq. 4 at the state q (n values) and the time t [s].
        """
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
        """
        r_m(t) = value (its derivatives 0).
        """
    @staticmethod
    def function(*, fn: collections.abc.Callable, label: str = 'function') -> Reference:
        """
        A reference from a Python callable.
        
        Args:
            fn: fn(t, max_derivative) returning a sequence of r_m(t) and its first max_derivative
                derivatives.
            label: the reference's name (in reprs).
        """
    @staticmethod
    def multisine(*, amplitudes: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], omegas: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], phases: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], offset: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Reference:
        """
        offset + sum_i amplitudes[i] sin(omegas[i] t + phases[i]).
        
        Args:
            amplitudes: one amplitude per sine.
            omegas: their angular frequencies [rad/s].
            phases: their phases [rad] (default all 0).
            offset: a constant added.
        """
    @staticmethod
    def polynomial(*, coefficients: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> Reference:
        """
        c_0 + c_1 t + c_2 t^2 + ...; coefficients: (c_0, c_1, ...).
        """
    @staticmethod
    def samples(*, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], interpolation: Interpolation = Interpolation.cubic) -> Reference:
        """
        A reference through samples.
        
        Args:
            t: the sample times [s], strictly increasing, at least 2.
            values: r_m at each time.
            interpolation: linear (r' piecewise constant) or cubic (a natural spline: r, r', r''
                continuous).
        """
    @staticmethod
    def samples_with_derivatives(*, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> Reference:
        """
        A reference through samples of r_m and its derivatives, each interpolated linearly.
        
        Args:
            t: the sample times [s], strictly increasing, at least 2.
            values: (len(t), k) columns r_m, r_m', r_m'', ...
        """
    @staticmethod
    def sine(*, amplitude: typing.SupportsFloat | typing.SupportsIndex, omega: typing.SupportsFloat | typing.SupportsIndex, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, offset: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Reference:
        """
        offset + amplitude sin(omega t + phase)
        """
    def __repr__(self) -> str:
        ...
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex, max_derivative: typing.SupportsInt | typing.SupportsIndex = 1) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        r_m(t) and its derivatives up to max_derivative, at the time t [s].
        """
    def evaluate_many(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], max_derivative: typing.SupportsInt | typing.SupportsIndex = 1) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        r_m and its derivatives up to max_derivative at every time of t: (len(t), max_derivative + 1).
        """
class ReferenceTable:
    """
    A reference evaluated once on a simulation's time grid
    """
    def __init__(self, *, reference: Reference, order: typing.SupportsInt | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, steps: typing.SupportsInt | typing.SupportsIndex, points_per_step: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Args:
            reference: the Reference sampled.
            order: n, the plant's order (r_m and n derivatives are kept).
            dt: the sampling time [s].
            steps: the sampling steps (steps * points_per_step + 1 rows).
            points_per_step: points per sampling step (1; 2 * substeps for continuous adaptation).
        """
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
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['t_final', 'dt', 'substeps', 'record', 'q0', 'divergence_bound']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, t_final: float = 100.0, dt: float = 1.0, substeps: int = 1, record: bool = False, q0: numpy.ndarray = ..., divergence_bound: float = 1000000000.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            t_final: PST, the simulated time [s].
            dt: the sampling time [s].
            substeps: RK4 steps per sampling step.
            record: keep the Traces of every sampling instant.
            q0: the plant's initial state, n values (None or empty: all 0).
            divergence_bound: |q_i| above this stops the run as diverged.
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
    def divergence_bound(self) -> float:
        """
        |q_i| above this stops the run as diverged.
        """
    @divergence_bound.setter
    def divergence_bound(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        the sampling time [s].
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        the plant's initial state, n values (None or empty: all 0).
        """
    @q0.setter
    def q0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None) -> None:
        ...
    @property
    def record(self) -> bool:
        """
        keep the Traces of every sampling instant.
        """
    @record.setter
    def record(self, arg0: bool) -> None:
        ...
    @property
    def steps(self) -> int:
        """
        the sampling steps of t_final.
        """
    @property
    def substeps(self) -> int:
        """
        RK4 steps per sampling step.
        """
    @substeps.setter
    def substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_final(self) -> float:
        """
        PST, the simulated time [s].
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
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['x', 'y', 'phi']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, x: float = 0.0, y: float = 0.0, phi: float = 0.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            x: [m].
            y: [m].
            phi: the heading [rad], counterclockwise from the x axis.
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def phi(self) -> float:
        """
        the heading [rad], counterclockwise from the x axis.
        """
    @phi.setter
    def phi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        [m].
        """
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        [m].
        """
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
def make_reference_table(controller: harmonav._core.control.AdaptiveFuzzyController, reference: Reference, options: SimulationOptions = ...) -> ReferenceTable:
    """
    The reference sampled once for simulate(): the controller's order, the options' dt, steps and RK4
    stages; reuse it over many simulations of the same set-up.
    
    Args:
        controller: gives the order n.
        reference: the Reference.
        options: the SimulationOptions of the simulations.
    """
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
    The plant under the ideal control u* of eq. 5 (the best the controllers can approach).
    
    Args:
        plant: the Plant.
        k: (k_1, ..., k_n) of eq. 5.
        reference: the Reference tracked.
        options: the SimulationOptions.
    
    Releases the GIL: simulations in threads run in parallel (the plant and reference are only read).
    Ctrl-C stops it (KeyboardInterrupt).
    """
def unicycle_step(pose: Pose, v: typing.SupportsFloat | typing.SupportsIndex, omega: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 1) -> Pose:
    """
    eq. (1) integrated by RK4 with v and omega held.
    
    Args:
        pose: the Pose at the start.
        v: the forward speed [m/s].
        omega: the turn rate [rad/s].
        dt: the time [s].
        substeps: RK4 steps over dt.
    """
