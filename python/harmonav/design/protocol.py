"""The paper's design protocol (sect. 4.4): configurations, the x/y pair design and its evaluation."""

from __future__ import annotations

import dataclasses
import json
import math
import time
from dataclasses import dataclass, field

import numpy as np

from .. import ConfigError, __version__
from .._core.design import (
    AxisInputs,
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
from .._files import finite_or_none
from ..control import ControllerPair, Signal
from ..optim import DyHSParams, make_optimizer
from ..sim import Plant, SimulationOptions, simulate

__all__ = [
    "CONFIGURATIONS",
    "Configuration",
    "PairDesign",
    "Protocol",
    "configuration",
    "design_axis",
    "design_pair",
    "evaluate_pair",
    "distance_iae",
    "reference_speed_of",
    "training_cases",
]

_STRATEGY_NAMES = {"ba": "BA", "con": "HASBA-Con", "pref": "HASBA-Pref"}


@dataclass(frozen=True)
class Configuration:
    """One of the paper's 18 configurations: {DyHS, PSO, GA} x {BA, Con, Pref} x {fixed, variable}."""

    optimizer: str  #: "DyHS", "PSO" or "GA" (also "HS", "IHS")
    strategy: str  #: "ba", "con" or "pref"
    structure: str  #: "fixed" or "variable"

    def __post_init__(self):
        if self.strategy not in _STRATEGY_NAMES:
            raise ConfigError(f"strategy: expected ba, con or pref, got '{self.strategy}'")
        if self.structure not in ("fixed", "variable"):
            raise ConfigError(f"structure: expected fixed or variable, got '{self.structure}'")

    @property
    def name(self) -> str:
        """The paper's name: DyHSBA, DyHS-HASBA-Con, PSO-HASBA-Pref-V, ..."""
        core = (
            f"{self.optimizer}BA"
            if self.strategy == "ba"
            else f"{self.optimizer}-{_STRATEGY_NAMES[self.strategy]}"
        )
        return core + ("-V" if self.structure == "variable" else "")

    @property
    def slug(self) -> str:
        """A file-safe name: dyhs-pref-fixed."""
        return f"{self.optimizer.lower()}-{self.strategy}-{self.structure}"

    def __str__(self) -> str:
        return self.name


#: The 18 configurations in the order of the paper's Table 2.
CONFIGURATIONS: tuple[Configuration, ...] = tuple(
    Configuration(opt, strategy, structure)
    for structure in ("fixed", "variable")
    for opt in ("DyHS", "PSO", "GA")
    for strategy in ("ba", "con", "pref")
)


def configuration(name: str) -> Configuration:
    """A configuration by its paper name (DyHS-HASBA-Pref-V) or slug (dyhs-pref-variable)."""
    key = name.strip()
    for c in CONFIGURATIONS:
        if key.lower() in (c.name.lower(), c.slug):
            return c
    parts = key.lower().split("-")
    if len(parts) == 3 and parts[1] in _STRATEGY_NAMES and parts[2] in ("fixed", "variable"):
        opt = {"dyhs": "DyHS", "hs": "HS", "ihs": "IHS", "pso": "PSO", "ga": "GA"}.get(parts[0])
        if opt:
            return Configuration(opt, parts[1], parts[2])
    names = ", ".join(c.name for c in CONFIGURATIONS)
    raise ConfigError(
        f"configuration: unknown '{name}' (expected one of {names}, or a slug like dyhs-pref-fixed)"
    )


# The defaults that C++ holds, each from a default-built struct (or the paper's preset of one).
_PAPER_OPTIMIZER = DyHSParams.paper()
_PAPER_X, _PAPER_Y = paper_axis_params("x"), paper_axis_params("y")
_ENCODING = EncodingParams()
_PATH = TrainingPathParams()


@dataclass(frozen=True)
class Protocol:
    """The design and evaluation protocol of sect. 4.4 (defaults: the paper's; those C++ holds
    are read from its structs: DyHSParams.paper(), paper_axis_params, EncodingParams,
    TrainingPathParams)."""

    size: int = _PAPER_OPTIMIZER.memory_size  #: HMS / population / swarm size
    iterations: int = _PAPER_OPTIMIZER.iterations  #: improvisations (iterations) per design
    #: The optimisers' settings (harmonav.optim.make_optimizer): "paper" (DyHS: DyHSParams.paper(),
    #: bw 0.01, suited to 200 improvisations of 10 harmonies) or "default" (every optimiser's defaults).
    optimizer_settings: str = "paper"
    #: What every strategy gets the same of: "iterations" (the paper's: `iterations` improvisations
    #: each; HASBA-Pref simulates every candidate twice, so it spends twice the evaluations) or
    #: "evaluations" (HASBA-Pref runs half the improvisations, so that it spends what BA and Con do).
    budget: str = "iterations"
    nu_x: float = _PAPER_X.adaptation_gain  #: adaptation gain of the x-direction controller
    nu_y: float = _PAPER_Y.adaptation_gain  #: adaptation gain of the y-direction controller
    dt: float = _PATH.dt  #: sampling time [s]
    inputs: str = _PAPER_X.inputs.name  #: fuzzy inputs of an axis controller (see AxisInputs)
    pole: float = _PAPER_X.pole  #: k_1 [1/s] of the error dynamics
    supervisory: bool = _PAPER_X.supervisory  #: the supervisory control u_s of eq. 8
    v_bar: float = _PAPER_X.v_bar  #: V-bar of eq. 8
    max_inner_mfs: int = _ENCODING.max_inner_mfs  #: variable structure: at most 6 MFs per input
    #: The training environment's reference pairs: six, so that with headings "spread" (60 degrees
    #: apart) each axis meets references of both signs along it, across it and on the diagonals.
    training_seeds: tuple[int, ...] = (1, 2, 3, 4, 5, 6)
    test_seeds: tuple[int, ...] = (101, 102, 103, 104, 105)  #: the evaluation environment's
    path: dict = field(default_factory=dict)  #: TrainingPathParams overrides (speed, segments, ...)
    #: Directions of the generated reference pairs (sect. 1: "some arbitrary reference signal"):
    #: "spread" gives pair k of n the goal heading goal_heading + 2 pi k / n, so that each axis
    #: controller meets references of both signs, along and across its axis, as the loop's paths
    #: have them; "goal": every pair heads for the same goal direction (+y), the reading the
    #: tables were first made with (docs/design.md, "Training references").
    headings: str = "spread"
    threads: int = 1  #: threads per design
    #: Reference pairs from a recorded set (a packaged name such as "navigation", or a folder)
    #: instead of generated ones; "" (the paper's protocol): generated from the seeds.
    references: str = ""
    #: The smallest range [m/s] the r_m' input must cover: its gain at most 1 / rate_range_min
    #: (0: the encoding's bounds, the paper's). The navigation protocol covers its v_ref, so that
    #: the controllers do not saturate on the speeds they will see.
    rate_range_min: float = 0.0
    #: The robot the pair is designed for: a robot file's object (format harmonav.robot, as
    #: ``harmonav.nav.RobotSetup.to_json()`` writes it), recorded in the pair's metadata; None: the
    #: default robot (``harmonav.nav.RobotSetup()``, the paper's). Generated references move at its
    #: ``reference_speed``; the navigation protocol takes the robot its reference set was recorded with.
    robot: dict | None = None

    def __post_init__(self):
        if self.headings not in ("spread", "goal"):
            raise ConfigError(f"headings: expected 'spread' or 'goal', got '{self.headings}'")
        if self.budget not in ("iterations", "evaluations"):
            raise ConfigError(f"budget: expected 'iterations' or 'evaluations', got '{self.budget}'")
        if self.robot is not None and not (
            isinstance(self.robot, dict) and self.robot.get("format") == "harmonav.robot"
        ):
            raise ConfigError(
                f"robot: expected a robot file's object (format harmonav.robot) or None, got {self.robot!r}"
            )

    @classmethod
    def paper(cls, **overrides) -> Protocol:
        """The paper's protocol (sect. 4.4): dt = 1 s, generated paths at the robot's v_ref
        (0.15 m/s for the default robot). Same as ``Protocol()``."""
        return cls(**overrides)

    @classmethod
    def navigation(cls, **overrides) -> Protocol:
        """The navigation protocol: the paper's optimiser settings (HMS 10, 200 improvisations,
        nu_x = 0.01, nu_y = 0.1) with training and test references recorded from navigation runs
        in the design worlds (the packaged set "navigation", see :mod:`harmonav.nav.references`),
        at the sampling time they were recorded at (the loop's 0.1 s) and with the r_m' input
        covering their v_ref. Keyword arguments override any field (``references=FOLDER`` for a
        set of one's own)."""
        from ..references import load_reference_set

        references = overrides.get("references", "navigation")
        recorded = load_reference_set(references)
        settings = {
            "dt": recorded.sampling_time,
            "references": references,
            "robot": recorded.robot,
            **overrides,
        }
        protocol = cls(**settings)
        rs = protocol.reference_set()  # the set must have been recorded at this dt: say so now
        if "rate_range_min" not in overrides and rs is not None:
            protocol = dataclasses.replace(protocol, rate_range_min=rs.reference_speed)
        return protocol

    @classmethod
    def paper_goal(cls, **overrides) -> Protocol:
        """The first reading of the paper's protocol: three generated reference pairs that all head
        for the goal (+y), the training problem the tables were first made with (docs/design.md)."""
        return cls(**{"headings": "goal", "training_seeds": (1, 2, 3), **overrides})

    @classmethod
    def preset(cls, name: str, **overrides) -> Protocol:
        """A named protocol: "paper", "paper-goal" or "navigation"."""
        presets = {"paper": cls.paper, "paper-goal": cls.paper_goal, "navigation": cls.navigation}
        if name not in presets:
            raise ConfigError(f"protocol: expected one of {sorted(presets)}, got '{name}'")
        return presets[name](**overrides)

    @property
    def name(self) -> str:
        """ "paper" for generated references, else the reference set's name."""
        return self.references or "paper"

    def robot_json(self) -> dict:
        """The robot file's object a designed pair records (the default robot: format and version
        alone, which read as ``RobotSetup()``)."""
        return dict(self.robot) if self.robot is not None else {"format": "harmonav.robot", "version": 1}

    def path_params(self) -> TrainingPathParams:
        try:
            speed = (
                {}
                if self.robot is None or "reference_speed" not in self.robot
                else {"speed": self.robot["reference_speed"]}
            )
            return TrainingPathParams(dt=self.dt, **{**speed, **(self.path or {})})
        except TypeError as exc:
            raise ConfigError(f"path: {exc}") from None

    def reference_set(self):
        """The recorded reference set (None for generated references); its dt and robot must be the protocol's."""
        if not self.references:
            return None
        from ..references import load_reference_set

        rs = load_reference_set(self.references)
        if abs(rs.sampling_time - self.dt) > 1e-12:
            raise ConfigError(
                f"dt: the reference set '{rs.name}' was recorded at {rs.sampling_time} s, the protocol "
                f"samples at {self.dt} s (record the set again at this dt: harmonav references --dt {self.dt})"
            )
        return rs

    def iterations_of(self, strategy: str) -> int:
        """Improvisations of a design with `strategy` under the protocol's budget (HASBA-Pref spends
        2 evaluations per candidate: half the improvisations when evaluations are equal)."""
        if self.budget == "evaluations" and strategy == "pref":
            return max(1, self.iterations // 2)
        return self.iterations

    @property
    def first_step_rate(self) -> bool:
        """Whether the training references have their rate at the first step of each planned path
        (the pair's metadata 'first_step_rate', which the navigation loop follows): generated
        references have it at every sample; recorded ones as the recording loop had it."""
        rs = self.reference_set()
        return True if rs is None else rs.first_step_rate

    @property
    def sampling_time(self) -> float:
        """Delta t of the design simulations [s] (the pair's metadata 'sampling_time')."""
        return float(self.dt)

    @property
    def reference_speed(self) -> float:
        """Speed of the training references along their path [m/s] (the pair's metadata 'reference_speed')."""
        rs = self.reference_set()
        return rs.reference_speed if rs is not None else float(self.path_params().speed)

    def generated_paths(self, seeds: tuple[int, ...]) -> list[TrainingPath]:
        """The generated reference pairs of the seeds, with the protocol's headings."""
        base = self.path_params()
        paths = []
        for k, seed in enumerate(seeds):
            params = base
            if self.headings == "spread":
                params = TrainingPathParams(
                    **{
                        **_path_fields(base),
                        "goal_heading": base.goal_heading + 2.0 * math.pi * k / len(seeds),
                    }
                )
            paths.append(generate_training_path(params, seed=seed))
        return paths

    def training_paths(self) -> list[TrainingPath]:
        rs = self.reference_set()
        if rs is not None:
            return list(rs.training)
        return self.generated_paths(self.training_seeds)

    def test_paths(self) -> list[TrainingPath]:
        rs = self.reference_set()
        if rs is not None:
            return list(rs.test)
        return self.generated_paths(self.test_seeds)

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["training_seeds"] = list(self.training_seeds)
        d["test_seeds"] = list(self.test_seeds)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> Protocol:
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise ConfigError(f"protocol: unknown setting(s) {sorted(unknown)}")
        d = dict(d)
        for key in ("training_seeds", "test_seeds"):
            if key in d:
                d[key] = tuple(int(s) for s in d[key])
        return cls(**d)

    def plant_simulation_time(self) -> float:
        """Plant simulation time PST of one candidate evaluation [s] (all training references)."""
        return float(sum(p.duration for p in self.training_paths()))


def _path_fields(p: TrainingPathParams) -> dict:
    """Every field of a TrainingPathParams as keyword arguments."""
    names = (
        "speed",
        "planned_length",
        "fraction",
        "segments",
        "max_curvature",
        "goal_heading",
        "goal_pull",
        "replan_jump",
        "start_offset",
        "dt",
    )
    return {n: getattr(p, n) for n in names}


def training_cases(paths: list[TrainingPath], axis: str, dt: float = 1.0) -> list[TrainingCase]:
    """The x- or y-axis references of the paths, each starting from the robot's initial position."""
    if axis not in ("x", "y"):
        raise ConfigError(f"axis: expected 'x' or 'y', got '{axis}'")
    cases = []
    for p in paths:
        ref = p.x_reference() if axis == "x" else p.y_reference()
        q0 = p.x0 if axis == "x" else p.y0
        opts = SimulationOptions(t_final=p.duration, dt=dt, q0=np.array([q0]))
        cases.append(TrainingCase(reference=ref, options=opts))
    return cases


def _base(protocol: Protocol, axis: str):
    try:
        inputs = AxisInputs.__members__[protocol.inputs]
    except KeyError:
        raise ConfigError(
            f"inputs: expected one of {list(AxisInputs.__members__)}, got '{protocol.inputs}'"
        ) from None
    return axis_base_controller(
        inputs=inputs,
        pole=protocol.pole,
        adaptation_gain=protocol.nu_x if axis == "x" else protocol.nu_y,
        supervisory=protocol.supervisory,
        v_bar=protocol.v_bar,
        name=f"{axis}-direction",
    )


def design_problem(config: Configuration, axis: str, protocol: Protocol, paths: list[TrainingPath]):
    base = _base(protocol, axis)
    gmin, gmax = [], []
    for src in base.inputs:
        lo, hi = default_gain_range(src)
        if src.signal == Signal.reference and src.derivative == 1 and protocol.rate_range_min > 0:
            hi = min(hi, 1.0 / protocol.rate_range_min)
        gmin.append(lo)
        gmax.append(max(hi, lo))
    params = EncodingParams(
        structure=Structure.__members__[config.structure],
        max_inner_mfs=protocol.max_inner_mfs,
        input_gain_min=gmin,
        input_gain_max=gmax,
    )
    encoding = HarmonyEncoding(inputs=base.inputs, params=params)
    return ControllerDesignProblem(
        base=base,
        plant=Plant.integrator(),  # eq. (23): f = 0, b = 1
        cases=training_cases(paths, axis, protocol.dt),
        encoding=encoding,
        strategy=Strategy.__members__[config.strategy],
    )


def design_axis(
    config: Configuration,
    axis: str,
    protocol: Protocol = Protocol(),
    seed: int = 0,
    paths: list[TrainingPath] | None = None,
) -> DesignResult:
    """Designs the x- or y-direction controller on the training references (C++ loop)."""
    paths = protocol.training_paths() if paths is None else paths
    problem = design_problem(config, axis, protocol, paths)
    optimizer = make_optimizer(
        config.optimizer,
        size=protocol.size,
        iterations=protocol.iterations_of(config.strategy),
        settings=protocol.optimizer_settings,
    )
    return design_controller(problem, optimizer, seed=seed, threads=protocol.threads)


def axis_seed(seed: int, axis: str) -> int:
    """The optimiser seed of one axis of run `seed` (x: 2 seed, y: 2 seed + 1)."""
    return 2 * int(seed) + (0 if axis == "x" else 1)


@dataclass
class PairDesign:
    pair: ControllerPair
    x: DesignResult
    y: DesignResult
    seconds: float
    configuration: Configuration
    seed: int


def design_pair(
    config: Configuration | str,
    protocol: Protocol = Protocol(),
    seed: int = 0,
    paths: list[TrainingPath] | None = None,
    first_step_rate: bool | None = None,
) -> PairDesign:
    """Designs the x- and y-direction controllers separately (sect. 1) and pairs them.

    Args:
        config: one of the 18 configurations (a :class:`Configuration`, its paper name such
            as ``"DyHS-HASBA-Pref"`` or its slug ``"dyhs-pref-fixed"``).
        protocol: the design protocol (budget, adaptation gains, dt, training references);
            the default is the paper's.
        seed: the run's seed; the x design uses optimiser seed 2 seed, the y design 2 seed + 1.
        paths: training reference pairs to use instead of the protocol's generated ones
            (for instance references recorded from the navigation loop).
        first_step_rate: whether `paths` have their rate at the first step of each planned
            path (default: the protocol's, :attr:`Protocol.first_step_rate`).

    Returns:
        PairDesign: the pair (its metadata records the configuration, seed, costs and what it
        was designed for: dt, v_ref, the first step's rate, the robot), each axis's design
        result and the time taken.
    """
    config = configuration(config) if isinstance(config, str) else config
    speed = protocol.reference_speed if paths is None else reference_speed_of(paths)
    paths = protocol.training_paths() if paths is None else paths
    t0 = time.perf_counter()
    rx = design_axis(config, "x", protocol, axis_seed(seed, "x"), paths)
    ry = design_axis(config, "y", protocol, axis_seed(seed, "y"), paths)
    seconds = time.perf_counter() - t0
    meta = {
        "configuration": config.name,
        "optimizer": config.optimizer,
        "strategy": config.strategy,
        "structure": config.structure,
        "seed": int(seed),
        "training_cost": finite_or_none({"x": float(rx.cost), "y": float(ry.cost)}),
        "mf_counts": {"x": list(rx.mf_counts), "y": list(ry.mf_counts)},
        "adaptation_enabled": {"x": rx.adaptation_enabled, "y": ry.adaptation_enabled},
        "protocol": protocol.to_dict(),
        "protocol_name": protocol.name,
        # what the pair was designed for: the navigation loop takes dt, v_ref and the first
        # step's rate from these, and warns when it runs another robot
        "sampling_time": protocol.sampling_time,
        "reference_speed": speed,
        "first_step_rate": protocol.first_step_rate if first_step_rate is None else bool(first_step_rate),
        "robot": protocol.robot_json(),
        "harmonav_version": __version__,
    }
    pair = ControllerPair(x=rx.controller, y=ry.controller, metadata_json=json.dumps(meta, sort_keys=True))
    return PairDesign(pair=pair, x=rx, y=ry, seconds=seconds, configuration=config, seed=int(seed))


def reference_speed_of(paths: list[TrainingPath]) -> float:
    """The speed of reference pairs along their path [m/s]: the median of |(x_r', y_r')| over the
    samples where they move (the planner's and the generator's references move at one speed)."""
    v = (
        np.concatenate([np.hypot(np.asarray(p.vx), np.asarray(p.vy)) for p in paths])
        if paths
        else np.array([])
    )
    moving = v[v > 1e-9]
    if len(moving) == 0:
        raise ConfigError("paths: the references never move")
    return float(np.median(moving))


def distance_iae(ex: np.ndarray, ey: np.ndarray, dt: float) -> float:
    """The distance IAE: sum_k |(e_x, e_y)| dt, eq. 11 on the distance between the reference point
    and the robot (the measure of the simulation case study; docs/design.md, "The IAE of the tables")."""
    return float(np.sum(np.hypot(ex, ey)) * dt)


def evaluate_pair(pair: ControllerPair, paths: list[TrainingPath], dt: float = 1.0) -> dict:
    """Runs the pair on each reference pair; returns the mean path IAE and the per-axis IAE."""
    plant = Plant.integrator()
    per_path, iae_x, iae_y = [], [], []
    for p in paths:
        runs = []
        for axis, ctrl, ref, q0 in (
            ("x", pair.x, p.x_reference(), p.x0),
            ("y", pair.y, p.y_reference(), p.y0),
        ):
            opts = SimulationOptions(t_final=p.duration, dt=dt, q0=np.array([q0]), record=True)
            res = simulate(ctrl, plant, ref, opts)
            if res.diverged:
                runs.append(None)
            else:
                runs.append(res)
            (iae_x if axis == "x" else iae_y).append(res.iae)
        if runs[0] is None or runs[1] is None:
            per_path.append(float("inf"))
        else:
            per_path.append(distance_iae(runs[0].traces.e, runs[1].traces.e, dt))
    return {
        "iae": float(np.mean(per_path)),
        "per_path": per_path,
        "iae_x": float(np.mean(iae_x)),
        "iae_y": float(np.mean(iae_y)),
    }
