"""Wheel speeds from the controllers' outputs (eq. 24, Algorithm 3) and encoder odometry (eq. 25)."""

from ._core.robot import (
    BeyondNinety,
    BodyVelocity,
    EncoderParams,
    Encoders,
    Odometry,
    OdometryFormula,
    OdometryParams,
    SpeedHeading,
    WheelAction,
    WheelParams,
    WheelSpeeds,
    body_velocity,
    speed_heading,
    wheel_speeds,
    wrap_angle,
)

__all__ = [
    "BeyondNinety",
    "BodyVelocity",
    "Encoders",
    "EncoderParams",
    "Odometry",
    "OdometryFormula",
    "OdometryParams",
    "SpeedHeading",
    "WheelAction",
    "WheelParams",
    "WheelSpeeds",
    "body_velocity",
    "speed_heading",
    "wheel_speeds",
    "wrap_angle",
]
