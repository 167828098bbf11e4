"""The navigation loop's safety stops and its look time, seen from outside: the loop driven call by
call (nav.SteppedPilot on a nav.SimulatedPlatform, the platform of Navigator.run), the answers
to its calls changed where a test disturbs the robot, and the NavResult it gives."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harmonav import nav, robot
from harmonav.sim import Pose

Kind = nav.PlatformCall.Kind
SPINS = (robot.WheelAction.spin_left, robot.WheelAction.spin_right)


def open_world():
    """A start, a goal 3.5 m ahead and one cylinder beside the way."""
    w = nav.World(name="open", start=Pose(x=0.0, y=0.0, phi=math.pi / 2), goal=np.array([0.2, 3.5]))
    w.obstacles = [nav.Obstacle(shape=nav.Shape.cylinder, position=np.array([0.1, 1.7]), radius=0.2)]
    return w


def config(**track):
    cfg = nav.default_config(robot_width=0.35, feedback="true_pose")
    cfg.loop.time_limit = 120.0
    for k, v in track.items():
        setattr(cfg.track, k, v)
    return cfg


class Stepped:
    """The loop on a simulated platform, one call at a time. `shove(call, n)` may return an offset
    (dx, dy) [m] for the n-th tracking drive (from 1): from that drive's answer on, the loop is told
    that the robot stands that much off where the platform has it (the robot was pushed)."""

    def __init__(self, world, cfg, shove=None):
        self.camera = nav.default_camera()
        self.platform = nav.SimulatedPlatform(world, self.camera, cfg)
        self.offset = np.zeros(2)
        self.calls = []  # (kind, duration, wheels action or None, shoved)
        self.shoved_at = None  # index in calls of the shoved drive
        stepped = nav.SteppedPilot(nav.default_controllers(), self.camera, cfg, world, initial=self._state())
        drives = 0
        try:
            while True:
                call = stepped.next_call(timeout=60)
                if call.kind == Kind.finished:
                    break
                shoved = False
                if call.kind == Kind.capture:
                    frame, outcome, message = self.platform.capture()
                    answer = self._state(ok=frame is not None, frame=frame, outcome=outcome, message=message)
                elif call.kind == Kind.drive:
                    d = self.platform.drive(call.wheels, call.duration)
                    if call.wheels.action not in SPINS:
                        drives += 1
                        push = shove(call, drives) if shove is not None and self.shoved_at is None else None
                        if push is not None:
                            self.offset = np.asarray(push, dtype=float)
                            self.shoved_at = len(self.calls)
                            shoved = True
                    answer = self._state(
                        ok=d.ok, outcome=d.outcome, message=d.message, dp_left=d.dp_left, dp_right=d.dp_right
                    )
                else:
                    self.platform.wait(call.duration)
                    answer = self._state()
                action = call.wheels.action if call.kind == Kind.drive else None
                self.calls.append((call.kind, call.duration, action, shoved))
                stepped.answer(answer)
            self.result = stepped.result()
        finally:
            stepped.close()

    def _state(self, **kw):
        p = self.platform
        pose = p.pose
        told = Pose(x=pose.x + self.offset[0], y=pose.y + self.offset[1], phi=pose.phi)
        return nav.CallAnswer(
            time=p.time,
            pose=told,
            clearance=p.clearance,
            path_length=p.path_length,
            min_clearance=p.min_clearance,
            collided_with=p.collided_with,
            **kw,
        )

    def after_shove(self):
        """The kinds of the calls after the shoved drive."""
        return [c[0] for c in self.calls[self.shoved_at + 1 :]]


def _at_tenth(offset):
    """A shove by `offset` (dx, dy) [m] at the tenth tracking drive: in the first tracked part,
    where the robot heads about +y (its left is -x)."""

    def shove(call, n):
        return offset if n == 10 else None

    return shove


def test_the_loop_driven_call_by_call_is_the_run():
    cfg = config()
    direct = nav.Navigator(open_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
    stepped = Stepped(open_world(), cfg).result
    assert direct.outcome == stepped.outcome == nav.Outcome.reached_goal, (direct.message, stepped.message)
    np.testing.assert_array_equal(direct.steps["x"], stepped.steps["x"])
    assert direct.tracking_aborts == stepped.tracking_aborts == 0
    assert direct.guard_stops == stepped.guard_stops


@pytest.mark.parametrize("corridor", [0.1, 0.0])
def test_leaving_the_corridor_ends_the_tracking_and_the_robot_looks_again(corridor):
    """Pushed 0.15 m sideways: off the planned path by more than the corridor (0.1 m); the
    tracking-error abort off. With the corridor on, the next step is not driven: the loop counts a
    tracking abort and looks (a capture); with it off (0), it drives on."""
    cfg = config(corridor=corridor, max_tracking_error=0.0)
    run = Stepped(open_world(), cfg, shove=_at_tenth((-0.15, 0.0)))
    assert run.shoved_at is not None
    after = run.after_shove()
    first_capture = after.index(Kind.capture) if Kind.capture in after else len(after)
    if corridor > 0:
        assert run.result.tracking_aborts == 1, run.result.message
        assert first_capture <= 3, after[:10]  # the rest of the step's pieces, then the look
    else:
        assert run.result.tracking_aborts == 0, run.result.message
        assert first_capture > 20, after[:30]  # the tracked part goes on


@pytest.mark.parametrize("max_error", [0.2, 0.0])
def test_leaving_the_reference_ends_the_tracking(max_error):
    """Pushed 0.3 m ahead: 0.3 m from the reference, more than max_tracking_error (0.2 m); the
    corridor abort off. With it on the loop aborts the tracking and looks; off (0), it drives on."""
    cfg = config(max_tracking_error=max_error, corridor=0.0)
    run = Stepped(open_world(), cfg, shove=_at_tenth((0.0, 0.3)))
    after = run.after_shove()
    first_capture = after.index(Kind.capture) if Kind.capture in after else len(after)
    if max_error > 0:
        assert run.result.tracking_aborts == 1, run.result.message
        assert first_capture <= 3, after[:10]
    else:
        assert run.result.tracking_aborts == 0, run.result.message
        assert first_capture > 20, after[:30]


def test_no_tracked_step_is_farther_from_its_reference_than_max_tracking_error():
    """The two aborts bound what the log can hold: a reference faster than the wheels (0.5 m/s
    against servos of 0.18 m/s) leaves the robot behind at every look; no recorded tracking step
    is farther than max_tracking_error from its reference, and with the abort off they are."""
    errors = {}
    for max_error in (0.2, 0.0):
        cfg = config(max_tracking_error=max_error, corridor=0.0)
        cfg.loop.auto_speed = False
        cfg.loop.speed = 0.5
        cfg.loop.time_limit = 40.0
        r = nav.Navigator(open_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
        s = r.steps
        tracking = s["tracking"] > 0
        errors[max_error] = (
            np.hypot(s["r_x"] - s["x_est"], s["r_y"] - s["y_est"])[tracking].max(),
            r.tracking_aborts,
        )
    assert errors[0.2][1] >= 3 and errors[0.2][0] <= 0.2 + 1e-12, errors
    assert errors[0.0][1] == 0 and errors[0.0][0] > 0.3, errors


def test_the_guard_refuses_steps_nearer_than_its_margin_and_counts_them():
    """The planner keeps 0.08 m beyond the robot's radius from mapped obstacles; a guard asked to
    keep 0.3 m refuses the steps that pass the cylinder nearer than that (guard_stops), and the
    robot stays farther from it than the unguarded run goes."""
    runs = {}
    for enabled in (True, False):
        cfg = config()
        cfg.guard.enabled = enabled
        cfg.guard.margin = 0.3
        cfg.guard.min_margin = 0.3
        runs[enabled] = nav.Navigator(
            open_world(), nav.default_controllers(), nav.default_camera(), cfg
        ).run()
    guarded, free = runs[True], runs[False]
    assert free.guard_stops == 0 and free.outcome == nav.Outcome.reached_goal, free.message
    assert free.min_clearance < 0.2
    assert guarded.guard_stops >= 1, guarded.message
    assert guarded.min_clearance > 0.3 - 0.05, (guarded.min_clearance, guarded.message)


def test_each_look_stands_for_look_time():
    """look_time [s] passes standing after every frame: a wait of look_time after each capture, and
    in a static world the same run, each look look_time later."""
    cfg = config()
    cfg.look.look_time = 0.5
    run = Stepped(open_world(), cfg)
    kinds = [c[0] for c in run.calls]
    captures = [i for i, k in enumerate(kinds) if k == Kind.capture]
    assert len(captures) == run.result.looks >= 3
    for i in captures:
        assert kinds[i + 1] == Kind.wait and run.calls[i + 1][1] == pytest.approx(0.5)
    assert kinds.count(Kind.wait) == len(captures)
    cfg.look.look_time = 0.0
    quick = Stepped(open_world(), cfg)
    assert Kind.wait not in [c[0] for c in quick.calls]
    slow, fast = run.result, quick.result
    np.testing.assert_array_equal(slow.steps["x"], fast.steps["x"])
    assert slow.time == pytest.approx(fast.time + 0.5 * fast.looks, abs=1e-9)
    looks = fast.steps["look"]
    np.testing.assert_allclose(slow.steps["t"] - fast.steps["t"], 0.5 * looks, atol=1e-9)
