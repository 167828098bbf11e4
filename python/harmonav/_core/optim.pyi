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
        ...
    def __init__(self, *, lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def contains(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> bool:
        ...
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
        ...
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
        ...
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
    def __repr__(self) -> str:
        ...
    def validate(self) -> None:
        ...
    @property
    def bandwidth(self) -> float:
        """
        bw as a fraction of each variable's range
        """
    @bandwidth.setter
    def bandwidth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr(self) -> float:
        ...
    @hmcr.setter
    def hmcr(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max; also the horizon of every schedule
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        evaluation budget (0: none)
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        wall-time budget [s]
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_size(self) -> int:
        """
        HMS
        """
    @memory_size.setter
    def memory_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def par(self) -> float:
        ...
    @par.setter
    def par(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HS(Optimizer):
    """
    Harmony search as Geem proposed it (eq. 11-14)
    """
    def __init__(self, *, memory_size: typing.SupportsInt | typing.SupportsIndex = 10, hmcr: typing.SupportsFloat | typing.SupportsIndex = 0.9, par: typing.SupportsFloat | typing.SupportsIndex = 0.3, bandwidth: typing.SupportsFloat | typing.SupportsIndex = 0.01, iterations: typing.SupportsInt | typing.SupportsIndex = 200, target_cost: typing.SupportsFloat | typing.SupportsIndex = ..., max_seconds: typing.SupportsFloat | typing.SupportsIndex = ..., max_evaluations: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def params(self) -> HSParams:
        ...
class IHSParams:
    """
    Improved harmony search settings (eq. 15-16)
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def validate(self) -> None:
        ...
    @property
    def bandwidth_max(self) -> float:
        ...
    @bandwidth_max.setter
    def bandwidth_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bandwidth_min(self) -> float:
        ...
    @bandwidth_min.setter
    def bandwidth_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr(self) -> float:
        ...
    @hmcr.setter
    def hmcr(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max; also the horizon of every schedule
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        evaluation budget (0: none)
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        wall-time budget [s]
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_size(self) -> int:
        ...
    @memory_size.setter
    def memory_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def par_max(self) -> float:
        ...
    @par_max.setter
    def par_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def par_min(self) -> float:
        ...
    @par_min.setter
    def par_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class IHS(Optimizer):
    """
    Improved harmony search (Mahdavi et al. 2007, eq. 15-16)
    """
    def __init__(self, *, memory_size: typing.SupportsInt | typing.SupportsIndex = 10, hmcr: typing.SupportsFloat | typing.SupportsIndex = 0.9, par_min: typing.SupportsFloat | typing.SupportsIndex = 0.35, par_max: typing.SupportsFloat | typing.SupportsIndex = 0.99, bandwidth_min: typing.SupportsFloat | typing.SupportsIndex = 1e-05, bandwidth_max: typing.SupportsFloat | typing.SupportsIndex = 1.0, iterations: typing.SupportsInt | typing.SupportsIndex = 200, target_cost: typing.SupportsFloat | typing.SupportsIndex = ..., max_seconds: typing.SupportsFloat | typing.SupportsIndex = ..., max_evaluations: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def bandwidth_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        eq. (16)
        """
    def par_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        eq. (15)
        """
    @property
    def params(self) -> IHSParams:
        ...
class DyHSParams:
    """
    DyHS settings (sect. 3.2, eq. 17)
    """
    merge: MergeRule
    @staticmethod
    def paper() -> DyHSParams:
        """
        the paper's design protocol: HMS 10, 200 improvisations, HMCR 0.7 -> 0.99, PAR 0.1 -> 0.9, bw 0.01
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def validate(self) -> None:
        ...
    @property
    def bandwidth(self) -> float:
        ...
    @bandwidth.setter
    def bandwidth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr_max(self) -> float:
        ...
    @hmcr_max.setter
    def hmcr_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hmcr_min(self) -> float:
        ...
    @hmcr_min.setter
    def hmcr_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max; also the horizon of every schedule
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        evaluation budget (0: none)
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        wall-time budget [s]
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_size(self) -> int:
        ...
    @memory_size.setter
    def memory_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def par_max(self) -> float:
        ...
    @par_max.setter
    def par_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def par_min(self) -> float:
        ...
    @par_min.setter
    def par_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DyHS(Optimizer):
    """
    DyHS, the paper's harmony search (sect. 3.2, eq. 17): HMCR and PAR rise linearly, bw fixed,
    the whole memory improvised every iteration
    """
    def __init__(self, *, memory_size: typing.SupportsInt | typing.SupportsIndex = 10, hmcr_min: typing.SupportsFloat | typing.SupportsIndex = 0.95, hmcr_max: typing.SupportsFloat | typing.SupportsIndex = 0.999, par_min: typing.SupportsFloat | typing.SupportsIndex = 0.1, par_max: typing.SupportsFloat | typing.SupportsIndex = 0.9, bandwidth: typing.SupportsFloat | typing.SupportsIndex = 0.0001, merge: MergeRule = MergeRule.best_of_union, iterations: typing.SupportsInt | typing.SupportsIndex = 200, target_cost: typing.SupportsFloat | typing.SupportsIndex = ..., max_seconds: typing.SupportsFloat | typing.SupportsIndex = ..., max_evaluations: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        """
        DyHS with the given settings (the defaults: the paper's).
        
        Args:
            memory_size: HMS, the harmonies in the memory.
            hmcr_min: HMCR at the first iteration; it rises linearly to hmcr_max (eq. 17).
            hmcr_max: HMCR at the last iteration.
            par_min: PAR at the first iteration; it rises linearly to par_max (eq. 17).
            par_max: PAR at the last iteration.
            bandwidth: bw, the pitch adjustment's step, relative to each variable's range.
            merge: how an iteration's new harmonies enter the memory (MergeRule).
            iterations: improvisations (iterations) to run.
            target_cost: stop when the best cost reaches it.
            max_seconds: stop after this much wall-clock time [s] (default: no limit).
            max_evaluations: stop after this many cost evaluations (0: no limit).
        """
    def __repr__(self) -> str:
        ...
    def hmcr_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        eq. (17)
        """
    def par_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        eq. (17)
        """
    @property
    def params(self) -> DyHSParams:
        ...
class GAParams:
    """
    Real-coded GA settings
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def validate(self) -> None:
        ...
    @property
    def crossover_eta(self) -> float:
        ...
    @crossover_eta.setter
    def crossover_eta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def crossover_rate(self) -> float:
        ...
    @crossover_rate.setter
    def crossover_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def elite_count(self) -> int:
        ...
    @elite_count.setter
    def elite_count(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max; also the horizon of every schedule
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        evaluation budget (0: none)
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        wall-time budget [s]
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mutation_eta(self) -> float:
        ...
    @mutation_eta.setter
    def mutation_eta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mutation_rate(self) -> float:
        ...
    @mutation_rate.setter
    def mutation_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def population_size(self) -> int:
        ...
    @population_size.setter
    def population_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tournament_size(self) -> int:
        ...
    @tournament_size.setter
    def tournament_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GA(Optimizer):
    """
    Real-coded genetic algorithm: tournament selection, SBX crossover, polynomial mutation, elitism
    """
    def __init__(self, *, population_size: typing.SupportsInt | typing.SupportsIndex = 10, tournament_size: typing.SupportsInt | typing.SupportsIndex = 2, crossover_rate: typing.SupportsFloat | typing.SupportsIndex = 0.9, crossover_eta: typing.SupportsFloat | typing.SupportsIndex = 15.0, mutation_rate: typing.SupportsFloat | typing.SupportsIndex = -1.0, mutation_eta: typing.SupportsFloat | typing.SupportsIndex = 20.0, elite_count: typing.SupportsInt | typing.SupportsIndex = 1, iterations: typing.SupportsInt | typing.SupportsIndex = 200, target_cost: typing.SupportsFloat | typing.SupportsIndex = ..., max_seconds: typing.SupportsFloat | typing.SupportsIndex = ..., max_evaluations: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def params(self) -> GAParams:
        ...
class PSOParams:
    """
    PSO settings
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def validate(self) -> None:
        ...
    @property
    def cognitive(self) -> float:
        ...
    @cognitive.setter
    def cognitive(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia_max(self) -> float:
        ...
    @inertia_max.setter
    def inertia_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia_min(self) -> float:
        ...
    @inertia_min.setter
    def inertia_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        iter_max; also the horizon of every schedule
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        evaluation budget (0: none)
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seconds(self) -> float:
        """
        wall-time budget [s]
        """
    @max_seconds.setter
    def max_seconds(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def social(self) -> float:
        ...
    @social.setter
    def social(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def swarm_size(self) -> int:
        ...
    @swarm_size.setter
    def swarm_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target_cost(self) -> float:
        """
        stop once the best cost is <= this
        """
    @target_cost.setter
    def target_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_clamp(self) -> float:
        ...
    @velocity_clamp.setter
    def velocity_clamp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PSO(Optimizer):
    """
    Particle swarm optimisation: linearly falling inertia weight, cognitive and social terms, velocity clamping
    """
    def __init__(self, *, swarm_size: typing.SupportsInt | typing.SupportsIndex = 10, inertia_max: typing.SupportsFloat | typing.SupportsIndex = 0.9, inertia_min: typing.SupportsFloat | typing.SupportsIndex = 0.4, cognitive: typing.SupportsFloat | typing.SupportsIndex = 2.0, social: typing.SupportsFloat | typing.SupportsIndex = 2.0, velocity_clamp: typing.SupportsFloat | typing.SupportsIndex = 0.2, iterations: typing.SupportsInt | typing.SupportsIndex = 200, target_cost: typing.SupportsFloat | typing.SupportsIndex = ..., max_seconds: typing.SupportsFloat | typing.SupportsIndex = ..., max_evaluations: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def inertia_at(self, g: typing.SupportsInt | typing.SupportsIndex) -> float:
        ...
    @property
    def params(self) -> PSOParams:
        ...
def default_bounds(function: TestFunction, dimension: typing.SupportsInt | typing.SupportsIndex) -> Bounds:
    ...
