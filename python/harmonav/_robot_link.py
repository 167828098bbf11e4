"""The robot base over a serial port: ``harmonav.robot.Robot``.

A thin Python face of the C++ link (``robot::SerialLink``, bound as
``harmonav._core.robot.SerialLink``): the same code talks to the PIC18F4550
base from ``harmonav-navigate`` and from Python, over its USB CDC port, a
USB-serial adapter on its EUSART, or the firmware-in-the-loop bench
(``harmonav-fil``). One request at a time; each waits for its reply, matched by
sequence number, and is sent again unchanged after a timeout (the base answers
a retry from its last reply). The port is opened exclusively. Every VERSION,
ENCODERS and STATUS reply is checked against the base's boot identifier:
``BaseReset`` when the base reset since the last one.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import ConfigError
from . import protocol as p
from ._core.robot import (
    BaseError,
    BaseReset,
    LinkError,
    LinkTimeout,
    SerialLink,
    SerialLinkParams,
)

__all__ = [
    "BaseError",
    "BaseReset",
    "Encoders",
    "LinkError",
    "LinkTimeout",
    "Robot",
    "SerialLinkParams",
    "Status",
    "Version",
]

_DEFAULTS = SerialLinkParams()


@dataclass(frozen=True)
class Version:
    protocol: int
    fw_major: int
    fw_minor: int
    transports: int
    boot_id: int  #: changes at every reset of the base


@dataclass(frozen=True)
class Encoders:
    left: int  #: [pulses], signed by the commanded direction
    right: int  #: [pulses]
    timestamp_us: int  #: [us] since reset of the base, modulo 2**32
    boot_id: int  #: changes at every reset of the base


@dataclass(frozen=True)
class Status:
    flags: int
    reset_cause: int
    timeout_ms: int
    speed_left: int
    speed_right: int
    frames_ok: int
    frames_bad: int
    frames_unknown: int
    timeouts: int
    boot_id: int
    rx_overflows: int
    interbyte_ms: int
    retries: int

    @property
    def servo_power(self) -> bool:
        return bool(self.flags & p.STATUS_SERVO_POWER)

    @property
    def timed_out(self) -> bool:
        return bool(self.flags & p.STATUS_TIMED_OUT)


class Robot:
    """The robot base on a serial port.

    ``Robot("/dev/ttyACM0")`` (the board's USB CDC port), a USB-serial adapter
    such as ``/dev/ttyUSB0``, or the pty printed by ``harmonav-fil``. Use as a
    context manager: leaving the block stops the wheels and switches the servo
    power off when the link is still there. Safe to share between threads
    (requests are serialised). Defaults of ``reply_timeout`` [s] and ``retries``
    are those of ``SerialLinkParams()``.
    """

    def __init__(
        self,
        port,
        *,
        baud: int = _DEFAULTS.baud,
        reply_timeout: float = _DEFAULTS.reply_timeout,
        retries: int = _DEFAULTS.retries,
    ):
        self.port = str(port)
        try:
            params = SerialLinkParams(baud=baud, reply_timeout=reply_timeout, retries=retries)
        except TypeError as exc:
            raise ConfigError(f"Robot: {exc}") from None
        self._link = SerialLink(self.port, params)
        self._open = True

    # ------------------------------------------------------------ lifecycle

    def close(self) -> None:
        """Closes the port (without commands: the base stops by its command timeout)."""
        if self._link is not None:
            self._link.close()
        self._link = None
        self._open = False

    def __enter__(self) -> Robot:
        return self

    def __exit__(self, *exc) -> None:
        try:
            if self._open:
                self.stop()
                self.servo_power(False)
        except (LinkError, BaseError, BaseReset):
            pass  # the base stops by itself once its command timeout expires
        finally:
            self.close()

    def __repr__(self) -> str:
        return f"Robot({self.port!r})"

    @property
    def link(self) -> SerialLink:
        if self._link is None:
            raise LinkError(f"the link to {self.port} is closed")
        return self._link

    @property
    def stats(self) -> dict:
        """Requests answered, retries, stale replies, resets seen, and the parser's counters."""
        return self.link.stats

    @property
    def requests(self) -> int:
        return self.stats["requests"]

    @property
    def resent(self) -> int:
        return self.stats["retries"]

    @property
    def stale(self) -> int:
        return self.stats["stale"]

    @property
    def parser_stats(self) -> dict:
        """Dropped and corrupted frames seen on this link."""
        s = self.stats
        keys = (
            "frames_ok",
            "bytes_skipped",
            "crc_errors",
            "length_errors",
            "truncated",
            "unknown_type",
            "overflows",
        )
        return {k: s[k] for k in keys}

    @property
    def boot_id(self) -> int | None:
        """The base's boot identifier, once a reply carried it."""
        return self.link.boot_id

    # ------------------------------------------------------------ requests

    def ping(self) -> Version:
        return Version(*self.link.ping())

    def set_speed(self, left_us: int, right_us: int) -> None:
        """Wheel commands as pulse offsets [us] from 1500 us, SPEED_MIN..SPEED_MAX, positive = forward."""
        for name, v in (("left_us", left_us), ("right_us", right_us)):
            if not isinstance(v, int):
                raise ConfigError(f"{name}: must be an integer [us], got {v!r}")
        self.link.set_speed(left_us, right_us)

    def encoders(self) -> Encoders:
        return Encoders(*self.link.encoders())

    def stop(self) -> None:
        self.link.stop()

    def servo_power(self, on: bool) -> None:
        self.link.servo_power(bool(on))

    def set_timeout(self, timeout_ms: int) -> None:
        """The base's command timeout [ms], TIMEOUT_MIN_MS..TIMEOUT_MAX_MS."""
        if not isinstance(timeout_ms, int):
            raise ConfigError(f"timeout_ms: must be an integer [ms], got {timeout_ms!r}")
        self.link.set_timeout(timeout_ms)

    def set_interbyte(self, interbyte_ms: int) -> None:
        """The base's inter-byte timeout [ms], INTERBYTE_MIN_MS..INTERBYTE_MAX_MS."""
        if not isinstance(interbyte_ms, int):
            raise ConfigError(f"interbyte_ms: must be an integer [ms], got {interbyte_ms!r}")
        self.link.set_interbyte(interbyte_ms)

    def status(self) -> Status:
        return Status(**self.link.status())

    def reset_encoders(self) -> None:
        self.link.reset_encoders()

    def request(self, type: p.Type, payload: bytes = b"") -> p.Frame:
        """Sends one request and returns its reply frame."""
        return self.link.request(type, payload)
