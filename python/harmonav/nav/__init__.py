"""Worlds, the simulated camera, the floor map and the navigation loop (sect. 4.2, 4.4-4.5).

Ready-made set-ups: :func:`default_camera`, :func:`default_controllers`,
:func:`barn_config`, the packaged BARN scenes (:func:`barn_world`, :func:`barn_paths`)
and the two example environments (:func:`example_world`).

The simulated robot is a robot file's robot (:class:`RobotSetup`, format harmonav.robot):
by default the paper's robot as the firmware bench models it (wheel base 0.3 m, wheel
radius 35 mm, 4 encoder pulses per turn, RC servos of 0.183 m/s with a 20 us dead band,
v_ref 0.15 m/s); ``default_config(robot="robot.json")`` simulates another.

A designed pair records the sampling time and reference speed it was designed for
(metadata "sampling_time", "reference_speed") and the robot ("robot");
:func:`default_config` with ``controllers=pair`` runs the loop at those
(:func:`apply_pair_settings`), warns (:class:`RobotMismatchWarning`) when the robot
differs, and :func:`settings_note` says so in words.
"""

from __future__ import annotations

import math
import os
import warnings
from importlib import resources
from pathlib import Path

from .. import ConfigError
from .._core.nav import (
    CallAnswer,
    DriveResult,
    Feedback,
    FloorMap,
    FloorMapParams,
    FloorModel,
    FloorStyle,
    GridPlanner,
    GridPlannerParams,
    GuardParams,
    LookParams,
    LookRecord,
    Motion,
    MotionKind,
    MoverParams,
    NavConfig,
    Navigator,
    NavParams,
    NavResult,
    Obstacle,
    Outcome,
    PairSettings,
    PlannerKind,
    PlanParams,
    PlatformCall,
    Renderer,
    RenderParams,
    RobotSetup,
    Shape,
    SimulatedPlatform,
    SteppedPilot,
    TrackParams,
    TurnMode,
    World,
    apply_pair_settings,
    barn_score,
    config_for,
    load_robot_setup,
    load_world,
    pair_settings,
    robot_mismatch,
    robot_of,
    robot_setup_from_json,
    save_world,
    settings_from_metadata,
    world_from_json,
    world_mission,
    world_to_json,
)

__all__ = [
    "BARN_ROBOT_WIDTH",
    "CallAnswer",
    "DriveResult",
    "Feedback",
    "FloorModel",
    "FloorMap",
    "FloorMapParams",
    "FloorStyle",
    "GridPlanner",
    "GridPlannerParams",
    "GuardParams",
    "LookParams",
    "LookRecord",
    "Motion",
    "MotionKind",
    "MoverParams",
    "NavConfig",
    "NavParams",
    "NavResult",
    "Navigator",
    "Obstacle",
    "Outcome",
    "PairSettings",
    "PlanParams",
    "PlannerKind",
    "PlatformCall",
    "RenderParams",
    "Renderer",
    "RobotMismatchWarning",
    "RobotSetup",
    "Shape",
    "SimulatedPlatform",
    "SteppedPilot",
    "TrackParams",
    "TurnMode",
    "World",
    "apply_pair_settings",
    "barn_config",
    "barn_paths",
    "barn_score",
    "barn_world",
    "data_dir",
    "default_camera",
    "default_config",
    "default_controllers",
    "example_world",
    "example_worlds",
    "load_robot_setup",
    "load_world",
    "pair_settings",
    "robot_mismatch",
    "robot_of",
    "robot_setup",
    "robot_setup_from_json",
    "save_world",
    "settings_from_metadata",
    "settings_note",
    "world_from_json",
    "world_mission",
    "world_to_json",
]

#: Width of the robot of the BARN benchmark (a Clearpath Jackal) [m].
BARN_ROBOT_WIDTH = 0.43


def data_dir() -> Path:
    """The package's data folder (BARN scenes, example worlds)."""
    return Path(str(resources.files("harmonav") / "data"))


def barn_paths() -> list[Path]:
    """The 300 BARN scene files, in order (barn_000 ... barn_299)."""
    paths = sorted((data_dir() / "barn").glob("barn_*.json"))
    if not paths:
        raise ConfigError(f"barn: no scenes found in {data_dir() / 'barn'}")
    return paths


def barn_world(index: int) -> World:
    """BARN scene ``index`` (0 ... 299)."""
    path = data_dir() / "barn" / f"barn_{int(index):03d}.json"
    if not path.exists():
        raise ConfigError(f"index: no BARN scene {index} (expected 0 ... 299)")
    return load_world(str(path))


def example_worlds() -> list[str]:
    """Names of the packaged example worlds."""
    return sorted(p.stem for p in (data_dir() / "worlds").glob("*.json"))


def example_world(name: str) -> World:
    """A packaged example world by name (see :func:`example_worlds`), or a path to a world file."""
    if os.path.exists(name):
        return load_world(str(name))
    path = data_dir() / "worlds" / f"{name}.json"
    if not path.exists():
        raise ConfigError(f"world: '{name}' is neither a file nor one of {example_worlds()}")
    return load_world(str(path))


