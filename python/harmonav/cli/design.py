"""``harmonav design``: design an x/y controller pair and write it as a controller file."""

from __future__ import annotations

import json

from ..design.protocol import CONFIGURATIONS, Protocol, configuration, design_pair, evaluate_pair
from ..references import load_reference_pair_csv
from . import _args
from ._help import HelpFormatter


def add_parser(sub) -> None:
    names = ", ".join(c.name for c in CONFIGURATIONS)
    p = sub.add_parser(
        "design",
        help="design the x- and y-direction controllers and write them as a controller pair file",
        description="Design the two axis controllers separately on training reference pairs (generated, recorded "
        "from navigation runs, or from CSV files with columns t, x, y [, vx, vy]), score the pair on test "
        "references and write it (format harmonav.controller_pair) with the sampling time and reference speed it "
        "was designed for in its metadata, and the robot (--robot). --protocol paper (default): the paper's, dt 1 s, "
        "generated paths at the robot's v_ref (0.15 m/s); --protocol navigation: dt 0.1 s of the navigation loop, "
        f"references recorded from navigation runs (docs/design.md). Configurations: {names}.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("--configuration", default="DyHS-HASBA-Pref", help="paper name or slug (dyhs-pref-fixed)")
    p.add_argument(
        "--protocol",
        choices=["paper", "paper-goal", "navigation"],
        default="paper",
        help="the protocol's preset (paper-goal: the first reading, every training reference heading for +y)",
    )
    p.add_argument("--out", default="controllers.json", help="controller pair file to write")
    p.add_argument(
        "--seed",
        type=_args.seed,
        default=0,
        help="run seed: the x design uses optimiser seed 2 SEED, the y design 2 SEED + 1",
    )
    p.add_argument("--iterations", type=_args.count, default=200, help="improvisations")
    p.add_argument("--size", type=_args.count, default=10, help="HMS / population / swarm size")
    for axis, paper_nu in (("x", 0.01), ("y", 0.1)):
        p.add_argument(
            f"--nu-{axis}",
            type=_args.non_negative,
            default=None,
            help=f"adaptation gain of the {axis}-direction controller ({paper_nu})",
        )
    p.add_argument(
        "--dt", type=_args.positive, default=None, help="sampling time [s] (the protocol's: 1 or 0.1)"
    )
    p.add_argument(
        "--inputs",
        default=None,
        choices=["error_reference", "state", "error"],
        help="fuzzy inputs: (e, r_m') (default), the paper's state feedback q, or e",
    )
    p.add_argument(
        "--speed", type=_args.positive, default=None, help="robot speed of generated references [m/s]"
    )
    p.add_argument(
        "--references",
        default=None,
        help="a recorded reference set (folder with references.json, or a packaged name) for training and test",
    )
    p.add_argument(
        "--training-seeds", type=_args.seed, nargs="+", default=None, help="generated training references"
    )
    p.add_argument("--test-seeds", type=_args.seed, nargs="+", default=None, help="generated test references")
    p.add_argument(
        "--training-csv", nargs="+", default=None, help="training reference pairs from CSV instead"
    )
    p.add_argument("--test-csv", nargs="+", default=None, help="test reference pairs from CSV instead")
    p.add_argument(
        "--threads", type=_args.threads, default=1, help="threads evaluating each iteration's candidates"
    )
    p.add_argument(
        "--robot",
        default="",
        help="robot file (format harmonav.robot) the pair is designed for: generated references move at its "
        "reference_speed, a recorded set must have been recorded with it; default: the paper's robot "
        "(navigation protocol: the robot of the reference set)",
    )
    p.set_defaults(run=run)


def protocol_robot(protocol_name: str, robot_file: str, references: str | None) -> dict | None:
    """The robot-file object of --robot for the protocol, the whole default robot without it for
    generated references, None (the set's robot) for a recorded set without it. A recorded
    reference set must have been recorded with the robot given."""
    import json as _json

    if not robot_file:
        if references or protocol_name == "navigation":
            return None
        from ..nav import RobotSetup

        return _json.loads(RobotSetup().to_json())

    from .. import ConfigError
    from ..nav import robot_setup, robot_setup_from_json
    from ..references import load_reference_set

    setup = robot_setup(robot_file)
    recorded_name = references or ("navigation" if protocol_name == "navigation" else "")
    if recorded_name:
        rs = load_reference_set(recorded_name)
        recorded = robot_setup_from_json(_json.dumps(rs.robot)) if rs.robot is not None else robot_setup(None)
        diff = recorded.differences(setup)
        if diff:
            raise ConfigError(
                f"robot: the reference set '{rs.name}' was recorded with the robot '{recorded.name}', "
                f"{robot_file} is another ({', '.join(diff)}; the set's value first): record a set with it "
                f"(harmonav references --robot {robot_file} --out FOLDER) and design on that (--references FOLDER)"
            )
    return _json.loads(setup.to_json())


def check_speed(protocol) -> None:
    """Refuses references faster than the robot's wheels."""
    import json as _json

    from .. import ConfigError
    from ..nav import robot_setup_from_json

    setup = robot_setup_from_json(_json.dumps(protocol.robot_json()))
    if protocol.reference_speed > setup.servo.max_speed:
        raise ConfigError(
            f"speed: the references move at {protocol.reference_speed:g} m/s, faster than the robot "
            f"'{setup.name}' can (servo.max_speed {setup.servo.max_speed:g} m/s)"
        )


def robot_name(robot: dict) -> str:
    import json as _json

    from ..nav import robot_setup_from_json

    return robot_setup_from_json(_json.dumps(robot)).name


def run(args) -> int:
    config = configuration(args.configuration)
    overrides = {
        "size": args.size,
        "iterations": args.iterations,
        "nu_x": args.nu_x,
        "nu_y": args.nu_y,
        "dt": args.dt,
        "inputs": args.inputs,
        "training_seeds": None if args.training_seeds is None else tuple(args.training_seeds),
        "test_seeds": None if args.test_seeds is None else tuple(args.test_seeds),
        "path": None if args.speed is None else {"speed": args.speed},
        "references": args.references,
        "threads": args.threads,
        "robot": protocol_robot(args.protocol, args.robot, args.references),
    }
    protocol = Protocol.preset(args.protocol, **{k: v for k, v in overrides.items() if v is not None})
    check_speed(protocol)
    training = (
        [load_reference_pair_csv(f) for f in args.training_csv]
        if args.training_csv
        else protocol.training_paths()
    )
    test = [load_reference_pair_csv(f) for f in args.test_csv] if args.test_csv else protocol.test_paths()
    d = design_pair(config, protocol, seed=args.seed, paths=training if args.training_csv else None)
    ev = evaluate_pair(d.pair, test, protocol.dt)
    meta = json.loads(d.pair.metadata_json)
    meta["test_iae"] = ev["iae"]
    if args.training_csv:
        meta["training_references"] = list(args.training_csv)
    elif protocol.references:
        meta["training_references"] = f"reference set {protocol.references}"
    else:
        meta["training_references"] = [f"generated seed {s}" for s in protocol.training_seeds]
    from ..control import ControllerPair

    pair = ControllerPair(x=d.pair.x, y=d.pair.y, metadata_json=json.dumps(meta, sort_keys=True))
    pair.save(args.out)
    print(f"{config.name}, seed {args.seed}, {protocol.name} protocol: designed in {d.seconds:.2f} s")
    for axis, r in (("x", d.x), ("y", d.y)):
        print(
            f"  {axis}-direction: training IAE {r.cost:.4f}, MFs per input {list(r.mf_counts)}, "
            f"{r.active_rules} active rules, adaptation {'on' if r.adaptation_enabled else 'off'}, "
            f"{r.simulations} simulations"
        )
    print(f"  test IAE (mean over {len(test)} reference pairs): {ev['iae']:.4f}")
    print(
        f"  designed for dt {meta['sampling_time']:g} s and v_ref {meta['reference_speed']:g} m/s on the robot "
        f"'{robot_name(meta['robot'])}' (metadata sampling_time, reference_speed, robot: the navigation loop uses them)"
    )
    print(f"controller pair written to {args.out}")
    return 0
