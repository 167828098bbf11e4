"""Seeded families of worlds for testing the navigation on what it was not tuned on.

Every world is an arena with walls, a start at one end and a goal at the other (or, for
``u_turn``, behind a wall), in the world format (:func:`harmonav.nav.world_to_json`), and is
kept only when the robot's footprint can get from the start to the goal with at least
``side_margin`` (3 cm) to spare on each side, checked by a grid search over the footprint's
centre (:func:`check_passage`, obstacles standing still only); the length of that shortest way
becomes the world's ``reference_path_length`` (the BARN score's t_opt).

Families (:data:`FAMILIES`):

- ``clutter``: cylinders and boxes of all sizes strewn over the arena;
- ``slalom``: walls of posts across the arena, each with one gap, alternating sides;
- ``doors``: walls across the arena, each with one door from the narrowest passable width up;
- ``u_turn``: a wall along the middle: up one side, around its end, down the other to the goal;
- ``movers``: some clutter and obstacles crossing on lines and circles (up to 0.3 m/s);
- ``patterned``: clutter on a high-contrast checkered floor, every obstacle (and the walls) of a
  colour that no tile has under any of the renderer's shading (:func:`_distinct_colour`): an
  obstacle coloured like a tile is invisible to any reading of the image by colour, and obstacles
  coloured like the floor are the ``camouflage`` family's;
- ``camouflage``: obstacles (and walls) as bright as the floor, of another hue;
- ``lighting``: clutter under slowly changing light, with sensor noise.

The same (family, seed, index) always gives the same world.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from .. import ConfigError
from .._core.nav import LightStyle, Motion, MotionKind, Obstacle, Shape, World, check_passage
from ..sim import Pose

__all__ = [
    "FAMILIES",
    "FamilyWorld",
    "check_passage",
    "generate_family",
    "generate_world",
    "generate_worlds",
    "world_family",
]

#: The families, in their report order.
FAMILIES: tuple[str, ...] = (
    "clutter",
    "slalom",
    "doors",
    "u_turn",
    "movers",
    "patterned",
    "camouflage",
    "lighting",
)

#: The robot the worlds are made passable for: BARN's (a Clearpath Jackal), 0.43 m wide.
DEFAULT_ROBOT_WIDTH = 0.43

WALL_THICKNESS = 0.1
WALL_COLOUR = (150, 150, 140)


@dataclass
class FamilyWorld:
    """A generated world and how it was made."""

    world: World
    family: str
    seed: int
    index: int
    attempts: int


def world_family(world: World) -> str:
    """The family of a generated world, from its name (``slalom_0007`` -> ``slalom``); else ``other``."""
    stem = world.name.rsplit("_", 1)[0]
    return stem if stem in FAMILIES else "other"


def _rng(family: str, seed: int, index: int, attempt: int) -> np.random.Generator:
    return np.random.default_rng([int(seed), FAMILIES.index(family), int(index), int(attempt)])


def _colour(rng, low=30, high=200) -> tuple[int, int, int]:
    return tuple(int(v) for v in rng.integers(low, high, 3))


def _obstacle_colour(rng) -> tuple[int, int, int]:
    """A colour well darker than the default floor (the paper's reading of the images)."""
    base = rng.integers(20, 110, 3)
    base[rng.integers(0, 3)] = rng.integers(90, 190)
    return tuple(int(v) for v in base)


def _wall(x0, y0, x1, y1, height=0.7, colour=WALL_COLOUR) -> Obstacle:
    c = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    length = math.hypot(x1 - x0, y1 - y0)
    return Obstacle(
        shape=Shape.box,
        position=c,
        size=np.array([length + WALL_THICKNESS, WALL_THICKNESS]),
        yaw=math.atan2(y1 - y0, x1 - x0),
        height=height,
        colour=colour,
        stripes=0.0,
    )


def _arena(rng, width: float, length: float) -> list[Obstacle]:
    """Walls around [-width/2, width/2] x [0, length]."""
    h = float(rng.uniform(0.5, 0.9))
    a, b = width / 2, length
    return [_wall(-a, 0, a, 0, h), _wall(a, 0, a, b, h), _wall(a, b, -a, b, h), _wall(-a, b, -a, 0, h)]


def _cylinder(x, y, r, rng, height=None, colour=None) -> Obstacle:
    return Obstacle(
        shape=Shape.cylinder,
        position=np.array([x, y]),
        radius=float(r),
        height=float(height if height is not None else rng.uniform(0.3, 1.2)),
        colour=colour if colour is not None else _obstacle_colour(rng),
        stripes=float(rng.uniform(0.0, 0.4)),
    )


def _box(x, y, sx, sy, yaw, rng, colour=None) -> Obstacle:
    return Obstacle(
        shape=Shape.box,
        position=np.array([x, y]),
        size=np.array([sx, sy]),
        yaw=float(yaw),
        height=float(rng.uniform(0.3, 1.0)),
        colour=colour if colour is not None else _obstacle_colour(rng),
        stripes=float(rng.uniform(0.0, 0.4)),
    )


def _clutter(rng, x0, x1, y0, y1, count, keep_clear) -> list[Obstacle]:
    """`count` cylinders and boxes in [x0, x1] x [y0, y1], away from the points in keep_clear."""
    out = []
    for _ in range(count):
        for _try in range(30):
            x = float(rng.uniform(x0, x1))
            y = float(rng.uniform(y0, y1))
            if all(math.hypot(x - p[0], y - p[1]) > d for p, d in keep_clear):
                break
        else:
            continue
        if rng.random() < 0.55:
            out.append(_cylinder(x, y, rng.uniform(0.05, 0.3), rng))
        else:
            out.append(_box(x, y, rng.uniform(0.1, 0.7), rng.uniform(0.1, 0.5), rng.uniform(0, math.pi), rng))
    return out


def _start_goal(rng, width, length, margin=0.8):
    sx = float(rng.uniform(-width / 2 + 0.6, width / 2 - 0.6))
    gx = float(rng.uniform(-width / 2 + 0.6, width / 2 - 0.6))
    heading = math.pi / 2 + float(rng.uniform(-1.2, 1.2))
    return Pose(x=sx, y=margin, phi=heading), np.array([gx, length - margin])


def _layout(family: str, rng, radius: float, side_margin: float) -> World:
    passage = 2 * (radius + side_margin)  # the narrowest way the footprint may be asked to take
    w = World()
    w.goal_tolerance = 0.3
    if family == "u_turn":
        width, length = float(rng.uniform(2.6, 4.0)), float(rng.uniform(5.0, 8.0))
    else:
        width, length = float(rng.uniform(3.0, 5.0)), float(rng.uniform(6.0, 10.0))
    obstacles = _arena(rng, width, length)
    start, goal = _start_goal(rng, width, length)
    keep = [((start.x, start.y), radius + 0.45), ((goal[0], goal[1]), radius + 0.35)]
    inner = (-width / 2 + 0.2, width / 2 - 0.2)
    if family in ("clutter", "patterned", "camouflage", "lighting"):
        obstacles += _clutter(rng, *inner, 1.5, length - 1.5, int(rng.integers(6, 19)), keep)
    elif family == "slalom":
        rows = int(rng.integers(2, 5))
        ys = np.linspace(1.8, length - 1.8, rows)
        for i, y in enumerate(ys):
            gap = float(rng.uniform(passage, passage + 0.3))
            side = -1 if i % 2 == 0 else 1
            centre = side * float(rng.uniform(0.1, width / 2 - gap / 2 - 0.25))
            post = float(rng.uniform(0.05, 0.1))
            spacing = 2 * post + float(rng.uniform(0.05, min(0.3, 2 * radius - 0.05)))
            x = -width / 2 + post
            while x < width / 2 - post:
                if abs(x - centre) > gap / 2 + post:
                    obstacles.append(_cylinder(x, y, post, rng, height=rng.uniform(0.4, 1.0)))
                x += spacing
    elif family == "doors":
        rows = int(rng.integers(1, 4))
        ys = np.linspace(2.0, length - 2.0, rows) if rows > 1 else [length / 2]
        for y in ys:
            door = float(rng.uniform(passage + 0.005, passage + 0.25))
            centre = float(rng.uniform(-width / 2 + door / 2 + 0.3, width / 2 - door / 2 - 0.3))
            obstacles.append(_wall(-width / 2, y, centre - door / 2 - WALL_THICKNESS / 2, y))
            obstacles.append(_wall(centre + door / 2 + WALL_THICKNESS / 2, y, width / 2, y))
    elif family == "u_turn":
        # a wall along the middle from the start side; around its far end to the goal beside the start
        end = length - float(rng.uniform(1.0, 1.6))
        obstacles.append(_wall(0.0, 0.0, 0.0, end))
        start = Pose(x=-width / 4, y=0.8, phi=math.pi / 2 + float(rng.uniform(-0.6, 0.6)))
        goal = np.array([width / 4, 0.8])
        keep = [((start.x, start.y), radius + 0.45), ((goal[0], goal[1]), radius + 0.35)]
        for x0, x1 in ((-width / 2 + 0.2, -0.3), (0.3, width / 2 - 0.2)):  # a little clutter on each side
            obstacles += _clutter(rng, x0, x1, 1.8, end - 0.5, int(rng.integers(0, 3)), keep)
    elif family == "movers":
        obstacles += _clutter(rng, *inner, 1.5, length - 1.5, int(rng.integers(3, 8)), keep)
        for _ in range(int(rng.integers(2, 5))):
            speed = float(rng.uniform(0.05, 0.3))
            r = float(rng.uniform(0.1, 0.2))
            y = float(rng.uniform(2.0, length - 2.0))
            if rng.random() < 0.6:
                a, b = -width / 2 + r + 0.15, width / 2 - r - 0.15
                if rng.random() < 0.5:
                    a, b = b, a
                o = _cylinder(a, y, r, rng)
                o.motion = Motion(kind=MotionKind.line, to=np.array([b, y]), speed=speed)
            else:
                radius_c = float(rng.uniform(0.4, min(1.2, width / 2 - r - 0.2)))
                cx = float(rng.uniform(-width / 2 + radius_c + r + 0.15, width / 2 - radius_c - r - 0.15))
                o = _cylinder(cx + radius_c, y, r, rng)
                o.motion = Motion(
                    kind=MotionKind.circle,
                    centre=np.array([cx, y]),
                    speed=speed,
                    clockwise=bool(rng.random() < 0.5),
                )
            obstacles.append(o)
    w.start, w.goal = start, goal
    # Floors and light.
    floor = w.floor
    if family == "patterned":
        # the dark tiles below the grey walls in their deepest shade (0.55 x 150 = 82)
        light, dark = int(rng.integers(200, 245)), int(rng.integers(20, 55))
        tint = rng.integers(-15, 16, 3)
        floor.colour = tuple(int(np.clip(light + t, 0, 255)) for t in tint)
        floor.colour2 = tuple(int(np.clip(dark + t, 0, 255)) for t in tint)
        floor.tile = float(rng.uniform(0.2, 0.6))
        for o in obstacles[4:]:
            o.colour = _distinct_colour(rng, (floor.colour, floor.colour2), o.stripes)
    elif family == "camouflage":
        grey = float(rng.uniform(120, 190))
        floor.colour = (int(grey), int(grey), int(grey))
        floor.colour2 = tuple(int(grey - 8) for _ in range(3))
    w.floor = floor
    if family == "camouflage":
        for o in obstacles:  # the walls too: a wall of the floor's grey is invisible, not camouflaged
            o.colour = _same_brightness(rng, float(floor.colour[0]))
            o.stripes = 0.0
    if family == "lighting":
        w.light = LightStyle(
            gain=float(rng.uniform(0.75, 1.2)),
            variation=float(rng.uniform(0.15, 0.35)),
            period=float(rng.uniform(8.0, 25.0)),
            noise=float(rng.uniform(2.0, 6.0)),
        )
    w.obstacles = obstacles
    return w


#: The renderer's shading of obstacles: ambient share (nav.RenderParams.ambient) of the colour at least.
_AMBIENT = 0.55


def _distinct_colour(rng, tiles, stripes: float, apart: float = 30.0) -> tuple[int, int, int]:
    """An obstacle colour that, at every shade the renderer gives it (the colour times
    [ambient (1 - stripes), 1]), differs from each tile colour by more than `apart` in some channel."""
    shades = np.linspace(_AMBIENT * (1.0 - stripes), 1.0, 12)
    tiles = np.asarray(tiles, float)
    colour = _obstacle_colour(rng)
    for _ in range(100):
        c = np.asarray(colour, float)
        if all(np.abs(k * c - t).max() > apart for k in shades for t in tiles):
            break
        colour = _obstacle_colour(rng)
    return colour


def _same_brightness(rng, grey: float) -> tuple[int, int, int]:
    """A saturated colour (b, g, r) whose luma 0.114 b + 0.587 g + 0.299 r equals `grey`."""
    weights = np.array([0.114, 0.587, 0.299])
    for _ in range(50):
        c = rng.uniform(0, 255, 3)
        c = c + (grey - weights @ c)  # shift to the luma
        if (c >= 0).all() and (c <= 255).all() and c.max() - c.min() > 60:
            return tuple(int(round(v)) for v in c)
    return (int(grey), int(grey), int(grey))


def generate_world(
    family: str,
    seed: int,
    index: int,
    *,
    robot_width: float = DEFAULT_ROBOT_WIDTH,
    side_margin: float = 0.03,
    max_attempts: int = 60,
) -> FamilyWorld:
    """World `index` of `family` for `seed`, passable for a robot `robot_width` [m] wide with
    `side_margin` [m] on each side (layouts that are not are drawn again)."""
    if family not in FAMILIES:
        raise ConfigError(f"family: expected one of {list(FAMILIES)}, got '{family}'")
    if not (robot_width > 0 and math.isfinite(robot_width)):
        raise ConfigError(f"robot_width: must be > 0, got {robot_width}")
    radius = robot_width / 2
    for attempt in range(max_attempts):
        w = _layout(family, _rng(family, seed, index, attempt), radius, side_margin)
        if w.clearance(np.array([w.start.x, w.start.y]), 0.0) < radius + 0.1:
            continue
        check = check_passage(w, radius, side_margin)
        if check.passable:
            w.name = f"{family}_{index:04d}"
            w.reference_path_length = check.length
            return FamilyWorld(w, family, seed, index, attempt + 1)
    raise ConfigError(
        f"family: no passable {family} world for seed {seed}, index {index} in {max_attempts} tries"
    )


def generate_family(family: str, count: int, seed: int, **kwargs) -> list[FamilyWorld]:
    """Worlds 0 ... count - 1 of one family."""
    return [generate_world(family, seed, i, **kwargs) for i in range(int(count))]


def generate_worlds(
    count: int, seed: int, families=FAMILIES, folder: str | None = None, *, jobs: int = 1, **kwargs
) -> list[FamilyWorld]:
    """`count` worlds in all, the families taken in turn (world k is number k // len(families) of
    family k % len(families)); written to `folder` as ``FAMILY_NNNN.json`` when given. `jobs`
    worlds are generated at once, on threads (the passability check releases the GIL); each world
    depends on its family, seed and index only, so the worlds are the same for any `jobs`."""
    families = list(families)
    if not families:
        raise ConfigError("families: none given")
    if int(count) < 1:
        raise ConfigError(f"count: must be >= 1, got {count}")
    if int(jobs) < 1:
        raise ConfigError(f"jobs: must be >= 1, got {jobs}")

    def one(k: int) -> FamilyWorld:
        return generate_world(families[k % len(families)], seed, k // len(families), **kwargs)

    if int(jobs) == 1:
        out = [one(k) for k in range(int(count))]
    else:
        with ThreadPoolExecutor(max_workers=int(jobs)) as pool:
            out = list(pool.map(one, range(int(count))))
    if folder:
        os.makedirs(folder, exist_ok=True)
        for fw in out:
            fw.world.save(os.path.join(folder, f"{fw.world.name}.json"))
    return out
