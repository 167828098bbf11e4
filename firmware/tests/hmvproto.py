"""hmvproto - a small, independent Python implementation of the harmonav wire
protocol (docs/protocol.md), standard library only. Used by the firmware's
test drivers (gpsim, firmware-in-the-loop bench) and benchmarks; it is written
from the document, not generated from the C code, so the tests cross-check the
two implementations."""

import os
import select
import struct
import time

SOF = 0xA5
MAX_PAYLOAD = 24
PROTOCOL_VERSION = 2

(
    PING,
    SET_SPEED,
    GET_ENCODERS,
    STOP,
    SERVO_POWER,
    SET_TIMEOUT,
    GET_STATUS,
    RESET_ENCODERS,
    SET_INTERBYTE,
) = range(1, 10)
ACK, VERSION, ENCODERS, STATUS, ERROR = 0x80, 0x81, 0x82, 0x83, 0xFF
PAYLOAD_LEN = {
    PING: 0,
    SET_SPEED: 4,
    GET_ENCODERS: 0,
    STOP: 0,
    SERVO_POWER: 1,
    SET_TIMEOUT: 2,
    GET_STATUS: 0,
    RESET_ENCODERS: 0,
    SET_INTERBYTE: 2,
    ACK: 1,
    VERSION: 6,
    ENCODERS: 14,
    STATUS: 24,
    ERROR: 2,
}
ERR_BAD_LENGTH, ERR_RANGE, ERR_NOT_REQUEST, ERR_POWER_OFF = 1, 2, 3, 4
FLAG_SERVO_POWER, FLAG_TIMED_OUT, FLAG_ERROR_STOP, FLAG_USB = 1, 2, 4, 8


def read_text(path):
    with open(path, errors="replace") as f:
        return f.read()


def crc16(data, crc=0xFFFF):
    """CRC-16/CCITT-FALSE, bit by bit."""
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = (
                ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
            )
    return crc


def frame(mtype, seq, payload=b""):
    body = bytes([len(payload), mtype, seq & 0xFF]) + bytes(payload)
    c = crc16(body)
    return bytes([SOF]) + body + bytes([c >> 8, c & 0xFF])


def ping(seq):
    return frame(PING, seq)


def set_speed(seq, left, right):
    return frame(SET_SPEED, seq, struct.pack("<hh", left, right))


def get_encoders(seq):
    return frame(GET_ENCODERS, seq)


def stop(seq):
    return frame(STOP, seq)


def servo_power(seq, on):
    return frame(SERVO_POWER, seq, bytes([on]))


def set_timeout(seq, ms):
    return frame(SET_TIMEOUT, seq, struct.pack("<H", ms))


def get_status(seq):
    return frame(GET_STATUS, seq)


def reset_encoders(seq):
    return frame(RESET_ENCODERS, seq)


def set_interbyte(seq, ms):
    return frame(SET_INTERBYTE, seq, struct.pack("<H", ms))


class Frame:
    def __init__(self, mtype, seq, payload):
        self.type, self.seq, self.payload = mtype, seq, payload

    def __repr__(self):
        return f"Frame(type=0x{self.type:02X}, seq={self.seq}, payload={self.payload.hex(' ')})"

    def decode(self):
        """Fields of a reply as a dict."""
        p = self.payload
        if self.type == ACK:
            return {"acked": p[0]}
        if self.type == VERSION:
            d = dict(zip(("protocol", "fw_major", "fw_minor", "transports"), p))
            d["boot_id"] = struct.unpack("<H", p[4:6])[0]
            return d
        if self.type == ENCODERS:
            left, right, t, boot = struct.unpack("<iiIH", p)
            return {"left": left, "right": right, "timestamp_us": t, "boot_id": boot}
        if self.type == STATUS:
            keys = (
                "flags",
                "reset_cause",
                "timeout_ms",
                "speed_left",
                "speed_right",
                "frames_ok",
                "frames_bad",
                "frames_unknown",
                "timeouts",
                "boot_id",
                "rx_overflows",
                "interbyte_ms",
                "retries",
            )
            return dict(zip(keys, struct.unpack("<BBHhhHHHHHHHH", p)))
        if self.type == ERROR:
            return {"code": p[0], "request_type": p[1]}
        return {}


def parse_stream(data):
    """All valid frames in a byte string (same resynchronisation rule as the C
    parser: a bad candidate is dropped by its start byte only)."""
    out, i, n = [], 0, len(data)
    while i < n:
        if (
            data[i] != SOF
            or i + 1 >= n
            or data[i + 1] > MAX_PAYLOAD
            or i + 6 + data[i + 1] > n
        ):
            i += 1
            continue
        ln = data[i + 1]
        c = crc16(data[i + 1 : i + 4 + ln])
        if data[i + 4 + ln] != c >> 8 or data[i + 5 + ln] != c & 0xFF:
            i += 1
            continue
        if data[i + 2] in PAYLOAD_LEN:
            out.append(Frame(data[i + 2], data[i + 3], bytes(data[i + 4 : i + 4 + ln])))
        i += ln + 6
    return out


class FdLink:
    """Request/reply over a file descriptor (pty, serial port)."""

    def __init__(self, fd):
        self.fd = fd
        self.buf = b""
        self.seq = 0

    def next_seq(self):
        self.seq = (self.seq + 1) & 0xFF
        return self.seq

    def send(self, data):
        os.write(self.fd, data)

    def read_frames(self, timeout):
        end = time.monotonic() + timeout
        while True:
            rest = end - time.monotonic()
            if rest <= 0:
                return []
            r, _, _ = select.select([self.fd], [], [], rest)
            if r:
                self.buf += os.read(self.fd, 256)
                frames = parse_stream(self.buf)
                if frames:
                    self.buf = b""
                    return frames

    def request(self, build, *args, timeout=1.0):
        """Send build(seq, *args) and wait for the reply with that seq."""
        seq = self.next_seq()
        self.send(build(seq, *args))
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for f in self.read_frames(end - time.monotonic()):
                if f.seq == seq:
                    return f
        raise TimeoutError(f"no reply to request seq {seq}")
