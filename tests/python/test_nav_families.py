"""The world families, the floor models on them, and the stops that name what blocks the goal."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harmonav import ConfigError, nav
from harmonav.nav.families import FAMILIES, _distinct_colour, generate_world
from harmonav.sim import Pose
from harmonav.vision import FloorAppearance, FloorAppearanceParams

#: A seed for the tests only (figures are quoted on fresh seeds, docs/benchmarks.md).
SEED = 2718
#: Per family, a world of SEED that the defaults navigate (each run takes well under a second).
WORLD_OF = {
    "clutter": 0,
    "slalom": 0,
    "doors": 0,
    "u_turn": 0,
    "movers": 5,  # world 0 of SEED: a mover now meets the robot from outside the view (docs/navigation.md)
    "patterned": 0,
    "camouflage": 0,
    "lighting": 0,
}


def run(world, floor_model=None, **loop):
    cfg = nav.default_config(robot_width=0.43)
    if floor_model is not None:
        look = cfg.look
        look.floor_model = nav.FloorModel.__members__[floor_model]
        cfg.look = look
    for k, v in loop.items():
        setattr(cfg.plan if k == "no_path_timeout" else cfg.loop, k, v)
    return nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()


@pytest.mark.parametrize("family", FAMILIES)
def test_a_short_navigation_of_every_family_reaches_the_goal(family):
    world = generate_world(family, SEED, WORLD_OF[family]).world
    r = run(world)
    assert r.outcome == nav.Outcome.reached_goal, f"{world.name}: {r.outcome.name}: {r.message}"
    assert r.min_clearance > 0


def test_the_default_floor_model_reads_a_checkered_floor_that_algorithm2_reads_as_obstacles():
    world = generate_world("patterned", SEED, WORLD_OF["patterned"]).world
    assert nav.LookParams().floor_model == nav.FloorModel.auto
    for model in ("algorithm2", "both"):  # the dark tiles are obstacles to Algorithm 2: never reached
        r = run(world, model, time_limit=60.0)
        assert r.outcome != nav.Outcome.reached_goal, model
    r = run(world, "auto")
    assert r.outcome == nav.Outcome.reached_goal, r.message


def checkered_floor_under_a_grey_wall(h=120, w=160, tile=12):
    img = np.zeros((h, w, 3), np.uint8)
    checker = ((np.arange(h)[:, None] // tile + np.arange(w)[None, :] // tile) % 2).astype(bool)
    img[checker] = (230, 230, 230)
    img[~checker] = (25, 25, 25)
    img[: h // 3] = (128, 128, 128)  # a wall of the grey that the tiles' blurred borders pass through
    return img


def test_tile_borders_read_as_floor_and_a_wall_of_their_mixed_grey_does_not():
    img = checkered_floor_under_a_grey_wall()
    h = img.shape[0]
    model = FloorAppearance()
    model.learn(img)
    binary = model.classify(img)
    assert (binary[h // 3 + 8 :] == 255).all()  # the whole floor, borders between the tiles included
    assert (binary[: h // 3 - 4] == 0).all()  # the wall
    # learned from every pixel (borders too), the wall's grey is floor
    every = FloorAppearance(FloorAppearanceParams(edge_threshold=0))
    every.learn(img)
    assert (every.classify(img)[: h // 3 - 4] == 255).mean() > 0.5
    # without reading edges between floor as floor, the borders are obstacles
    no_gap = FloorAppearance(FloorAppearanceParams(edge_gap=0))
    no_gap.learn(img)
    assert (no_gap.classify(img)[h // 3 + 8 :] == 0).any()


def dark_checkered_floor_under_a_wall_in_shade(h=120, w=160, tile=12, seed=0):
    """Tiles of a patterned world (BGR, as rendered in front of the robot) under a uniform wall of
    the walls' grey in its shade: 0.55 x (150, 150, 140), about 20 levels brighter than the dark
    tile and a little greener."""
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w, 3), float)
    checker = ((np.arange(h)[:, None] // tile + np.arange(w)[None, :] // tile) % 2).astype(bool)
    img[checker] = (245, 238, 248)
    img[~checker] = (61, 54, 64)  # a patterned world's tiles as rendered in front of the robot
    img += rng.normal(0.0, 3.5, (h, w, 1))  # the renderer's grain: brightness, not hue
    img[: h // 3] = (83, 83, 77)
    return np.clip(img, 0, 255).astype(np.uint8)


def test_a_grey_wall_in_shade_is_not_read_as_a_near_grey_dark_tile():
    # Three patterned worlds of fresh seeds ended in a collision with the arena's wall: in shade it
    # lay one chroma bin of 32 from the dark tile, within the neighbourhood read as floor.
    img = dark_checkered_floor_under_a_wall_in_shade()
    h = img.shape[0]

    def read(**params):
        model = FloorAppearance(FloorAppearanceParams(**params))
        model.learn(img)
        return model.classify(img) == 255

    assert FloorAppearanceParams().chroma_bins == 48
    floor = read()
    assert floor[h // 3 + 8 :].mean() > 0.97
    assert floor[: h // 3 - 4].mean() < 0.01
    coarse = read(chroma_bins=32)
    assert coarse[: h // 3 - 4].mean() > 0.5  # what it was
    assert coarse[h // 3 + 8 :].mean() > 0.97


def checkered_room_with_a_grey_wall(tile=0.3):
    """Black and white tiles, the robot at y = 0.8 looking up, a wall of the walls' grey at y = 4.2."""
    w = nav.World(name="checker", start=Pose(x=0.0, y=0.8, phi=math.pi / 2), goal=np.array([0.0, 3.5]))
    floor = w.floor
    floor.colour, floor.colour2, floor.tile = (232, 228, 236), (34, 30, 38), tile
    w.floor = floor
    wall = nav.Obstacle(
        shape=nav.Shape.box,
        position=np.array([0.0, 4.2]),
        size=np.array([6.0, 0.1]),
        height=0.7,
        colour=(150, 150, 140),  # families.WALL_COLOUR: between the tiles, where their blur passes
    )
    bare = nav.World(name="bare", start=w.start, goal=w.goal)
    bare.floor = floor
    w.obstacles = [wall]
    return w, bare


