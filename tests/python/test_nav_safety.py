"""Safety that does not depend on the controllers: a deliberately poor pair, whose x controller
pulls the robot steadily to one side, never drives into a static obstacle with the guard on, while
the same pair collides in most of the same runs with the guard off (so the pair is poor
enough for the test to fail). At the paper's 1 s sampling and at 0.1 s."""

from __future__ import annotations

import numpy as np
import pytest

from harmonav import control, nav, presets

WORLDS = ("environment_1", "environment_2", "barn:200")


def poor_pair(bias: float) -> control.ControllerPair:
    """The preset pair without adaptation, the x controller's singletons shifted by `bias` [m/s]."""
    y = presets.axis_controller(adaptation_gain=0.0)
    x0 = presets.axis_controller(adaptation_gain=0.0)
    x = x0.with_singletons(np.asarray(x0.fuzzy.singletons) + bias)
    return control.ControllerPair(x=x, y=y)


def world(name: str) -> nav.World:
    return nav.barn_world(int(name[5:])) if name.startswith("barn:") else nav.example_world(name)


def run(pair, name: str, dt: float, guard: bool) -> nav.NavResult:
    cfg = nav.default_config(robot_width=0.4, controllers=pair)
    cfg.loop.dt = dt
    cfg.guard.enabled = guard
    return nav.Navigator(world(name), pair, nav.default_camera(), cfg).run()


@pytest.mark.parametrize("bias", [0.1, -0.25])
def test_a_deliberately_poor_pair_never_collides_with_the_guard_on(bias):
    pair = poor_pair(bias)
    guarded, unguarded = [], []
    for name in WORLDS:
        for dt in (0.1, 1.0):
            g = run(pair, name, dt, guard=True)
            # Environment II has a moving obstacle: what is asked here is never a static obstacle
            # (the movers' own measure is `bench worlds --family movers`).
            static = g.outcome == nav.Outcome.collision and not g.collision_moving
            assert not static, (name, dt, g.message)
            guarded.append(g)
            unguarded.append(run(pair, name, dt, guard=False).outcome)
    # Without the guard the same pair collides in most of these runs: it is poor, and the guard
    # is what keeps it off the obstacles (refused steps, or steps replaced by path following).
    assert sum(o == nav.Outcome.collision for o in unguarded) >= len(unguarded) // 2, unguarded
    assert sum(g.guard_stops + g.guard_fallbacks for g in guarded) > 0


def test_the_guard_falls_back_on_path_following_where_the_pair_would_touch():
    """With the fallback, refused steps are replaced by the controller-free path-following step:
    at the paper's 1 s sampling the poor pair reaches the goal of a BARN world where, with the
    fallback off, it stands refused until it stops."""
    pair = poor_pair(0.1)
    outcomes = {}
    for fallback in (True, False):
        cfg = nav.default_config(robot_width=0.4, controllers=pair)
        cfg.loop.dt = 1.0
        cfg.guard.fallback = fallback
        # The scene was found with the far floor read blurred; the far-floor rule changes where the
        # robot is held (it then ends 3.7 m further on, in a livelock stop either way).
        cfg.look.appearance.sharp_rows = 0.0
        r = nav.Navigator(world("barn:200"), pair, nav.default_camera(), cfg).run()
        assert r.outcome != nav.Outcome.collision, (fallback, r.message)  # BARN: static obstacles only
        assert (r.guard_fallbacks > 0) == fallback
        outcomes[fallback] = r.outcome
    assert outcomes[True] == nav.Outcome.reached_goal
    assert outcomes[False] != nav.Outcome.reached_goal


def test_a_robot_the_guard_holds_at_a_door_jamb_backs_off_and_gets_through():
    """Just past a door, within the guard's margin of its jamb, every step toward the path came
    nearer the jamb and was refused: the robot turned to look, turned back, and stopped as a
    livelock. Backing away from the jamb first (guard.back_off) gets it through."""
    from harmonav.nav import families

    w = families.generate_world("doors", 777001, 1, robot_width=0.43).world
    outcomes = {}
    for back_off in (0.06, 0.0):
        cfg = nav.default_config(robot_width=0.43)
        cfg.guard.back_off = back_off
        cfg.movers.enabled = False  # a static world: the watch's sooner looks change where the robot stands
        cfg.look.appearance.sharp_rows = 0.0  # as found; with the far-floor rule no look stands at the jamb
        cfg.track.look_before_narrow = 0.0  # as found; looking at the door from near first, neither is held
        r = nav.Navigator(w, nav.default_controllers(), nav.default_camera(), cfg).run()
        assert r.outcome != nav.Outcome.collision, (back_off, r.message)
        outcomes[back_off] = (r.outcome, r.message)
    assert outcomes[0.06][0] == nav.Outcome.reached_goal, outcomes
    assert outcomes[0.0][0] == nav.Outcome.no_path and "livelock" in outcomes[0.0][1], outcomes