def default_camera(
    *,
    width: int = 320,
    height: int = 240,
    fov_deg: float = 90.0,
    camera_height: float = 0.5,
    tilt_deg: float = 34.0,
):
    """The simulated robot's camera: a pinhole camera looking ahead and down."""
    from ..vision import PinholeCamera, PinholeParams

    return PinholeCamera(
        PinholeParams.from_fov(
            width=width,
            height=height,
            horizontal_fov=math.radians(fov_deg),
            camera_height=camera_height,
            tilt=math.radians(tilt_deg),
        )
    )


def default_controllers(**kwargs):
    """An x- and y-direction controller pair built by :func:`harmonav.presets.axis_controller`.

    Keyword arguments go to both axis controllers (for instance ``mf_count=5``).
    """
    from ..control import ControllerPair
    from ..presets import axis_controller

    options = {"pole": 1.0, "error_range": 1.0, "rate_range": 1.0, **kwargs}
    return ControllerPair(
        x=axis_controller(name="x", **options),
        y=axis_controller(name="y", **{**options, "adaptation_gain": kwargs.get("adaptation_gain", 0.1)}),
    )


class RobotMismatchWarning(UserWarning):
    """A controller pair runs on a robot other than the one it was designed for."""


def robot_setup(robot=None) -> RobotSetup:
    """A robot: ``None`` for the default (the paper's robot, ``RobotSetup()``), a robot file's
    path, or a :class:`RobotSetup` (returned as it is)."""
    if robot is None:
        return RobotSetup()
    if isinstance(robot, RobotSetup):
        return robot
    if isinstance(robot, (str, os.PathLike)):
        if not os.path.exists(robot):
            raise ConfigError(f"robot: no such file '{os.fspath(robot)}'")
        return load_robot_setup(os.fspath(robot))
    raise ConfigError(f"robot: expected a RobotSetup or a robot file's path, got {type(robot).__name__}")


def default_config(
    *,
    robot_width: float | None = None,
    planner: str = "floor_map",
    feedback: str = "odometry",
    controllers=None,
    robot=None,
) -> NavConfig:
    """The navigation set-up for a robot (:func:`robot_setup`: the default robot, a robot
    file or a :class:`RobotSetup`): its wheels, servos, encoders, footprint and v_ref
    (C++ ``nav::config_for``). ``robot_width`` [m] replaces the robot's footprint (BARN: 0.43).

    With ``controllers`` (a :class:`harmonav.control.ControllerPair`), the loop's dt and
    v_ref are the ones the pair was designed for, where its metadata states them
    (:func:`apply_pair_settings`); set ``config.loop.dt`` / ``speed`` afterwards to
    override them. A pair designed for another robot gets a :class:`RobotMismatchWarning`.
    """
    if planner not in PlannerKind.__members__:
        raise ConfigError(f"planner: expected one of {list(PlannerKind.__members__)}, got '{planner}'")
    if feedback not in Feedback.__members__:
        raise ConfigError(f"feedback: expected one of {list(Feedback.__members__)}, got '{feedback}'")
    setup = robot_setup(robot)
    if robot_width is not None:
        if not (robot_width > 0 and math.isfinite(robot_width)):
            raise ConfigError(f"robot_width: must be > 0, got {robot_width}")
        setup = setup.replace(robot_radius=0.5 * robot_width)
    config = config_for(setup)  # the C++ defaults (nav::config_for)
    config.plan.kind = PlannerKind.__members__[planner]
    config.loop.feedback = Feedback.__members__[feedback]
    if controllers is not None:
        settings = apply_pair_settings(controllers, config)
        mismatch = robot_mismatch(settings, config)
        if mismatch:
            warnings.warn(mismatch, RobotMismatchWarning, stacklevel=2)
    return config


def settings_note(
    settings: PairSettings,
    *,
    dt_given: bool = False,
    speed_given: bool = False,
    first_step_rate_given: bool = False,
) -> str:
    """One line on where dt and v_ref come from: the pair's metadata or the user.

    ``dt_given`` / ``speed_given``: the user set them (so the pair's values were not used).
    Empty when the pair states neither and the user set neither.
    """
    used, ignored = [], []
    for name, value, unit, given in (
        ("dt", settings.sampling_time, "s", dt_given),
        ("v_ref", settings.reference_speed, "m/s", speed_given),
    ):
        if value is None:
            continue
        (ignored if given else used).append(f"{name} {value:g} {unit}")
    if settings.first_step_rate is not None:
        state = "on" if settings.first_step_rate else "off"
        (ignored if first_step_rate_given else used).append(f"first-step rate {state}")
    parts = []
    if used:
        parts.append(f"{' and '.join(used)} from the pair's metadata (what it was designed for)")
    if ignored:
        parts.append(f"the pair was designed for {' and '.join(ignored)}, overridden on the command line")
    return "; ".join(parts)


def barn_config(**kwargs) -> NavConfig:
    """The BARN set-up: robot width 0.43 m (:data:`BARN_ROBOT_WIDTH`), camera only."""
    return default_config(robot_width=BARN_ROBOT_WIDTH, **kwargs)