def test_far_checkered_floor_reads_as_floor_and_a_wall_of_the_tiles_mixed_grey_does_not():
    # Far tiles span few pixels: the blur mixes them into colours that are no tile's (they were
    # read as obstacle, mapped as false occupancy, and walled the robot off); the top sharp_rows
    # of the image are read by their unblurred colour as well.
    cam = nav.default_camera()
    w, bare = checkered_room_with_a_grey_wall()
    r = nav.Renderer(cam)
    img = r.render(w, w.start)
    wall = np.abs(img.astype(int) - r.render(bare, w.start).astype(int)).max(axis=2) > 0
    h, wd = img.shape[:2]
    u, v = np.meshgrid(np.arange(wd) + 0.5, np.arange(h) + 0.5)
    xy = cam.image_to_floor_many(np.asfortranarray(np.stack([u.ravel(), v.ravel()], 1)))
    dist = np.hypot(xy[:, 0], xy[:, 1]).reshape(h, wd)
    far = ~wall & (dist > 1.8) & (dist < 3.2)  # NaN (above the horizon) compares False
    assert far.sum() > 1000 and wall.sum() > 1000

    def read(**params):
        model = FloorAppearance(FloorAppearanceParams(**params))
        model.learn(img)
        return model.classify(img) == 255

    assert FloorAppearanceParams().sharp_rows == pytest.approx(0.3)
    floor = read()
    assert floor[far].mean() > 0.97
    assert floor[wall].mean() < 0.01
    blurred_only = read(sharp_rows=0.0)
    assert blurred_only[far].mean() < 0.9  # what it was
    assert blurred_only[wall].mean() < 0.01
    # the near floor is read as before: the rule changes only the top rows
    near = np.zeros_like(floor)
    near[round(0.3 * h) + 8 :] = True  # below the median and edge_gap reach of the rule
    assert (floor[near] == blurred_only[near]).all()