def test_livelock_marks_that_wall_the_goal_off_are_lifted():
    """Held by the guard off a door's jamb, the robot had a livelock and the cell it kept trying to
    reach, in the door, was blocked; it backed off and came to the door's middle, but the mark now
    walled the goal off, and after 20 s of scanning it stopped ("walled off"). Lifting the marks of
    livelocks once they wall the goal off gets it through the door."""
    from harmonav.nav import families

    w = families.generate_world("doors", 4245, 15, robot_width=0.43).world
    outcomes = {}
    for lift in (True, False):
        cfg = nav.default_config(robot_width=0.43)
        cfg.loop.lift_livelock_marks = lift
        r = nav.Navigator(w, nav.default_controllers(), nav.default_camera(), cfg).run()
        assert r.outcome != nav.Outcome.collision, (lift, r.message)
        outcomes[lift] = (r.outcome, r.livelocks, r.message)
    assert outcomes[True][0] == nav.Outcome.reached_goal, outcomes
    assert outcomes[True][1] >= 1, outcomes  # a livelock was marked and lifted
    assert outcomes[False][0] == nav.Outcome.no_path and "walled off" in outcomes[False][2], outcomes


def test_refusals_before_the_robot_has_moved_count_as_a_stall():
    """On a patterned floor the robot stood 2 mm outside the guard's margin of an obstacle. Each
    look's first step stood (r_m' = 0) and its second, turning toward the path, came 4 mm nearer and
    was refused. Only a refused first step counted as a stall, so the robot neither turned nor
    backed off: 37 guard stops on one spot, then a livelock stop. Three looks in a row refused
    before the robot moved are a stall: it turns and looks elsewhere, and gets on."""
    from harmonav.nav import families

    w = families.generate_world("patterned", 4244, 0, robot_width=0.43).world
    cfg = nav.default_config(robot_width=0.43)
    r = nav.Navigator(w, nav.default_controllers(), nav.default_camera(), cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message


def test_an_obstacle_the_robot_comes_up_to_is_not_learned_as_floor():
    """A dark striped box filled the appearance model's reference region as the 0.3 m robot came
    up to it on a checkered floor; its stripes read as floor by their neighbouring colours (the dark
    tiles), were learned, and look after look the whole box read as floor: the robot drove into
    it. Learning only floor the map holds seen free (look.learn_seen_floor) keeps the box an
    obstacle."""
    from harmonav.nav import families

    w = families.generate_world("patterned", 63211, 2, robot_width=0.3).world
    outcomes = {}
    for learn_seen_floor in (True, False):
        cfg = nav.default_config(robot_width=0.3)
        cfg.look.learn_seen_floor = learn_seen_floor
        cfg.map.patterned_foot_pixels = 2  # as found; with three the robot comes up to the box elsewhere
        outcomes[learn_seen_floor] = nav.Navigator(
            w, nav.default_controllers(), nav.default_camera(), cfg
        ).run()
    assert outcomes[True].outcome != nav.Outcome.collision, outcomes[True].message
    assert outcomes[False].outcome == nav.Outcome.collision, outcomes[False].message  # the test can fail


def test_the_robot_looks_at_a_narrow_door_from_near_before_going_through():
    """Tracking whole paths (track.fraction 1.0), the robot went through a door 3 cm a side wider
    than its footprint on the jamb's feet mapped 2 m away and 14 s of odometry drift, with the
    guard's margin shrunk to the passage's: it touched the jamb. Ending the tracked part before the
    narrow passage (track.look_before_narrow) makes it look from near first."""
    from harmonav.nav import families

    w = families.generate_world("doors", 63211, 5, robot_width=0.43).world
    outcomes = {}
    for before in (0.4, 0.0):
        cfg = nav.default_config(robot_width=0.43)
        cfg.track.fraction = 1.0
        cfg.track.look_before_narrow = before
        outcomes[before] = nav.Navigator(w, nav.default_controllers(), nav.default_camera(), cfg).run()
    assert outcomes[0.4].outcome == nav.Outcome.reached_goal, outcomes[0.4].message
    assert outcomes[0.0].outcome == nav.Outcome.collision, outcomes[0.0].message  # the test can fail
