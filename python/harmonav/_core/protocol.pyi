"""
The wire protocol to the robot base: the firmware's own codec
"""
from __future__ import annotations
import typing
__all__: list[str] = ['ERR_BAD_LENGTH', 'ERR_NOT_REQUEST', 'ERR_POWER_OFF', 'ERR_RANGE', 'Frame', 'INTERBYTE_DEFAULT_MS', 'INTERBYTE_MAX_MS', 'INTERBYTE_MIN_MS', 'INTERBYTE_TIMEOUT_MS', 'MAX_FRAME', 'PROTOCOL_VERSION', 'Parser', 'RETRY_WINDOW_MS', 'SPEED_MAX', 'SPEED_MIN', 'STATUS_ERROR_STOP', 'STATUS_SERVO_POWER', 'STATUS_TIMED_OUT', 'TIMEOUT_DEFAULT_MS', 'TIMEOUT_MAX_MS', 'TIMEOUT_MIN_MS', 'Type', 'decode_ack', 'decode_encoders', 'decode_error', 'decode_status', 'decode_version', 'encode', 'encode_servo_power', 'encode_set_speed', 'encode_set_timeout', 'error_name', 'type_name']
class Type:
    """
    Message types of the wire protocol (docs/protocol.md)
    
    Members:
    
      ping
    
      set_speed
    
      get_encoders
    
      stop
    
      servo_power
    
      set_timeout
    
      get_status
    
      reset_encoders
    
      set_interbyte
    
      ack
    
      version
    
      encoders
    
      status
    
      error
    """
    __members__: typing.ClassVar[dict[str, Type]]
    ack: typing.ClassVar[Type]
    encoders: typing.ClassVar[Type]
    error: typing.ClassVar[Type]
    get_encoders: typing.ClassVar[Type]
    get_status: typing.ClassVar[Type]
    ping: typing.ClassVar[Type]
    reset_encoders: typing.ClassVar[Type]
    servo_power: typing.ClassVar[Type]
    set_interbyte: typing.ClassVar[Type]
    set_speed: typing.ClassVar[Type]
    set_timeout: typing.ClassVar[Type]
    status: typing.ClassVar[Type]
    stop: typing.ClassVar[Type]
    version: typing.ClassVar[Type]
    @typing.overload
    def __eq__(self, other: Type) -> bool:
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
    def __ne__(self, other: Type) -> bool:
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
class Frame:
    """
    A decoded frame: type, sequence number and payload
    """
    def __repr__(self) -> str:
        ...
    @property
    def payload(self) -> bytes:
        ...
    @property
    def seq(self) -> int:
        ...
    @property
    def type(self) -> int:
        ...
class Parser:
    """
    The firmware's byte-at-a-time frame parser: drops and counts corrupted, truncated and
    unknown frames and resynchronises on the next valid one
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def feed(self, data: bytes) -> list[Frame]:
        """
        push bytes; returns the frames completed by them
        """
    def flush(self) -> list[Frame]:
        """
        after the inter-byte timeout of silence: drop an incomplete frame, return complete ones still buffered
        """
    def reset(self) -> None:
        ...
    @property
    def pending(self) -> int:
        ...
    @property
    def stats(self) -> dict:
        ...
def decode_ack(frame: Frame) -> int:
    """
    the acknowledged request type
    """
def decode_encoders(frame: Frame) -> tuple:
    """
    (left, right, timestamp_us, boot_id)
    """
def decode_error(frame: Frame) -> tuple[int, int]:
    """
    (code, request_type)
    """
def decode_status(frame: Frame) -> dict:
    ...
def decode_version(frame: Frame) -> tuple:
    """
    (protocol, fw_major, fw_minor, transports, boot_id)
    """
def encode(type: Type, seq: typing.SupportsInt | typing.SupportsIndex, payload: bytes = b'') -> bytes:
    """
    one complete frame
    """
def encode_servo_power(seq: typing.SupportsInt | typing.SupportsIndex, on: bool) -> bytes:
    ...
def encode_set_speed(seq: typing.SupportsInt | typing.SupportsIndex, left: typing.SupportsInt | typing.SupportsIndex, right: typing.SupportsInt | typing.SupportsIndex) -> bytes:
    ...
def encode_set_timeout(seq: typing.SupportsInt | typing.SupportsIndex, timeout_ms: typing.SupportsInt | typing.SupportsIndex) -> bytes:
    ...
def error_name(code: typing.SupportsInt | typing.SupportsIndex) -> str:
    ...
def type_name(type: typing.SupportsInt | typing.SupportsIndex) -> str:
    ...
ERR_BAD_LENGTH: int = 1
ERR_NOT_REQUEST: int = 3
ERR_POWER_OFF: int = 4
ERR_RANGE: int = 2
INTERBYTE_DEFAULT_MS: int = 5
INTERBYTE_MAX_MS: int = 1000
INTERBYTE_MIN_MS: int = 1
INTERBYTE_TIMEOUT_MS: int = 5
MAX_FRAME: int = 30
PROTOCOL_VERSION: int = 2
RETRY_WINDOW_MS: int = 1000
SPEED_MAX: int = 500
SPEED_MIN: int = -500
STATUS_ERROR_STOP: int = 4
STATUS_SERVO_POWER: int = 1
STATUS_TIMED_OUT: int = 2
TIMEOUT_DEFAULT_MS: int = 500
TIMEOUT_MAX_MS: int = 60000
TIMEOUT_MIN_MS: int = 20
