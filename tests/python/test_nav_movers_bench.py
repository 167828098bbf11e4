"""bench/nav/bench_movers.py tells collisions apart: driving, backing or standing, the obstacle
hit in view at the last look or not, where it stood relative to the robot."""

from __future__ import annotations

import importlib.util
import math

import numpy as np
from conftest import ROOT

from harmonav import nav
from harmonav.sim import Pose


def _bench():
    spec = importlib.util.spec_from_file_location("bench_movers", ROOT / "bench" / "nav" / "bench_movers.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _corridor(mover_from, mover_to, speed):
    w = nav.World(name="corridor", start=Pose(x=0.0, y=0.0, phi=math.pi / 2), goal=np.array([0.0, 4.0]))
    w.obstacles = [
        nav.Obstacle(
            shape=nav.Shape.cylinder,
            position=np.array(mover_from),
            radius=0.15,
            motion=nav.Motion(kind=nav.MotionKind.line, to=np.array(mover_to), speed=speed),
        )
    ]
    return w


def _run(world, enabled):
    cfg = nav.default_config(robot_width=0.43)
    cfg.movers.enabled = enabled
    return nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()


def test_a_mover_coming_head_on_is_driven_into_in_view_without_the_watch():
    bench = _bench()
    w = _corridor([0.0, 3.2], [0.0, 0.5], 0.1)
    c = bench.classify(w, _run(w, enabled=False))
    assert c["outcome"] == "collision", c["message"]
    assert c["kind"] == "driving" and c["in_view"] and c["toward"] and c["moving"]
    assert abs(c["bearing"]) < 90 and c["drive"] > 0 and c["mover_speed"] == 0.1
    assert c["last_action"] == "track"


def test_a_run_without_a_collision_has_no_kind():
    bench = _bench()
    w = _corridor([1.5, 3.0], [1.5, 3.5], 0.05)  # beside the way, never in it
    c = bench.classify(w, _run(w, enabled=True))
    assert c["outcome"] == "reached_goal", c["message"]
    assert "kind" not in c
