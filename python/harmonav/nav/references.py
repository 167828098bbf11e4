"""Training references from the navigation loop itself (sect. 1, 4.2).

Sect. 1: each tracking controller is tuned "with some arbitrary reference signal,
generated from a similar environment to that in which the robot will actually
navigate". Here that environment is the simulator: the loop navigates a world,
and every look whose planned path was tracked gives the reference signals the
controllers saw, r_x(k dt), r_y(k dt) at the loop's v_ref and dt, rebuilt from the
look's planned path exactly as the navigator builds them. The tracked parts of all
looks of a run, one after the other, make one reference pair
(:class:`harmonav.design.TrainingPath`); the jumps between them are the ones the
loop makes when it replans from where the robot is.

:func:`generate_world` makes the rooms these runs take place in (seeded; any start
heading), :func:`record_reference_pair` runs one world and returns its pair,
:func:`record_reference_set` writes a whole set (training and test pairs, CSV, with
a manifest) that :func:`harmonav.design.load_reference_set` reads.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass

import numpy as np

from .. import ConfigError, __version__
from .._core.design import TrainingPath
from .._core.nav import NavConfig, Navigator, NavResult, World, world_from_json
from .._files import write_text_atomic

__all__ = [
    "DESIGN_WORLDS",
    "RecordedPair",
    "design_worlds",
    "generate_world",
    "look_reference",
    "record_reference_pair",
    "record_reference_set",
    "reference_pair_from_run",
]

#: Resampling step of the planned path before it is timed at v_ref [m] (as the navigator).
PATH_SAMPLE_SPACING = 0.05


def look_reference(path: np.ndarray, v_ref: float, interpolation=None):
    """The reference signals (r_x, r_y) of one planned path (world frame, (m, 2) [m]) at speed v_ref [m/s].

    The same construction as the navigator's: the path resampled every 5 cm of its
    length, sample i at time s_i / v_ref, joined by ``interpolation`` (linear by
    default). Returns two :class:`harmonav.sim.Reference`.
    """
    from ..sim import Interpolation, Reference

    interpolation = Interpolation.linear if interpolation is None else interpolation
    path = np.asarray(path, dtype=float)
    if path.ndim != 2 or path.shape[1] != 2 or len(path) < 2:
        raise ConfigError(f"path: expected at least 2 points (m, 2), got shape {path.shape}")
    if not (v_ref > 0 and math.isfinite(v_ref)):
        raise ConfigError(f"v_ref: must be > 0, got {v_ref}")
    seg = np.hypot(*np.diff(path, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(cum[-1])
    samples = max(2, math.ceil(total / PATH_SAMPLE_SPACING) + 1)
    s = total * np.arange(samples) / (samples - 1)
    # the navigator's walk: segment j holds s when cum[j-1] <= s, first segment with cum[j] >= s
    j = np.clip(np.searchsorted(cum, s, side="left"), 1, len(path) - 1)
    d = seg[j - 1]
    a = np.where(d > 0, np.clip((s - cum[j - 1]) / np.where(d > 0, d, 1.0), 0.0, 1.0), 0.0)
    pts = path[j - 1] + a[:, None] * (path[j] - path[j - 1])
    ts = s / v_ref
    return (
        Reference.samples(t=ts, values=np.ascontiguousarray(pts[:, 0]), interpolation=interpolation),
        Reference.samples(t=ts, values=np.ascontiguousarray(pts[:, 1]), interpolation=interpolation),
    )


def reference_pair_from_run(result: NavResult, config: NavConfig, start_offset: float = 0.0) -> TrainingPath:
    """The reference pair the controllers tracked in a navigation run.

    For every look that was tracked, its reference signals (:func:`look_reference`,
    at ``result.reference_speed``) at tau = k dt for the k = 0, 1, ... steps the loop
    tracked it; the looks one after the other on one time grid t = 0, dt, 2 dt, ...
    Positions and velocities (r and r') are the reference's, so a controller
    simulated on the pair sees what it saw in the loop. The robot starts where the
    run started, or, with ``start_offset`` > 0, that far [m] from the first reference
    point, behind it and to its right at 45 degrees to the first direction of travel
    (an initial error on both axes, as the camera's blind area gives the paper's
    generated paths). Turns in place (no tracking) take no time here.
    """
    if not (start_offset >= 0 and math.isfinite(start_offset)):
        raise ConfigError(f"start_offset: must be >= 0, got {start_offset}")
    steps = result.steps
    dt = float(config.loop.dt)
    if len(steps["t"]) == 0:
        raise ConfigError("result: the run has no steps")
    tracking = np.asarray(steps["tracking"], dtype=bool)
    look_of_step = np.asarray(steps["look"], dtype=int)
    looks = result.looks_log
    xs, ys, vxs, vys = [], [], [], []
    for index, lr in enumerate(looks, start=1):
        if lr.action != "track":
            continue
        mask = tracking & (look_of_step == index)
        count = int(mask.sum())
        if count == 0:
            continue
        path = np.array([[p[0], p[1]] for p in lr.path], dtype=float)
        rx, ry = look_reference(path, result.reference_speed, config.track.interpolation)
        tau = np.arange(count) * dt
        ex, ey = rx.evaluate_many(tau, 1), ry.evaluate_many(tau, 1)
        if config.track.first_step_rate:  # as the loop: the first step sees the first segment's rate
            early = np.array([1e-9 * dt])
            ex[0, 1], ey[0, 1] = rx.evaluate_many(early, 1)[0, 1], ry.evaluate_many(early, 1)[0, 1]
        xs.append(ex[:, 0])
        ys.append(ey[:, 0])
        vxs.append(ex[:, 1])
        vys.append(ey[:, 1])
    if not xs:
        raise ConfigError("result: no look of the run was tracked")
    x, y = np.concatenate(xs), np.concatenate(ys)
    t = np.arange(len(x)) * dt
    vx, vy = np.concatenate(vxs), np.concatenate(vys)
    # the first look's reference starts where the robot was when it planned
    x0, y0 = float(x[0]), float(y[0])
    if start_offset > 0:
        moving = np.flatnonzero(np.hypot(vx, vy) > 0)
        k = int(moving[0]) if len(moving) else 0
        heading = math.atan2(vy[k], vx[k]) if len(moving) else math.pi / 2
        behind_right = heading + math.pi + math.pi / 4
        x0 += start_offset * math.cos(behind_right)
        y0 += start_offset * math.sin(behind_right)
    return TrainingPath(t=t, x=x, y=y, vx=vx, vy=vy, x0=x0, y0=y0)


def _rotate(p, angle):
    c, s = math.cos(angle), math.sin(angle)
    return [c * p[0] - s * p[1], s * p[0] + c * p[1]]


def generate_world(
    seed: int,
    *,
    heading: float = math.pi / 2,
    length: tuple[float, float] = (4.0, 6.0),
    width: float = 3.2,
    obstacles: tuple[int, int] = (3, 6),
    kind: str = "room",
    gap: float = 0.55,
    name: str | None = None,
) -> World:
    """A seeded room like the paper's environments: walls, 3 to 6 boxes and cylinders
    between the start and a goal `length` metres ahead, the start heading `heading`
    [rad] (the room is turned with it: any direction of travel). Obstacles keep 0.6 m
    from the start and the goal; the way may still be blocked (check by navigating).
    ``kind="field"``: an obstacle field like BARN's instead, `obstacles` small
    cylinders at least `gap` [m] apart."""
    if kind not in ("room", "field"):
        raise ConfigError(f"kind: expected 'room' or 'field', got '{kind}'")
    rng = np.random.default_rng(int(seed))
    L = float(rng.uniform(*length))
    goal = [float(rng.uniform(-0.6, 0.6)), L]
    half = width / 2
    obs = []
    tries = 0
    count = int(rng.integers(obstacles[0], obstacles[1] + 1))
    if kind == "field":
        # an obstacle field like BARN's: many small cylinders, gaps of at least `gap`
        while len(obs) < count and tries < 20000:
            tries += 1
            pos = [float(rng.uniform(-half + 0.1, half - 0.1)), float(rng.uniform(0.8, L - 0.5))]
            r = float(rng.uniform(0.06, 0.14))
            if math.dist(pos, [0.0, 0.0]) < 0.8 or math.dist(pos, goal) < 0.7:
                continue
            if any(math.dist(pos, q["_pos"]) < r + q["_size"] + gap for q in obs):
                continue
            colour = [int(v) for v in rng.integers(20, 130, size=3)]
            obs.append(
                {
                    "shape": "cylinder",
                    "radius": round(r, 3),
                    "height": 0.6,
                    "_pos": pos,
                    "_size": r,
                    "colour": colour,
                }
            )
    while kind == "room" and len(obs) < count and tries < 500:
        tries += 1
        pos = [float(rng.uniform(-half + 0.35, half - 0.35)), float(rng.uniform(0.9, L - 0.6))]
        if math.dist(pos, [0.0, 0.0]) < 0.9 or math.dist(pos, goal) < 0.8:
            continue
        colour = [int(v) for v in rng.integers(20, 150, size=3)]
        if rng.random() < 0.5:
            r = float(rng.uniform(0.12, 0.25))
            size = r
            o = {"shape": "cylinder", "radius": round(r, 3), "height": round(float(rng.uniform(0.4, 0.8)), 2)}
        else:
            sx, sy = float(rng.uniform(0.25, 0.55)), float(rng.uniform(0.25, 0.5))
            size = 0.5 * math.hypot(sx, sy)
            o = {
                "shape": "box",
                "size": [round(sx, 3), round(sy, 3)],
                "yaw": round(float(rng.uniform(-0.6, 0.6)), 3) + round(heading - math.pi / 2, 6),
                "height": round(float(rng.uniform(0.3, 0.7)), 2),
            }
        if any(math.dist(pos, q["_pos"]) < size + q["_size"] + 0.45 for q in obs):
            continue
        o.update({"_pos": pos, "_size": size, "colour": colour})
        obs.append(o)
    turn = heading - math.pi / 2
    walls = [
        [[-half, -0.7], [half, -0.7]],
        [[half, -0.7], [half, L + 0.8]],
        [[half, L + 0.8], [-half, L + 0.8]],
        [[-half, L + 0.8], [-half, -0.7]],
    ]
    spec = {
        "format": "harmonav.world",
        "version": 1,
        "name": name or f"generated_{seed}",
        "description": f"generated by harmonav.nav.references.generate_world(seed={seed}, heading={heading:.6g})",
        "start": [0.0, 0.0, round(heading, 6)],
        "goal": [round(v, 4) for v in _rotate(goal, turn)],
        "goal_tolerance": 0.25,
        "walls": [[round(v, 4) for v in _rotate(a, turn) + _rotate(b, turn)] for a, b in walls],
        "obstacles": [
            {
                **{k: v for k, v in o.items() if not k.startswith("_")},
                "position": [round(v, 4) for v in _rotate(o["_pos"], turn)],
            }
            for o in obs
        ],
    }
    return world_from_json(json.dumps(spec), spec["name"])


#: The worlds of the navigation protocol's reference set: (name, seed, start heading [rad]).
#: Six training and six test rooms; the start heading turns through six directions (+y, +x,
#: -x, -y and two diagonals), so that each axis controller meets references of both signs,
#: along and across its axis. None of them is environment I or II or a BARN scene.
_HEADINGS = (math.pi / 2, 0.0, math.pi, -math.pi / 2, math.pi / 4, 3 * math.pi / 4)
DESIGN_WORLDS: dict[str, tuple[tuple[str, int, float], ...]] = {
    "training": tuple((f"design_train_{k}", k, _HEADINGS[k % 6]) for k in range(1, 7)),
    "test": tuple((f"design_test_{k - 6}", k, _HEADINGS[k % 6]) for k in range(7, 13)),
}


def design_worlds(role: str) -> list[World]:
    """The design worlds of `role` ("training" or "test"), generated afresh (:data:`DESIGN_WORLDS`);
    the same worlds ship as ``harmonav/data/worlds/design_*.json``."""
    if role not in DESIGN_WORLDS:
        raise ConfigError(f"role: expected 'training' or 'test', got '{role}'")
    return [generate_world(seed, heading=heading, name=name) for name, seed, heading in DESIGN_WORLDS[role]]


@dataclass
class RecordedPair:
    """One recorded run: the world, the run's result and the reference pair it gave."""

    world: str
    result: NavResult
    pair: TrainingPath


def record_reference_pair(
    world: World, config: NavConfig | None = None, controllers=None, camera=None, start_offset: float = 0.0
) -> RecordedPair:
    """Navigates `world` (by default with the preset pair, the default camera and
    :func:`harmonav.nav.default_config`) and returns the reference pair of the run."""
    from . import default_camera, default_config, default_controllers

    config = default_config() if config is None else config
    controllers = default_controllers() if controllers is None else controllers
    camera = default_camera() if camera is None else camera
    result = Navigator(world, controllers, camera, config).run()
    return RecordedPair(
        world=world.name, result=result, pair=reference_pair_from_run(result, config, start_offset)
    )


def record_reference_set(
    folder: str | os.PathLike,
    training: list[World],
    test: list[World],
    *,
    config: NavConfig | None = None,
    planners: tuple[str, ...] = ("floor_map",),
    require_success: bool = True,
    start_offset: float = 0.3,
    description: str = "",
    robot=None,
) -> dict:
    """Records the reference pairs of every world with every planner and writes them as
    ``train_NN.csv`` / ``test_NN.csv`` plus ``references.json`` (the manifest: sampling
    time, reference speed, first-step rate, the robot, worlds, outcomes). ``robot``: the
    robot (:func:`harmonav.nav.robot_setup`; default the default robot), whose set-up
    ``config`` defaults to and whose name the manifest records. Returns the manifest."""
    from ..references import MANIFEST, save_reference_pair_csv
    from . import PlannerKind, default_config, robot_of, robot_setup

    setup = robot_setup(robot)
    base = default_config(robot=setup) if config is None else config
    recorded = robot_of(base)  # what the runs drove; its name is the robot's
    recorded.name = setup.name
    folder = os.fspath(folder)
    os.makedirs(folder, exist_ok=True)
    manifest = {
        "format": "harmonav.reference_set",
        "version": 1,
        "description": description,
        "sampling_time": float(base.loop.dt),
        "reference_speed": None,
        "track_fraction": float(base.track.fraction),
        "first_step_rate": bool(base.track.first_step_rate),
        "robot": None,
        "start_offset": float(start_offset),
        "harmonav_version": __version__,
        "training": [],
        "test": [],
    }
    speeds = set()
    for role, worlds in (("training", training), ("test", test)):
        k = 0
        for world in worlds:
            for planner in planners:
                cfg = base
                cfg.plan.kind = PlannerKind.__members__[planner]
                rec = record_reference_pair(world, cfg, start_offset=start_offset)
                r = rec.result
                if require_success and not r.success:
                    raise ConfigError(
                        role,
                        f"world '{world.name}' ({planner}): the recording run ended in "
                        f"{r.outcome.name} ({r.message}); choose another world",
                    )
                speeds.add(round(r.reference_speed, 12))
                k += 1
                file = f"{'train' if role == 'training' else 'test'}_{k:02d}.csv"
                save_reference_pair_csv(os.path.join(folder, file), rec.pair)
                manifest[role].append(
                    {
                        "file": file,
                        "world": world.name,
                        "planner": planner,
                        "outcome": r.outcome.name,
                        "duration_s": float(rec.pair.duration),
                        "samples": len(rec.pair.t),
                        "looks_tracked": int(sum(1 for lr in r.looks_log if lr.action == "track")),
                        "navigation_iae": float(r.iae),
                    }
                )
    if len(speeds) != 1:
        raise ConfigError(f"config: the runs used different reference speeds {sorted(speeds)}")
    manifest["reference_speed"] = float(speeds.pop())
    recorded.reference_speed = manifest["reference_speed"]
    manifest["robot"] = json.loads(recorded.to_json())
    write_text_atomic(os.path.join(folder, MANIFEST), json.dumps(manifest, indent=2) + "\n")
    return manifest
