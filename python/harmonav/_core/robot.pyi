"""
Wheel speeds (eq. 24, Algorithm 3) and encoder odometry (eq. 25)
"""
from __future__ import annotations
import harmonav._core.protocol
import harmonav._core.sim
import typing
__all__: list[str] = ['BaseError', 'BaseReset', 'BeyondNinety', 'BodyVelocity', 'EncoderParams', 'Encoders', 'LinkError', 'LinkTimeout', 'Odometry', 'OdometryFormula', 'OdometryParams', 'SerialLink', 'SerialLinkParams', 'ServoCalibration', 'SpeedHeading', 'WheelAction', 'WheelParams', 'WheelSpeeds', 'body_velocity', 'speed_heading', 'wheel_speeds', 'wrap_angle']
class ServoCalibration:
    """
    Continuous-rotation RC servo wheels: wheel speed <-> pulse offset from neutral
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['max_speed', 'deadband_us', 'saturation_us']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, max_speed: float = 0.18326, deadband_us: int = 20, saturation_us: int = 200) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            max_speed: wheel rim speed at saturation_us [m/s]
            deadband_us: |offset| below which the wheel stands [us]
            saturation_us: |offset| from which the wheel turns at max_speed [us]
        """
    def __repr__(self) -> str:
        ...
    def offset_for(self, wheel_speed: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        pulse offset [us] for a speed [m/s]
        """
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def speed_for(self, offset_us: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        wheel speed [m/s] for an offset [us]
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def deadband_us(self) -> int:
        """
        |offset| below which the wheel stands [us]
        """
    @deadband_us.setter
    def deadband_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed(self) -> float:
        """
        wheel rim speed at saturation_us [m/s]
        """
    @max_speed.setter
    def max_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def saturation_us(self) -> int:
        """
        |offset| from which the wheel turns at max_speed [us]
        """
    @saturation_us.setter
    def saturation_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class BeyondNinety:
    """
    Algorithm 3 beyond 90 degrees of heading error
    
    Members:
    
      spin_in_place
    
      pivot
    
      stop
    """
    __members__: typing.ClassVar[dict[str, BeyondNinety]]
    pivot: typing.ClassVar[BeyondNinety]
    spin_in_place: typing.ClassVar[BeyondNinety]
    stop: typing.ClassVar[BeyondNinety]
    @typing.overload
    def __eq__(self, other: BeyondNinety) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: BeyondNinety) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WheelAction:
    """
    Members:
    
      stop
    
      straight
    
      turn_left
    
      turn_right
    
      spin_left
    
      spin_right
    """
    __members__: typing.ClassVar[dict[str, WheelAction]]
    spin_left: typing.ClassVar[WheelAction]
    spin_right: typing.ClassVar[WheelAction]
    stop: typing.ClassVar[WheelAction]
    straight: typing.ClassVar[WheelAction]
    turn_left: typing.ClassVar[WheelAction]
    turn_right: typing.ClassVar[WheelAction]
    @typing.overload
    def __eq__(self, other: WheelAction) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: WheelAction) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WheelParams:
    """
    Wheel mapping of Algorithm 3
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['wheel_base', 'max_wheel_speed', 'straight_band', 'turn_limit', 'beyond', 'spin_speed_ratio']
    beyond: BeyondNinety
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, wheel_base: float = 0.3, max_wheel_speed: float = 0.5, straight_band: float = 0.17453292519943295, turn_limit: float = 1.5707963267948966, beyond: BeyondNinety = ..., spin_speed_ratio: float = 0.5) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            wheel_base: [m]
            max_wheel_speed: [m/s]
            straight_band: [rad] (10 degrees)
            turn_limit: [rad] (90 degrees)
            beyond: see the attribute
            spin_speed_ratio: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def max_wheel_speed(self) -> float:
        """
        [m/s]
        """
    @max_wheel_speed.setter
    def max_wheel_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def spin_speed_ratio(self) -> float:
        ...
    @spin_speed_ratio.setter
    def spin_speed_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def straight_band(self) -> float:
        """
        [rad] (10 degrees)
        """
    @straight_band.setter
    def straight_band(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_limit(self) -> float:
        """
        [rad] (90 degrees)
        """
    @turn_limit.setter
    def turn_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_base(self) -> float:
        """
        [m]
        """
    @wheel_base.setter
    def wheel_base(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SpeedHeading:
    """
    eq. 24: V and phi
    """
    def __repr__(self) -> str:
        ...
    @property
    def heading(self) -> float:
        ...
    @property
    def speed(self) -> float:
        ...
class WheelSpeeds:
    action: WheelAction
    def __init__(self, *, left: typing.SupportsFloat | typing.SupportsIndex = 0.0, right: typing.SupportsFloat | typing.SupportsIndex = 0.0, action: WheelAction = WheelAction.stop) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def left(self) -> float:
        ...
    @left.setter
    def left(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def right(self) -> float:
        ...
    @right.setter
    def right(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class BodyVelocity:
    def __repr__(self) -> str:
        ...
    @property
    def omega(self) -> float:
        ...
    @property
    def v(self) -> float:
        ...
class OdometryFormula:
    """
    Members:
    
      general
    
      published
    """
    __members__: typing.ClassVar[dict[str, OdometryFormula]]
    general: typing.ClassVar[OdometryFormula]
    published: typing.ClassVar[OdometryFormula]
    @typing.overload
    def __eq__(self, other: OdometryFormula) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: OdometryFormula) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class OdometryParams:
    """
    Encoder odometry of eq. 25
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['formula', 'pulses_per_turn', 'wheel_radius', 'wheel_base', 'published_angle_per_pulse', 'published_distance_per_pulse']
    formula: OdometryFormula
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, formula: OdometryFormula = ..., pulses_per_turn: int = 4, wheel_radius: float = 0.035, wheel_base: float = 0.3, published_angle_per_pulse: float = 0.17453292519943295, published_distance_per_pulse: float = 1.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            formula: see the attribute
            pulses_per_turn: see the attribute
            wheel_radius: [m]
            wheel_base: [m]
            published_angle_per_pulse: [rad]
            published_distance_per_pulse: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def distance_per_pulse(self) -> float:
        ...
    @property
    def published_angle_per_pulse(self) -> float:
        """
        [rad]
        """
    @published_angle_per_pulse.setter
    def published_angle_per_pulse(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def published_distance_per_pulse(self) -> float:
        ...
    @published_distance_per_pulse.setter
    def published_distance_per_pulse(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pulses_per_turn(self) -> int:
        ...
    @pulses_per_turn.setter
    def pulses_per_turn(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_base(self) -> float:
        """
        [m]
        """
    @wheel_base.setter
    def wheel_base(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        [m]
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Odometry:
    """
    Dead reckoning from encoder increments (eq. 25)
    """
    def __init__(self, params: OdometryParams = ..., start: harmonav._core.sim.Pose = ...) -> None:
        ...
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def reset(self, pose: harmonav._core.sim.Pose) -> None:
        ...
    def update(self, dp_left: typing.SupportsFloat | typing.SupportsIndex, dp_right: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def params(self) -> OdometryParams:
        ...
    @property
    def pose(self) -> harmonav._core.sim.Pose:
        ...
class EncoderParams:
    """
    Simulated wheel encoders
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['quantise', 'slip_std', 'seed']
    quantise: bool
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, quantise: bool = True, slip_std: float = 0.0, seed: int = 1) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            quantise: see the attribute
            slip_std: see the attribute
            seed: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def slip_std(self) -> float:
        ...
    @slip_std.setter
    def slip_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Encoders:
    """
    Simulated wheel encoders counting pulses
    """
    def __init__(self, distance_per_pulse: typing.SupportsFloat | typing.SupportsIndex, params: EncoderParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def advance(self, left_travel: typing.SupportsFloat | typing.SupportsIndex, right_travel: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        Rim travel [m] -> pulse increments (left, right)
        """
    @property
    def left_count(self) -> float:
        ...
    @property
    def right_count(self) -> float:
        ...
class LinkError(OSError):
    """
    The serial port failed: it vanished (unplugged, peer closed), is in use, or an I/O call failed
    """
class LinkTimeout(LinkError):
    """
    No valid reply came within the reply timeout, after every retry
    """
class BaseError(RuntimeError):
    """
    The base answered with an ERROR frame; .code is one of protocol.ERR_*, .request the request type
    """
class BaseReset(RuntimeError):
    """
    The base reset (its boot identifier changed): encoders, clock and settings restarted, servo power off;
    .previous_boot and .current_boot are the two identifiers
    """
class SerialLinkParams:
    """
    The serial link's settings
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['baud', 'reply_timeout', 'retries']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, baud: int = 115200, reply_timeout: float = 0.1, retries: int = 2) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            baud: line speed (ignored by USB CDC and ptys)
            reply_timeout: [s] wait for each reply
            retries: requests sent again after a timeout before LinkTimeout
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def baud(self) -> int:
        """
        line speed (ignored by USB CDC and ptys)
        """
    @baud.setter
    def baud(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reply_timeout(self) -> float:
        """
        [s] wait for each reply
        """
    @reply_timeout.setter
    def reply_timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def retries(self) -> int:
        """
        requests sent again after a timeout before LinkTimeout
        """
    @retries.setter
    def retries(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class SerialLink:
    """
    The robot base on a serial port (robot::SerialLink): one request at a time, each waiting
    for its reply; retries with the same sequence number; the port opened exclusively;
    BaseReset when the base's boot identifier changes. Safe to share between threads
    (requests are serialised); the GIL is released while waiting for the base.
    """
    def __init__(self, path: str, params: SerialLinkParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def close(self) -> None:
        """
        closes the port now (without commands: the base stops by its command timeout); later requests raise LinkError
        """
    def encoders(self) -> tuple:
        """
        (left, right, timestamp_us, boot_id)
        """
    def ping(self) -> tuple:
        """
        (protocol, fw_major, fw_minor, transports, boot_id)
        """
    def request(self, type: harmonav._core.protocol.Type, payload: bytes = b'') -> harmonav._core.protocol.Frame:
        """
        sends one request and returns its reply frame
        """
    def reset_encoders(self) -> None:
        ...
    def servo_power(self, on: bool) -> None:
        ...
    def set_interbyte(self, interbyte_ms: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def set_speed(self, left_us: typing.SupportsInt | typing.SupportsIndex, right_us: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        wheel commands as pulse offsets [us] from 1500 us, positive = forward
        """
    def set_timeout(self, timeout_ms: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def status(self) -> dict:
        """
        the STATUS reply's fields
        """
    def stop(self) -> None:
        ...
    @property
    def boot_id(self) -> int | None:
        """
        the base's boot identifier, once a reply carried it
        """
    @property
    def params(self) -> SerialLinkParams:
        ...
    @property
    def path(self) -> str:
        ...
    @property
    def stats(self) -> dict:
        """
        requests answered, retries, stale replies, resets seen, and the parser's counters
        """
def body_velocity(wheels: WheelSpeeds, wheel_base: typing.SupportsFloat | typing.SupportsIndex) -> BodyVelocity:
    ...
def speed_heading(u_x: typing.SupportsFloat | typing.SupportsIndex, u_y: typing.SupportsFloat | typing.SupportsIndex) -> SpeedHeading:
    """
    eq. 24: V = |u|, phi = atan2(u_y, u_x)
    """
def wheel_speeds(speed: typing.SupportsFloat | typing.SupportsIndex, heading_error: typing.SupportsFloat | typing.SupportsIndex, params: WheelParams = ...) -> WheelSpeeds:
    """
    Algorithm 3: (V, dphi) -> V_L, V_R
    """
def wrap_angle(angle: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Angle wrapped to (-pi, pi]
    """
