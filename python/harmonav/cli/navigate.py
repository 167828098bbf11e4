"""``harmonav navigate``: one navigation in a simulated world (sect. 4.2-4.5)."""

from __future__ import annotations

import math
import os

from .. import ConfigError
from .._files import write_json_atomic
from . import _args
from ._help import HelpFormatter

PLANNERS = ("floor_map", "image")
FEEDBACKS = ("odometry", "true_pose")


def add_common_options(p) -> None:
    """Options shared by navigate, bench barn and figures."""
    p.add_argument(
        "--camera", default="", help="camera file (format harmonav.camera); default: the simulated pinhole"
    )
    p.add_argument(
        "--robot",
        default="",
        help="robot file (format harmonav.robot: wheels, servos, encoders, footprint, v_ref); default: the "
        "robot the pair was designed for (its metadata), else the paper's robot (nav.RobotSetup())",
    )
    p.add_argument(
        "--planner",
        choices=PLANNERS,
        default="floor_map",
        help="plan on the accumulated floor map or in the image",
    )
    p.add_argument("--feedback", choices=FEEDBACKS, default="odometry", help="what the controllers see")
    p.add_argument(
        "--turns",
        choices=("settle", "held"),
        default="settle",
        help="Algorithm 3's turns: until the heading is reached, then straight (settle), or held for "
        "the whole sampling step (held: the paper's algorithm read literally)",
    )
    p.add_argument(
        "--first-step-rate",
        choices=("on", "off"),
        default=None,
        help="on: the first step of each look feeds forward the rate r_m' of the path's first segment; "
        "off: 0, the hold before the path starts; default: as the pair's training references "
        "(its metadata), else off",
    )
    p.add_argument(
        "--speed",
        type=_args.positive,
        default=None,
        help="v_ref along the planned path [m/s]; default: the pair's metadata 'reference_speed', else the "
        "robot's reference_speed (0.15 for the default robot)",
    )
    p.add_argument(
        "--dt",
        type=_args.positive,
        default=None,
        help="control sampling time [s]; default: the pair's metadata 'sampling_time', else 0.1",
    )
    p.add_argument(
        "--fraction", type=_args.fraction, default=None, help="fraction of each planned path tracked"
    )
    p.add_argument("--time-limit", type=_args.positive, default=None, help="[s]")
    p.add_argument("--noise", type=_args.non_negative, default=0.0, help="camera noise [grey levels]")
    p.add_argument(
        "--light-variation",
        type=_args.non_negative,
        default=0.0,
        help="relative amplitude of a lighting change",
    )


def robot_option(args, controllers=None):
    """The robot of the options: --robot, else the one the pair was designed for, else the default."""
    from ..nav import pair_settings, robot_setup

    if getattr(args, "robot", ""):
        return robot_setup(args.robot)
    if controllers is not None:
        designed = pair_settings(controllers).robot
        if designed is not None:
            return designed
    return robot_setup(None)


def make_config(args, robot_width: float | None, controllers=None):
    """The configuration of the options; dt and v_ref from the pair's metadata where the
    options do not set them (see :func:`pair_settings_note`). A pair designed for another
    robot than --robot gets a RobotMismatchWarning (on stderr)."""
    from ..nav import Feedback, PlannerKind, TurnMode, default_config

    # dt, v_ref and the first-step rate of the pair's metadata (nav.apply_pair_settings)
    cfg = default_config(
        robot_width=robot_width, controllers=controllers, robot=robot_option(args, controllers)
    )
    loop = cfg.loop
    cfg.plan.kind = PlannerKind.__members__[args.planner]
    loop.feedback = Feedback.__members__[args.feedback]
    cfg.track.turns = TurnMode.__members__[args.turns]
    if args.first_step_rate is not None:
        cfg.track.first_step_rate = args.first_step_rate == "on"
    if args.speed is not None:
        loop.speed = args.speed
        loop.auto_speed = True  # a requested v_ref, lowered to the controllers' input range if need be
    if args.dt is not None:
        loop.dt = args.dt
    if args.fraction is not None:
        cfg.track.fraction = args.fraction
    if args.time_limit is not None:
        loop.time_limit = args.time_limit
    loop.validate()
    cfg.loop = loop
    render = cfg.render
    render.noise_std = args.noise
    render.light_variation = args.light_variation
    render.validate()
    cfg.render = render
    return cfg


def pair_settings_note(args, controllers) -> str:
    """Where dt and v_ref come from, for the command's output ('' when the pair says nothing)."""
    from ..nav import pair_settings, settings_note

    if controllers is None:
        return ""
    return settings_note(
        pair_settings(controllers),
        dt_given=args.dt is not None,
        speed_given=args.speed is not None,
        first_step_rate_given=args.first_step_rate is not None,
    )


