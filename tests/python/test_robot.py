"""harmonav.robot: eq. 24, Algorithm 3 and eq. 25 on hand-worked cases."""

from __future__ import annotations

import math

import pytest

import harmonav
from harmonav import robot
from harmonav.sim import Pose

DEG = math.pi / 180


def test_speed_and_heading():
    s = robot.speed_heading(-0.3, 0.4)
    assert s.speed == pytest.approx(0.5)
    assert s.heading == pytest.approx(math.pi - math.atan(0.4 / 0.3))


@pytest.mark.parametrize(
    "dphi, left, right, action",
    [
        (0.0, 0.4, 0.4, "straight"),
        (-9.9, 0.4, 0.4, "straight"),
        (30, 0.0, 0.4, "turn_left"),
        (89, 0.0, 0.4, "turn_left"),
        (-60, 0.4, 0.0, "turn_right"),
        (135, -0.2, 0.2, "spin_left"),
        (-91, 0.2, -0.2, "spin_right"),
        (350, 0.4, 0.4, "straight"),
    ],
)
def test_algorithm_3(dphi, left, right, action):
    w = robot.wheel_speeds(0.4, dphi * DEG, robot.WheelParams(max_wheel_speed=1.0))
    assert (w.left, w.right, w.action.name) == (pytest.approx(left), pytest.approx(right), action)


def test_wheel_limits_and_the_other_readings_beyond_ninety():
    assert robot.wheel_speeds(2.0, 0.0, robot.WheelParams(max_wheel_speed=0.5)).left == 0.5
    stop = robot.WheelParams(beyond=robot.BeyondNinety.stop)
    assert robot.wheel_speeds(0.4, 100 * DEG, stop).action == robot.WheelAction.stop
    pivot = robot.WheelParams(beyond=robot.BeyondNinety.pivot)
    assert robot.wheel_speeds(0.4, 100 * DEG, pivot).action == robot.WheelAction.turn_left
    with pytest.raises(harmonav.ConfigError, match="wheel_base"):
        robot.WheelParams(wheel_base=0.0)


def test_published_odometry_by_hand():
    o = robot.Odometry(
        robot.OdometryParams(formula=robot.OdometryFormula.published), Pose(x=1.0, y=2.0, phi=0.0)
    )
    o.update(1, 3)  # delta = (1 - 3) * 10 deg = -20 deg; x += 4 cos(-20 deg)
    assert o.pose.phi == pytest.approx(-20 * DEG)
    assert o.pose.x == pytest.approx(1 + 4 * math.cos(20 * DEG))
    assert o.pose.y == pytest.approx(2 - 4 * math.sin(20 * DEG))


def test_general_odometry_and_quantised_encoders():
    params = robot.OdometryParams(wheel_radius=0.05, wheel_base=0.3, pulses_per_turn=4)
    d = params.distance_per_pulse
    assert d == pytest.approx(2 * math.pi * 0.05 / 4)
    enc = robot.SimulatedEncoders(d)
    o = robot.Odometry(params)
    # the rim travels 2.5 pulses straight: the encoders count 2
    dl, dr = enc.advance(2.5 * d, 2.5 * d)
    assert (dl, dr) == (2.0, 2.0)
    o.update(dl, dr)
    assert o.pose.x == pytest.approx(2 * d)
    # a turn in place by 2 pulses each way: heading + 4 d / b, no displacement
    dl, dr = enc.advance(-2 * d, 2 * d)
    o.update(dl, dr)
    assert o.pose.phi == pytest.approx(4 * d / 0.3)
    assert o.pose.x == pytest.approx(2 * d)
