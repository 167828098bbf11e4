"""
Harmony search (HS, IHS, DyHS), GA and PSO behind a batch Problem
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Bounds', 'DyHS', 'DyHSParams', 'FunctionProblem', 'GA', 'GAParams', 'HS', 'HSParams', 'IHS', 'IHSParams', 'IterationRecord', 'MergeRule', 'Optimizer', 'PSO', 'PSOParams', 'Problem', 'Result', 'TestFunction', 'TestProblem', 'default_bounds']
class Bounds:
    """
    The box lower <= x <= upper
    """
    @staticmethod
    def uniform(*, dimension: typing.SupportsInt | typing.SupportsIndex, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex) -> Bounds:
        """
        The same bounds for every variable.
        
        Args:
            dimension: the number of variables d.
            lower: every variable's lower bound.
            upper: every variable's upper bound.
        """
    def __init__(self, *, lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        """
        The box lower <= x <= upper.
        
        Args:
            lower: the lower bound of each variable (d,).
            upper: the upper bound of each variable (d,), each >= its lower bound.
        
        Raises:
            ConfigError: empty bounds, of different lengths, non-finite, or a lower above its upper.
        """
    def __repr__(self) -> str:
        ...
    def contains(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> bool:
        """
        Whether the point x (d,) lies in the box.
        """
    @property
    def dimension(self) -> int:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class Problem:
    """
    A minimisation problem over a box: bounds and a batch cost. cost() releases the GIL; the
    bound problems are safe to share between threads (a FunctionProblem calls its Python
    function with the GIL, one call at a time).
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def cost(self, X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        costs of the rows of X (m, d), or the cost of one candidate (d,)
        """
    @property
    def bounds(self) -> Bounds:
        ...
    @property
    def dimension(self) -> int:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def thread_safe(self) -> bool:
        ...
class FunctionProblem(Problem):
    """
    A problem whose cost is a Python function: f(X) of an (m, d) array returning m costs (batch=True) or f(x) of one (d,) array returning a float
    """
    def __init__(self, *, bounds: Bounds, cost: collections.abc.Callable, batch: bool = False, name: str = 'function') -> None:
        """
        A problem over `bounds` with a Python cost.
        
        Args:
            bounds: the box (Bounds).
            cost: f(X) of an (m, d) array returning m costs (batch=True), or f(x) of one (d,) array
                returning a float (batch=False); called with the GIL, one candidate or batch at a time.
            batch: whether cost takes a batch of candidates.
            name: the problem's name (in results and reprs).
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
class TestFunction:
    """
    Standard test functions (global minimum 0)
    
    Members:
    
      sphere
    
      rosenbrock
    
      rastrigin
    
      griewank
    
      ackley
    """
    __members__: typing.ClassVar[dict[str, TestFunction]]
    ackley: typing.ClassVar[TestFunction]
    griewank: typing.ClassVar[TestFunction]
    rastrigin: typing.ClassVar[TestFunction]
    rosenbrock: typing.ClassVar[TestFunction]
    sphere: typing.ClassVar[TestFunction]
    @typing.overload
    def __eq__(self, other: TestFunction) -> bool:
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
    def __ne__(self, other: TestFunction) -> bool:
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
class TestProblem(Problem):
    """
    A standard test function at any dimension
    """
    def __init__(self, *, function: TestFunction, dimension: typing.SupportsInt | typing.SupportsIndex, bounds: Bounds | None = None) -> None:
        """
        A test function as a problem.
        
        Args:
            function: the TestFunction.
            dimension: the number of variables d (>= 1).
            bounds: the search box (default: default_bounds(function, dimension)).
        """
    def __repr__(self) -> str:
        ...
    @property
    def function(self) -> TestFunction:
        ...
class IterationRecord:
    """
    One iteration of a run (0: the initialisation)
    """
    def __repr__(self) -> str:
        ...
    @property
    def bandwidth(self) -> float:
        ...
    @property
    def best(self) -> float:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def hmcr(self) -> float:
        ...
    @property
    def inertia(self) -> float:
        ...
    @property
    def iteration(self) -> int:
        ...
    @property
    def mean(self) -> float:
        ...
    @property
    def par(self) -> float:
        ...
    @property
    def seconds(self) -> float:
        ...
    @property
    def worst(self) -> float:
        ...
class Result:
    """
    The outcome of a run
    """
    def __repr__(self) -> str:
        ...
    @property
    def best_cost(self) -> float:
        ...
    @property
    def best_x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def candidates(self) -> int:
        ...
    @property
    def costs(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def history(self) -> dict:
        """
        the history as numpy arrays: iteration, evaluations, seconds, best, mean, worst, hmcr, par, bandwidth, inertia
        """
    @property
    def iterations(self) -> int:
        ...
    @property
    def optimizer(self) -> str:
        ...
    @property
    def population(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        final memory / population (m, d), best first
        """
    @property
    def records(self) -> list[IterationRecord]:
        """
        the history as IterationRecord objects
        """
    @property
    def seconds(self) -> float:
        ...
    @property
    def stop_reason(self) -> str:
        ...
class Optimizer:
    """
    A minimiser of a Problem. An optimiser holds only its settings: minimize() releases the
    GIL and runs from several threads go in parallel, each as it would alone. Ctrl-C stops a
    run within an iteration (KeyboardInterrupt); the optimiser and the problem stay usable.
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def minimize(self, problem: Problem, *, seed: typing.SupportsInt | typing.SupportsIndex = 0, threads: typing.SupportsInt | typing.SupportsIndex = 1, record_history: bool = True, callback: collections.abc.Callable | None = None) -> Result:
        """
        Minimises the problem. Same seed, same result, whatever the thread count.
        
        Args:
            problem: the bounds and the batch cost (a Problem, FunctionProblem or a design problem).
            seed: the random seed.
            threads: threads evaluating each iteration's candidates (0: one per core).
            record_history: keep the best cost of every iteration in the result's history.
            callback: called with an IterationRecord after every iteration; returning False stops the run.
        
        Returns:
            Result: the best vector, its cost, the evaluations used, why the run stopped, the history.
        """
    @property
    def batch_size(self) -> int:
        """
        candidates evaluated per iteration
        """
    @property
    def initial_size(self) -> int:
        """
        candidates evaluated to initialise
        """
    @property
    def name(self) -> str:
        ...
class MergeRule:
    """
    How DyHS merges an iteration's new harmonies into the memory
    
    Members:
    
      best_of_union : the best HMS of old and new harmonies
    
      pairwise : new harmony i replaces memory harmony i when better
    """
    __members__: typing.ClassVar[dict[str, MergeRule]]
    best_of_union: typing.ClassVar[MergeRule]
    pairwise: typing.ClassVar[MergeRule]
    @typing.overload
    def __eq__(self, other: MergeRule) -> bool:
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
    def __ne__(self, other: MergeRule) -> bool:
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
class HSParams:
    """
    Harmony search settings (eq. 11-14)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['memory_size', 'hmcr', 'par', 'bandwidth', 'iterations', 'target_cost', 'max_seconds', 'max_evaluations']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, memory_size: int = 10, hmcr: float = 0.9, par: float = 0.3, bandwidth: float = 0.01, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            memory_size: HMS, the harmonies in the memory (>= 1).
            hmcr: HMCR, the probability of taking a variable from the memory, in [0, 1].
            par: PAR, the probability of pitch-adjusting a value taken from the memory, in [0, 1].
            bandwidth: bw, the pitch adjustment's largest step, as a fraction of each
                variable's range (upper - lower).
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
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
    def bandwidth(self) -> float:
        """
        bw, the pitch adjustment's largest step, as a fraction of each
        variable's range (upper - lower).
        """
    @bandwidth.setter
    def bandwidth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr(self) -> float:
        """
        HMCR, the probability of taking a variable from the memory, in [0, 1].
        """
    @hmcr.setter
    def hmcr(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max, the iterations to run; also the horizon of every schedule
        (HMCR, PAR, bw, inertia rise or fall over it).
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        stop once this many cost evaluations are spent (0: no limit).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        stop after this much wall-clock time [s] (default: inf, no limit).
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_size(self) -> int:
        """
        HMS, the harmonies in the memory (>= 1).
        """
    @memory_size.setter
    def memory_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def par(self) -> float:
        """
        PAR, the probability of pitch-adjusting a value taken from the memory, in [0, 1].
        """
    @par.setter
    def par(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this (default: -inf, never).
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HS(Optimizer):
    """
    Harmony search as Geem proposed it (eq. 11-14)
    """
    def __init__(self, *, memory_size: int = 10, hmcr: float = 0.9, par: float = 0.3, bandwidth: float = 0.01, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Harmony search with the given settings (eq. 11-14).
        
        Args:
            memory_size: HMS, the harmonies in the memory (>= 1).
            hmcr: HMCR, the probability of taking a variable from the memory, in [0, 1].
            par: PAR, the probability of pitch-adjusting a value taken from the memory, in [0, 1].
            bandwidth: bw, the pitch adjustment's largest step, as a fraction of each
                variable's range (upper - lower).
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
        
        Raises:
            ConfigError: a setting out of its range, naming the field and the value.
        """
    def __repr__(self) -> str:
        ...
    @property
    def params(self) -> HSParams:
        """
        the settings (a copy)
        """
class IHSParams:
    """
    Improved harmony search settings (eq. 15-16)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['memory_size', 'hmcr', 'par_min', 'par_max', 'bandwidth_min', 'bandwidth_max', 'iterations', 'target_cost', 'max_seconds', 'max_evaluations']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, memory_size: int = 10, hmcr: float = 0.9, par_min: float = 0.35, par_max: float = 0.99, bandwidth_min: float = 1e-05, bandwidth_max: float = 1.0, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            memory_size: HMS, the harmonies in the memory (>= 1).
            hmcr: HMCR, the probability of taking a variable from the memory, in [0, 1].
            par_min: PAR at the first iteration; it rises linearly to par_max (eq. 15).
            par_max: PAR at the last iteration.
            bandwidth_min: bw at the last iteration, as a fraction of each variable's range;
                bw falls exponentially from bandwidth_max to it (eq. 16).
            bandwidth_max: bw at the first iteration, as a fraction of each variable's range.
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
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
    def bandwidth_max(self) -> float:
        """
        bw at the first iteration, as a fraction of each variable's range.
        """
    @bandwidth_max.setter
    def bandwidth_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bandwidth_min(self) -> float:
        """
        bw at the last iteration, as a fraction of each variable's range;
        bw falls exponentially from bandwidth_max to it (eq. 16).
        """
    @bandwidth_min.setter
    def bandwidth_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr(self) -> float:
        """
        HMCR, the probability of taking a variable from the memory, in [0, 1].
        """
    @hmcr.setter
    def hmcr(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max, the iterations to run; also the horizon of every schedule
        (HMCR, PAR, bw, inertia rise or fall over it).
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        stop once this many cost evaluations are spent (0: no limit).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        stop after this much wall-clock time [s] (default: inf, no limit).
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_size(self) -> int:
        """
        HMS, the harmonies in the memory (>= 1).
        """
    @memory_size.setter
    def memory_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def par_max(self) -> float:
        """
        PAR at the last iteration.
        """
    @par_max.setter
    def par_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def par_min(self) -> float:
        """
        PAR at the first iteration; it rises linearly to par_max (eq. 15).
        """
    @par_min.setter
    def par_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this (default: -inf, never).
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class IHS(Optimizer):
    """
    Improved harmony search (Mahdavi et al. 2007, eq. 15-16)
    """
    def __init__(self, *, memory_size: int = 10, hmcr: float = 0.9, par_min: float = 0.35, par_max: float = 0.99, bandwidth_min: float = 1e-05, bandwidth_max: float = 1.0, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Improved harmony search with the given settings (eq. 15-16).
        
        Args:
            memory_size: HMS, the harmonies in the memory (>= 1).
            hmcr: HMCR, the probability of taking a variable from the memory, in [0, 1].
            par_min: PAR at the first iteration; it rises linearly to par_max (eq. 15).
            par_max: PAR at the last iteration.
            bandwidth_min: bw at the last iteration, as a fraction of each variable's range;
                bw falls exponentially from bandwidth_max to it (eq. 16).
            bandwidth_max: bw at the first iteration, as a fraction of each variable's range.
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
        
        Raises:
            ConfigError: a setting out of its range, naming the field and the value.
        """
    def __repr__(self) -> str:
        ...
    def bandwidth_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        bw at iteration g (eq. 16), a fraction of each variable's range; g: the iteration, 0 to iterations.
        """
    def par_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        PAR at iteration g (eq. 15); g: the iteration, 0 to iterations.
        """
    @property
    def params(self) -> IHSParams:
        """
        the settings (a copy)
        """
class DyHSParams:
    """
    DyHS settings (sect. 3.2, eq. 17)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['memory_size', 'hmcr_min', 'hmcr_max', 'par_min', 'par_max', 'bandwidth', 'merge', 'iterations', 'target_cost', 'max_seconds', 'max_evaluations']
    @staticmethod
    def paper() -> DyHSParams:
        """
        the paper's design protocol: HMS 10, 200 improvisations, HMCR 0.7 -> 0.99, PAR 0.1 -> 0.9, bw 0.01
        """
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, memory_size: int = 10, hmcr_min: float = 0.95, hmcr_max: float = 0.999, par_min: float = 0.1, par_max: float = 0.9, bandwidth: float = 0.0001, merge: MergeRule = ..., iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            memory_size: HMS, the harmonies in the memory.
            hmcr_min: HMCR at the first iteration; it rises linearly to hmcr_max (eq. 17).
            hmcr_max: HMCR at the last iteration.
            par_min: PAR at the first iteration; it rises linearly to par_max (eq. 17).
            par_max: PAR at the last iteration.
            bandwidth: bw, the pitch adjustment's step, relative to each variable's range.
            merge: how an iteration's new harmonies enter the memory (MergeRule).
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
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
    def bandwidth(self) -> float:
        """
        bw, the pitch adjustment's step, relative to each variable's range.
        """
    @bandwidth.setter
    def bandwidth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr_max(self) -> float:
        """
        HMCR at the last iteration.
        """
    @hmcr_max.setter
    def hmcr_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr_min(self) -> float:
        """
        HMCR at the first iteration; it rises linearly to hmcr_max (eq. 17).
        """
    @hmcr_min.setter
    def hmcr_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max, the iterations to run; also the horizon of every schedule
        (HMCR, PAR, bw, inertia rise or fall over it).
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        stop once this many cost evaluations are spent (0: no limit).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        stop after this much wall-clock time [s] (default: inf, no limit).
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_size(self) -> int:
        """
        HMS, the harmonies in the memory.
        """
    @memory_size.setter
    def memory_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def merge(self) -> MergeRule:
        """
        how an iteration's new harmonies enter the memory (MergeRule).
        """
    @merge.setter
    def merge(self, arg0: MergeRule) -> None:
        ...
    @property
    def par_max(self) -> float:
        """
        PAR at the last iteration.
        """
    @par_max.setter
    def par_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def par_min(self) -> float:
        """
        PAR at the first iteration; it rises linearly to par_max (eq. 17).
        """
    @par_min.setter
    def par_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this (default: -inf, never).
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DyHS(Optimizer):
    """
    DyHS, the paper's harmony search (sect. 3.2, eq. 17): HMCR and PAR rise linearly, bw fixed,
    the whole memory improvised every iteration
    """
    def __init__(self, *, memory_size: int = 10, hmcr_min: float = 0.95, hmcr_max: float = 0.999, par_min: float = 0.1, par_max: float = 0.9, bandwidth: float = 0.0001, merge: MergeRule = ..., iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        DyHS with the given settings (DyHSParams.paper(): the paper's).
        
        Args:
            memory_size: HMS, the harmonies in the memory.
            hmcr_min: HMCR at the first iteration; it rises linearly to hmcr_max (eq. 17).
            hmcr_max: HMCR at the last iteration.
            par_min: PAR at the first iteration; it rises linearly to par_max (eq. 17).
            par_max: PAR at the last iteration.
            bandwidth: bw, the pitch adjustment's step, relative to each variable's range.
            merge: how an iteration's new harmonies enter the memory (MergeRule).
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
        
        Raises:
            ConfigError: a setting out of its range, naming the field and the value.
        """
    def __repr__(self) -> str:
        ...
    def hmcr_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        HMCR at iteration g (eq. 17); g: the iteration, 0 to iterations.
        """
    def par_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        PAR at iteration g (eq. 17); g: the iteration, 0 to iterations.
        """
    @property
    def params(self) -> DyHSParams:
        """
        the settings (a copy)
        """
class GAParams:
    """
    Real-coded GA settings
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['population_size', 'tournament_size', 'crossover_rate', 'crossover_eta', 'mutation_rate', 'mutation_eta', 'elite_count', 'iterations', 'target_cost', 'max_seconds', 'max_evaluations']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, population_size: int = 10, tournament_size: int = 2, crossover_rate: float = 0.9, crossover_eta: float = 15.0, mutation_rate: float = -1.0, mutation_eta: float = 20.0, elite_count: int = 1, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            population_size: individuals per generation (>= 2).
            tournament_size: individuals drawn for each tournament (1 to population_size).
            crossover_rate: probability that a pair of parents is crossed (SBX), in [0, 1].
            crossover_eta: SBX distribution index eta_c (larger: children nearer their parents).
            mutation_rate: per-variable probability of polynomial mutation, in [0, 1];
                < 0 (the default): 1 / dimension.
            mutation_eta: polynomial mutation distribution index eta_m (larger: smaller steps).
            elite_count: the best individuals carried over unchanged each generation
                (0 to population_size - 1).
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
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
    def crossover_eta(self) -> float:
        """
        SBX distribution index eta_c (larger: children nearer their parents).
        """
    @crossover_eta.setter
    def crossover_eta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def crossover_rate(self) -> float:
        """
        probability that a pair of parents is crossed (SBX), in [0, 1].
        """
    @crossover_rate.setter
    def crossover_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def elite_count(self) -> int:
        """
        the best individuals carried over unchanged each generation
        (0 to population_size - 1).
        """
    @elite_count.setter
    def elite_count(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max, the iterations to run; also the horizon of every schedule
        (HMCR, PAR, bw, inertia rise or fall over it).
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        stop once this many cost evaluations are spent (0: no limit).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        stop after this much wall-clock time [s] (default: inf, no limit).
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mutation_eta(self) -> float:
        """
        polynomial mutation distribution index eta_m (larger: smaller steps).
        """
    @mutation_eta.setter
    def mutation_eta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mutation_rate(self) -> float:
        """
        per-variable probability of polynomial mutation, in [0, 1];
        < 0 (the default): 1 / dimension.
        """
    @mutation_rate.setter
    def mutation_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def population_size(self) -> int:
        """
        individuals per generation (>= 2).
        """
    @population_size.setter
    def population_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this (default: -inf, never).
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tournament_size(self) -> int:
        """
        individuals drawn for each tournament (1 to population_size).
        """
    @tournament_size.setter
    def tournament_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GA(Optimizer):
    """
    Real-coded genetic algorithm: tournament selection, SBX crossover, polynomial mutation, elitism
    """
    def __init__(self, *, population_size: int = 10, tournament_size: int = 2, crossover_rate: float = 0.9, crossover_eta: float = 15.0, mutation_rate: float = -1.0, mutation_eta: float = 20.0, elite_count: int = 1, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        A real-coded genetic algorithm with the given settings.
        
        Args:
            population_size: individuals per generation (>= 2).
            tournament_size: individuals drawn for each tournament (1 to population_size).
            crossover_rate: probability that a pair of parents is crossed (SBX), in [0, 1].
            crossover_eta: SBX distribution index eta_c (larger: children nearer their parents).
            mutation_rate: per-variable probability of polynomial mutation, in [0, 1];
                < 0 (the default): 1 / dimension.
            mutation_eta: polynomial mutation distribution index eta_m (larger: smaller steps).
            elite_count: the best individuals carried over unchanged each generation
                (0 to population_size - 1).
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
        
        Raises:
            ConfigError: a setting out of its range, naming the field and the value.
        """
    def __repr__(self) -> str:
        ...
    @property
    def params(self) -> GAParams:
        """
        the settings (a copy)
        """
class PSOParams:
    """
    PSO settings
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['swarm_size', 'inertia_max', 'inertia_min', 'cognitive', 'social', 'velocity_clamp', 'iterations', 'target_cost', 'max_seconds', 'max_evaluations']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, swarm_size: int = 10, inertia_max: float = 0.9, inertia_min: float = 0.4, cognitive: float = 2.0, social: float = 2.0, velocity_clamp: float = 0.2, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            swarm_size: particles (>= 1).
            inertia_max: inertia weight w at the first iteration; it falls linearly to inertia_min.
            inertia_min: inertia weight at the last iteration.
            cognitive: c1, the pull toward each particle's own best.
            social: c2, the pull toward the swarm's best.
            velocity_clamp: v_max, the largest velocity, as a fraction of each variable's range.
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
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
    def cognitive(self) -> float:
        """
        c1, the pull toward each particle's own best.
        """
    @cognitive.setter
    def cognitive(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia_max(self) -> float:
        """
        inertia weight w at the first iteration; it falls linearly to inertia_min.
        """
    @inertia_max.setter
    def inertia_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia_min(self) -> float:
        """
        inertia weight at the last iteration.
        """
    @inertia_min.setter
    def inertia_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max, the iterations to run; also the horizon of every schedule
        (HMCR, PAR, bw, inertia rise or fall over it).
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        stop once this many cost evaluations are spent (0: no limit).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        stop after this much wall-clock time [s] (default: inf, no limit).
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def social(self) -> float:
        """
        c2, the pull toward the swarm's best.
        """
    @social.setter
    def social(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def swarm_size(self) -> int:
        """
        particles (>= 1).
        """
    @swarm_size.setter
    def swarm_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this (default: -inf, never).
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_clamp(self) -> float:
        """
        v_max, the largest velocity, as a fraction of each variable's range.
        """
    @velocity_clamp.setter
    def velocity_clamp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PSO(Optimizer):
    """
    Particle swarm optimisation: linearly falling inertia weight, cognitive and social terms, velocity clamping
    """
    def __init__(self, *, swarm_size: int = 10, inertia_max: float = 0.9, inertia_min: float = 0.4, cognitive: float = 2.0, social: float = 2.0, velocity_clamp: float = 0.2, iterations: int = 200, target_cost: float = ..., max_seconds: float = ..., max_evaluations: int = 0) -> None:
        """
        Particle swarm optimisation with the given settings.
        
        Args:
            swarm_size: particles (>= 1).
            inertia_max: inertia weight w at the first iteration; it falls linearly to inertia_min.
            inertia_min: inertia weight at the last iteration.
            cognitive: c1, the pull toward each particle's own best.
            social: c2, the pull toward the swarm's best.
            velocity_clamp: v_max, the largest velocity, as a fraction of each variable's range.
            iterations: iter_max, the iterations to run; also the horizon of every schedule
                (HMCR, PAR, bw, inertia rise or fall over it).
            target_cost: stop once the best cost is <= this (default: -inf, never).
            max_seconds: stop after this much wall-clock time [s] (default: inf, no limit).
            max_evaluations: stop once this many cost evaluations are spent (0: no limit).
        
        Raises:
            ConfigError: a setting out of its range, naming the field and the value.
        """
    def __repr__(self) -> str:
        ...
    def inertia_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        The inertia weight at iteration g (linear from inertia_max to inertia_min); g: the iteration, 0 to iterations.
        """
    @property
    def params(self) -> PSOParams:
        """
        the settings (a copy)
        """
def default_bounds(function: TestFunction, dimension: typing.SupportsInt | typing.SupportsIndex) -> Bounds:
    """
    The usual search box of a test function (e.g. [-5.12, 5.12] for rastrigin).
    
    Args:
        function: the TestFunction.
        dimension: the number of variables d.
    """