def load_camera_option(path: str):
    from ..nav import default_camera
    from ..vision import load_camera

    return load_camera(path) if path else default_camera()


def load_controllers(path: str):
    from ..control import ControllerPair
    from ..nav import default_controllers

    if not path:
        return default_controllers()
    if not os.path.exists(path):
        raise ConfigError(f"controllers: no such file '{path}'")
    return ControllerPair.load(path)


def add_parser(sub) -> None:
    p = sub.add_parser(
        "navigate",
        help="navigate a simulated world with a controller pair",
        description="Run one navigation: the simulated camera, Algorithm 2, the planner, the two adaptive fuzzy "
        "controllers and Algorithm 3, until the goal, a collision, no path or the time limit. Writes the top-view "
        "trajectory plot (as Figs. 3-4), an animation (camera view, binary image, top view) and a CSV log.",
        formatter_class=HelpFormatter,
    )
    p.add_argument(
        "--world", required=True, help="world file (harmonav.world or a BARN scene) or an example name"
    )
    p.add_argument(
        "--controllers", default="", help="controller pair file (harmonav.controller_pair); default: presets"
    )
    p.add_argument(
        "--robot-width", type=_args.positive, default=None, help="footprint [m]; default: the robot's (0.4)"
    )
    add_common_options(p)
    p.add_argument("--out", default="navigation", help="output folder")
    p.add_argument(
        "--animation",
        default="run.gif",
        help="animation file name in the output folder (.gif, .mp4, .avi; '' for none)",
    )
    p.add_argument(
        "--speedup",
        type=_args.positive,
        default=4.0,
        help="the animation runs this many times faster than the run (each frame stands for the time "
        "to the next look divided by it; written on every frame)",
    )
    p.add_argument("--plot", default="trajectory.png", help="trajectory plot file name ('' for none)")
    p.add_argument("--csv", default="steps.csv", help="step log file name ('' for none)")
    p.add_argument(
        "--mcap",
        default="",
        help="also write the run as MCAP with ROS 2 messages (camera and binary images, planned and tracked "
        "paths, poses, wheel commands, encoder counts; docs/mcap.md) under this file name in the output folder",
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from ..nav import Navigator, example_world
    from ..nav.plots import plot_trajectory, write_animation, write_steps_csv

    world = example_world(args.world)
    controllers = load_controllers(args.controllers)
    camera = load_camera_option(args.camera)
    cfg = make_config(args, args.robot_width, controllers)
    note = pair_settings_note(args, controllers)
    if note:
        print(note)
    if args.animation or args.mcap:
        cfg.look.record_frames_every = 1
    result = Navigator(world, controllers, camera, cfg).run()
    os.makedirs(args.out, exist_ok=True)
    written = []
    if args.plot:
        plot_trajectory(world, result, os.path.join(args.out, args.plot))
        written.append(args.plot)
    if args.animation:
        if write_animation(world, result, os.path.join(args.out, args.animation), speedup=args.speedup):
            written.append(args.animation)
    if args.csv:
        write_steps_csv(result, os.path.join(args.out, args.csv))
        written.append(args.csv)
    if args.mcap:
        from .._files import atomic_path
        from ..mcap import write_run

        with atomic_path(os.path.join(args.out, args.mcap)) as tmp:
            write_run(result, tmp)
        written.append(args.mcap)
    summary = {
        "world": world.name,
        "outcome": result.outcome.name,
        "success": result.success,
        "message": result.message,
        "time_s": result.time,
        "path_length_m": result.path_length,
        "iae": result.iae,
        "iae_x": result.iae_x,
        "iae_y": result.iae_y,
        "min_clearance_m": result.min_clearance,
        "score": result.score,
        "v_ref_m_per_s": result.reference_speed,
        "dt_s": cfg.loop.dt,
        "settings": note or "defaults and options",
        "looks": result.looks,
        "compute_s": result.compute_seconds,
        "real_time_factor": result.time / result.compute_seconds if result.compute_seconds > 0 else math.inf,
        "animation_speedup": args.speedup if args.animation else None,
    }
    write_json_atomic(os.path.join(args.out, "summary.json"), summary)
    why = "" if result.success or not result.message else f" ({result.message})"
    print(
        f"{world.name}: {result.outcome.name}{why} after {result.time:.1f} s, path {result.path_length:.2f} m, "
        f"IAE {result.iae:.3f}, min clearance {result.min_clearance:.3f} m, score {result.score:.3f} "
        f"(v_ref {result.reference_speed:.2f} m/s, dt {cfg.loop.dt:g} s), "
        f"{result.looks} looks ({result.time / max(result.compute_seconds, 1e-9):.0f}x real time)"
    )
    print(f"wrote {', '.join(written + ['summary.json'])} to {args.out}/")
    return 0 if result.success else 1