def test_looks_from_one_tile_do_not_forget_the_other_tiles():
    # Looks from one place with one tile in the reference region (0.1 s apart while tracking)
    # weighed the other tile down by 0.7 a look until it read as obstacle, and the robot was
    # walled off by the floor it stood beside; a colour learned with min_share keeps it.
    img = checkered_floor_under_a_grey_wall()
    one_tile = np.full_like(img, 230)
    model = FloorAppearance()
    model.learn(img)
    for _ in range(30):
        model.learn(one_tile, None, True)
    binary = model.classify(img)
    h = img.shape[0]
    assert (binary[h // 3 + 8 :] == 255).all()  # the dark tiles too
    assert (binary[: h // 3 - 4] == 0).all()  # the wall still not


def test_obstacles_of_patterned_and_camouflage_worlds_keep_a_colour_the_floor_does_not_have():
    for i in range(4):
        w = generate_world("patterned", SEED, i).world
        tiles = np.array([w.floor.colour, w.floor.colour2], float)
        for o in w.obstacles:
            for k in np.linspace(0.55 * (1 - o.stripes), 1.0, 12):
                assert all(np.abs(k * np.array(o.colour) - t).max() > 30 for t in tiles), (w.name, o.colour)
        w = generate_world("camouflage", SEED, i).world
        grey = np.array(w.floor.colour, float)
        for o in w.obstacles:  # walls included: as bright as the floor, another hue
            c = np.array(o.colour, float)
            assert c.max() - c.min() > 60 or np.abs(c - grey).max() > 30, (w.name, o.colour)
    rng = np.random.default_rng(0)
    tiles = ((230, 230, 230), (30, 30, 30))
    assert all(
        np.abs(np.array(_distinct_colour(rng, tiles, 0.0)) - np.array(t)).max() > 30
        for t in tiles
        for _ in range(20)
    )


def arena(goal, walls=()):
    """A 3 m x 6 m room, the robot at its bottom looking up, more walls inside."""
    w = nav.World(name="room", start=Pose(x=0.0, y=0.8, phi=math.pi / 2), goal=np.array(goal))
    w.goal_tolerance = 0.3

    def wall(x0, y0, x1, y1):
        return nav.Obstacle(
            shape=nav.Shape.box,
            position=np.array([(x0 + x1) / 2, (y0 + y1) / 2]),
            size=np.array([math.hypot(x1 - x0, y1 - y0) + 0.1, 0.1]),
            yaw=math.atan2(y1 - y0, x1 - x0),
            height=0.7,
            colour=(60, 60, 140),
        )

    w.obstacles = [wall(-1.5, 0, 1.5, 0), wall(1.5, 0, 1.5, 6), wall(1.5, 6, -1.5, 6), wall(-1.5, 6, -1.5, 0)]
    w.obstacles += [wall(*xy) for xy in walls]
    return w


def test_a_goal_inside_an_obstacle_is_reported_as_such():
    w = arena([0.0, 4.0])
    w.obstacles += [
        nav.Obstacle(
            shape=nav.Shape.box,
            position=np.array([0.0, 4.0]),
            size=np.array([1.0, 1.0]),
            height=0.6,
            colour=(40, 120, 60),
        )
    ]
    r = run(w, no_path_timeout=6.0)
    assert r.outcome == nav.Outcome.no_path, r.message
    assert "the goal lies in an obstacle" in r.message and "walled off" not in r.message
    assert r.min_clearance > 0


def test_a_goal_walled_off_from_the_start_is_reported_as_such():
    w = arena([0.0, 4.5], walls=[(-1.5, 3.0, 1.5, 3.0)])  # a wall across the whole room
    r = run(w, no_path_timeout=6.0)
    assert r.outcome == nav.Outcome.no_path, r.message
    assert "the goal is walled off from the robot" in r.message and "lies in an obstacle" not in r.message
    assert r.min_clearance > 0


def test_floor_before_a_foot_too_far_to_map_is_not_mapped_free_either():
    """With feet mapped only up to 2 m, the floor just before a foot farther than that was mapped
    as seen free; the foot, mapped there once the robot came nearer, read as something that moved
    in, and the robot gave way to a wall until the livelock stop. The floor near a foot beyond
    `occupied_range` is left unknown (floor_map.cpp, kFarFootGap)."""
    world = generate_world("slalom", SEED, WORLD_OF["slalom"]).world
    cfg = nav.default_config(robot_width=0.43)
    cfg.map.occupied_range = 2.0
    r = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message


def test_worlds_generated_on_threads_are_those_generated_one_after_the_other(tmp_path):
    from harmonav.nav.families import generate_worlds

    one = generate_worlds(12, 4711, folder=str(tmp_path / "one"), jobs=1)
    two = generate_worlds(12, 4711, folder=str(tmp_path / "two"), jobs=2)
    assert [fw.world.name for fw in two] == [fw.world.name for fw in one]
    assert [nav.world_to_json(fw.world) for fw in two] == [nav.world_to_json(fw.world) for fw in one]
    assert sorted(p.name for p in (tmp_path / "two").iterdir()) == sorted(
        p.name for p in (tmp_path / "one").iterdir()
    )
    with pytest.raises(ConfigError, match="jobs"):
        generate_worlds(2, 4711, jobs=0)
