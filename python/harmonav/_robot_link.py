"""The robot base over a serial port with pyserial: ``harmonav.robot.Robot``.

Speaks the wire protocol of docs/protocol.md with the firmware's own codec
(:mod:`harmonav.protocol`) to the PIC18F4550 base over its USB CDC port, a
USB-serial adapter on its EUSART, or the firmware-in-the-loop bench
(``harmonav-fil``). One request at a time; each waits for its reply, matched
by sequence number, and is sent again after a timeout.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import serial

from . import ConfigError
from . import protocol as p

__all__ = ["BaseError", "Encoders", "LinkError", "LinkTimeout", "Robot", "Status", "Version"]


class LinkError(OSError):
    """The serial port failed: it vanished (unplugged, peer closed) or an I/O call failed."""


class LinkTimeout(LinkError):
    """No valid reply came within the timeout, after every retry."""


class BaseError(RuntimeError):
    """The base answered with an ERROR frame; ``code`` is one of protocol.ERR_*."""

    def __init__(self, code: int, request: int, message: str):
        super().__init__(message)
        self.code = code
        self.request = request


@dataclass(frozen=True)
class Version:
    protocol: int
    fw_major: int
    fw_minor: int
    transports: int


@dataclass(frozen=True)
class Encoders:
    left: int  #: [pulses], signed by the commanded direction
    right: int  #: [pulses]
    timestamp_us: int  #: [us] since reset of the base, modulo 2**32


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

    @property
    def servo_power(self) -> bool:
        return bool(self.flags & p.STATUS_SERVO_POWER)

    @property
    def timed_out(self) -> bool:
        return bool(self.flags & p.STATUS_TIMED_OUT)


_REPLY = {p.Type.ping: p.Type.version, p.Type.get_encoders: p.Type.encoders, p.Type.get_status: p.Type.status}


class Robot:
    """The robot base on a serial port.

    ``Robot("/dev/ttyACM0")`` (the board's USB CDC port), a USB-serial adapter
    such as ``/dev/ttyUSB0``, or the pty printed by ``harmonav-fil``. Use as a
    context manager: leaving the block stops the wheels and switches the servo
    power off when the link is still there.
    """

    def __init__(self, port, *, baud: int = 115200, reply_timeout: float = 0.1, retries: int = 2):
        if not reply_timeout > 0:
            raise ConfigError(f"reply_timeout: must be > 0 [s], got {reply_timeout}")
        if not 0 <= retries <= 100:
            raise ConfigError(f"retries: must be in 0..100, got {retries}")
        self.reply_timeout = float(reply_timeout)
        self.retries = int(retries)
        self.requests = 0
        self.resent = 0
        self.stale = 0
        self._seq = 1
        self._parser = p.Parser()
        if isinstance(port, serial.SerialBase):
            self._serial = port
            self.port = port.port
        else:
            self.port = str(port)
            try:
                # reads wait at most 5 ms, so that partial frames are flushed after 20 ms of silence
                self._serial = serial.Serial(
                    self.port, baudrate=baud, timeout=0.005, write_timeout=reply_timeout
                )
            except (serial.SerialException, OSError) as exc:
                raise LinkError(f"cannot open serial port {self.port}: {exc}") from None

    # ------------------------------------------------------------ lifecycle

    def close(self) -> None:
        self._serial.close()

    def __enter__(self) -> Robot:
        return self

    def __exit__(self, *exc) -> None:
        try:
            if self._serial.is_open:
                self.stop()
                self.servo_power(False)
        except (LinkError, BaseError):
            pass  # the base stops by itself once its command timeout expires
        finally:
            self.close()

    @property
    def parser_stats(self) -> dict:
        """Dropped and corrupted frames seen on this link."""
        return self._parser.stats

    # ------------------------------------------------------------ requests

    def ping(self) -> Version:
        return Version(*p.decode_version(self.request(p.Type.ping)))

    def set_speed(self, left_us: int, right_us: int) -> None:
        """Wheel commands as pulse offsets [us] from 1500 us, -500..500, positive = forward."""
        for name, v in (("left_us", left_us), ("right_us", right_us)):
            if not (isinstance(v, int) and p.SPEED_MIN <= v <= p.SPEED_MAX):
                raise ConfigError(f"{name}: must be an integer in -500..500 [us], got {v!r}")
        self._ack(p.Type.set_speed, self._transact(p.encode_set_speed(self._next(), left_us, right_us)))

    def encoders(self) -> Encoders:
        return Encoders(*p.decode_encoders(self.request(p.Type.get_encoders)))

    def stop(self) -> None:
        self._ack(p.Type.stop, self.request(p.Type.stop))

    def servo_power(self, on: bool) -> None:
        self._ack(p.Type.servo_power, self.request(p.Type.servo_power, bytes([1 if on else 0])))

    def set_timeout(self, timeout_ms: int) -> None:
        if not (isinstance(timeout_ms, int) and p.TIMEOUT_MIN_MS <= timeout_ms <= p.TIMEOUT_MAX_MS):
            raise ConfigError(f"timeout_ms: must be an integer in 20..60000 [ms], got {timeout_ms!r}")
        self._ack(p.Type.set_timeout, self._transact(p.encode_set_timeout(self._next(), timeout_ms)))

    def status(self) -> Status:
        return Status(**p.decode_status(self.request(p.Type.get_status)))

    def reset_encoders(self) -> None:
        self._ack(p.Type.reset_encoders, self.request(p.Type.reset_encoders))

    def request(self, type: p.Type, payload: bytes = b"") -> p.Frame:
        """Sends one request and returns its reply frame."""
        return self._transact(p.encode(type, self._next(), payload))

    # ------------------------------------------------------------ internals

    def _next(self) -> int:
        seq = self._seq
        self._seq = (self._seq + 1) & 0xFF
        return seq

    def _ack(self, request: p.Type, frame: p.Frame) -> None:
        acked = p.decode_ack(frame)
        if acked != int(request):
            raise LinkError(f"the robot base acknowledged {p.type_name(acked)} instead of {request.name}")

    def _vanished(self, exc: Exception) -> LinkError:
        return LinkError(f"serial port {self.port} vanished: {exc}")

    def _transact(self, frame: bytes) -> p.Frame:
        seq, rtype = frame[3], frame[2]
        expected = int(_REPLY.get(p.Type(rtype), p.Type.ack))
        for attempt in range(self.retries + 1):
            if attempt:
                self.resent += 1
            try:
                self._serial.write(frame)  # one write per frame (docs/protocol.md, Timing)
            except serial.SerialTimeoutException:
                raise LinkTimeout(f"cannot write to {self.port}: the port does not drain") from None
            except (serial.SerialException, OSError) as exc:
                raise self._vanished(exc) from None
            deadline = time.monotonic() + self.reply_timeout
            quiet_since = time.monotonic()
            while deadline - time.monotonic() > 0:
                try:
                    data = self._serial.read(max(1, self._serial.in_waiting))
                except (serial.SerialException, OSError) as exc:
                    raise self._vanished(exc) from None
                if data:
                    quiet_since = time.monotonic()
                    frames = self._parser.feed(data)
                elif time.monotonic() - quiet_since > p.INTERBYTE_TIMEOUT_MS * 1e-3 and self._parser.pending:
                    frames = self._parser.flush()
                else:
                    continue
                for f in frames:
                    if f.seq != seq:
                        self.stale += 1
                        continue
                    if f.type == int(p.Type.error):
                        code, req = p.decode_error(f)
                        raise BaseError(
                            code, req, f"the robot base refused {p.type_name(req)}: {p.error_name(code)}"
                        )
                    if f.type != expected:
                        self.stale += 1
                        continue
                    self.requests += 1
                    return f
        raise LinkTimeout(
            f"no reply to {p.type_name(rtype)} from {self.port} within {self.reply_timeout * 1e3:.0f} ms, "
            f"{self.retries + 1} tries"
        )
