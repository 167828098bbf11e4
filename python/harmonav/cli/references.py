"""``harmonav references``: record training and test reference pairs from navigation runs."""

from __future__ import annotations

import os

from . import _args
from ._help import HelpFormatter
from .navigate import FEEDBACKS, PLANNERS


def add_parser(sub) -> None:
    p = sub.add_parser(
        "references",
        help="record the navigation protocol's reference pairs from navigation runs in the design worlds",
        description="Navigate each world with the preset controller pair and record, for every tracked look, the "
        "reference signals r_x(t), r_y(t) the loop gave the controllers (at its v_ref and dt); the looks of one run "
        "make one reference pair. Writes train_NN.csv, test_NN.csv and references.json (the manifest: sampling time, "
        "reference speed, worlds). The navigation protocol (harmonav design/reproduce --protocol navigation) designs on "
        "the packaged set made by: harmonav references --generate-worlds python/harmonav/data/worlds "
        "--out python/harmonav/data/references/navigation",
        formatter_class=HelpFormatter,
    )
    p.add_argument("--out", default="references", help="folder of the reference set")
    p.add_argument(
        "--training",
        nargs="+",
        default=None,
        help="training worlds (files or packaged names); default: design_train_1 ... design_train_6",
    )
    p.add_argument(
        "--test", nargs="+", default=None, help="test worlds; default: design_test_1 ... design_test_6"
    )
    p.add_argument(
        "--generate-worlds",
        default="",
        help="generate the design worlds afresh, write them to this folder and record in them",
    )
    p.add_argument(
        "--planner", nargs="+", choices=PLANNERS, default=["floor_map"], help="planner(s) of the runs"
    )
    p.add_argument("--feedback", choices=FEEDBACKS, default="odometry", help="what the controllers see")
    p.add_argument(
        "--dt", type=_args.positive, default=None, help="sampling time [s] (default: the navigation default)"
    )
    p.add_argument(
        "--speed", type=_args.positive, default=None, help="v_ref [m/s] (default: the navigation default)"
    )
    p.add_argument(
        "--robot-width", type=_args.positive, default=None, help="footprint [m]; default: the robot's (0.4)"
    )
    p.add_argument(
        "--robot",
        default="",
        help="robot file (format harmonav.robot); default: the paper's robot (RobotSetup())",
    )
    p.add_argument(
        "--start-offset",
        type=_args.non_negative,
        default=0.3,
        help="the robot of each pair starts this far behind and right of the first point [m]",
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from ..nav import Feedback, default_config, example_world, robot_setup, save_world
    from ..nav.references import DESIGN_WORLDS, design_worlds, record_reference_set

    if args.generate_worlds:
        os.makedirs(args.generate_worlds, exist_ok=True)
        worlds = {role: design_worlds(role) for role in DESIGN_WORLDS}
        for role in worlds:
            for w in worlds[role]:
                save_world(w, os.path.join(args.generate_worlds, f"{w.name}.json"))
        print(f"wrote {sum(len(v) for v in worlds.values())} design worlds to {args.generate_worlds}/")
        training, test = worlds["training"], worlds["test"]
    else:
        training = [example_world(n) for n in (args.training or [n for n, _, _ in DESIGN_WORLDS["training"]])]
        test = [example_world(n) for n in (args.test or [n for n, _, _ in DESIGN_WORLDS["test"]])]
    robot = robot_setup(args.robot or None)
    cfg = default_config(robot_width=args.robot_width, robot=robot)
    loop = cfg.loop
    loop.feedback = Feedback.__members__[args.feedback]
    if args.dt is not None:
        loop.dt = args.dt
    if args.speed is not None:
        loop.speed = args.speed
    loop.validate()
    cfg.loop = loop
    manifest = record_reference_set(
        args.out,
        training,
        test,
        config=cfg,
        planners=tuple(args.planner),
        start_offset=args.start_offset,
        description="reference pairs recorded by harmonav references from navigation runs with the preset pair",
        robot=robot,
    )
    for role in ("training", "test"):
        for e in manifest[role]:
            print(
                f"{role:8s} {e['file']}: {e['world']} ({e['planner']}), {e['outcome']}, {e['looks_tracked']} looks "
                f"tracked, {e['duration_s']:.1f} s of references ({e['samples']} samples)"
            )
    total = sum(e["duration_s"] for e in manifest["training"])
    print(
        f"reference set written to {args.out}/ (robot '{robot.name}', dt {manifest['sampling_time']:g} s, v_ref "
        f"{manifest['reference_speed']:g} m/s; training: {len(manifest['training'])} pairs, {total:.1f} s)"
    )
    return 0
