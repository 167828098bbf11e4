"""The robot: its serial link to the base (pyserial, the wire protocol of docs/protocol.md);
wheel speeds from the controllers' outputs (eq. 24, Algorithm 3) and encoder odometry (eq. 25).

``Encoders`` is a reading of the base's encoders over the link; ``SimulatedEncoders``
the simulator's pulse counters (``harmonav._core.robot.Encoders``).
"""

from ._core.robot import (
    BeyondNinety,
    BodyVelocity,
    EncoderParams,
    Odometry,
    OdometryFormula,
    OdometryParams,
    ServoCalibration,
    SpeedHeading,
    WheelAction,
    WheelParams,
    WheelSpeeds,
    body_velocity,
    speed_heading,
    wheel_speeds,
    wrap_angle,
)
from ._core.robot import Encoders as SimulatedEncoders
from ._robot_link import (
    BaseError,
    BaseReset,
    Encoders,
    LinkError,
    LinkTimeout,
    Robot,
    SerialLinkParams,
    Status,
    Version,
)

__all__ = [
    "BaseError",
    "BaseReset",
    "BeyondNinety",
    "BodyVelocity",
    "EncoderParams",
    "Encoders",
    "LinkError",
    "LinkTimeout",
    "Odometry",
    "OdometryFormula",
    "OdometryParams",
    "Robot",
    "SerialLinkParams",
    "ServoCalibration",
    "SimulatedEncoders",
    "SpeedHeading",
    "Status",
    "Version",
    "WheelAction",
    "WheelParams",
    "WheelSpeeds",
    "body_velocity",
    "speed_heading",
    "wheel_speeds",
    "wrap_angle",
]
