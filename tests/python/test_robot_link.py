"""harmonav.robot.Robot (pyserial) and harmonav.protocol, against scripted peers
on a pseudo-terminal and against the firmware-in-the-loop bench."""

from __future__ import annotations

import os
import pty
import select
import shutil
import struct
import subprocess
import sys
import sysconfig
import threading
import time

import pytest

from harmonav import ConfigError, protocol
from harmonav.robot import BaseError, BaseReset, LinkError, LinkTimeout, Robot

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "firmware", "tests"))


def fil_binary() -> str:
    scripts = sysconfig.get_path("scripts")
    found = shutil.which("harmonav-fil", path=os.pathsep.join([scripts, os.environ.get("PATH", "")]))
    assert found, "harmonav-fil is installed with the package (cpp/apps)"
    return found


class FakeBase:
    """A scripted base on the master side of a pty; respond(frame, index) -> bytes."""

    def __init__(self, respond):
        self.master, slave = pty.openpty()
        self.path = os.ttyname(slave)
        os.close(slave)
        self.respond = respond
        self.count = 0
        self.running = True
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        parser = protocol.Parser()
        while self.running:
            ready, _, _ = select.select([self.master], [], [], 0.005)
            if not ready:
                continue
            try:
                data = os.read(self.master, 256)
            except OSError:
                time.sleep(0.001)
                continue
            for frame in parser.feed(data):
                out = self.respond(frame, self.count)
                self.count += 1
                if out:
                    os.write(self.master, out)

    def vanish(self):
        self.running = False
        self.thread.join()
        os.close(self.master)

    def close(self):
        if self.running:
            self.vanish()


def version_reply(seq: int, boot: int = 0x0102) -> bytes:
    return protocol.encode(
        protocol.Type.version, seq, bytes([protocol.PROTOCOL_VERSION, 0, 9, 2, boot & 0xFF, boot >> 8])
    )


def test_frames_are_the_firmwares():
    frame = protocol.encode_set_speed(5, -100, 250)
    assert frame[0] == 0xA5 and len(frame) == 10
    parser = protocol.Parser()
    # a false start announcing 7 payload bytes holds the frame back until the link falls silent
    frames = parser.feed(b"\x00\xa5\x07" + frame)
    assert frames == [] and parser.pending > 0
    frames = parser.flush()
    assert len(frames) == 1 and frames[0].seq == 5 and frames[0].type == int(protocol.Type.set_speed)
    assert parser.stats["bytes_skipped"] >= 1
    bad = bytearray(frame)
    bad[5] ^= 0xFF
    assert parser.feed(bytes(bad)) == [] and parser.stats["crc_errors"] >= 1
    with pytest.raises(ConfigError, match="left"):
        protocol.encode_set_speed(1, 900, 0)


def test_replies_through_noise_and_corruption():
    def respond(req, i):
        good = (
            version_reply(req.seq)
            if req.type == int(protocol.Type.ping)
            else protocol.encode(protocol.Type.ack, req.seq, bytes([req.type]))
        )
        bad = bytearray(good)
        bad[-1] ^= 0x33
        return b"\x13\xa5\x02\xff" + bytes(bad) + good

    base = FakeBase(respond)
    try:
        robot = Robot(base.path, reply_timeout=0.05)
        assert robot.ping().fw_minor == 9
        robot.set_speed(100, -50)
        robot.stop()
        assert robot.requests == 3 and robot.resent == 0
        assert robot.parser_stats["crc_errors"] >= 3
        with pytest.raises(ConfigError, match="left_us"):
            robot.set_speed(501, 0)
        with pytest.raises(ConfigError, match="timeout_ms"):
            robot.set_timeout(10)
        robot.close()
        # a reply timeout as long as the base's retry window would make a retry execute twice
        with pytest.raises(ConfigError, match="reply_timeout.*retry window"):
            Robot(base.path, reply_timeout=protocol.RETRY_WINDOW_MS / 1000)
    finally:
        base.close()


def test_retries_timeouts_stale_replies_and_base_errors():
    def respond(req, i):
        if i == 0:
            return b""  # lost
        if req.type == int(protocol.Type.set_speed):
            return protocol.encode(protocol.Type.error, req.seq, bytes([protocol.ERR_POWER_OFF, req.type]))
        if i >= 4:
            return b""  # silent from now on
        return version_reply((req.seq - 1) & 0xFF) + version_reply(req.seq)  # a stale reply first

    base = FakeBase(respond)
    try:
        robot = Robot(base.path, reply_timeout=0.05, retries=2)
        robot.ping()
        assert robot.resent == 1 and robot.stale == 1
        with pytest.raises(BaseError) as err:
            robot.set_speed(10, 10)
        assert err.value.code == protocol.ERR_POWER_OFF and "POWER_OFF" in str(err.value)
        robot.ping()
        t0 = time.monotonic()
        with pytest.raises(LinkTimeout, match="no reply to PING"):
            robot.ping()
        assert 0.13 < time.monotonic() - t0 < 1.0
        robot.close()
    finally:
        base.close()


def test_vanished_port_is_a_link_error_not_a_timeout():
    base = FakeBase(lambda req, i: version_reply(req.seq))
    robot = Robot(base.path, reply_timeout=0.05)
    robot.ping()
    base.vanish()
    with pytest.raises(LinkError) as err:
        robot.ping()
    assert not isinstance(err.value, LinkTimeout) and "vanished" in str(err.value)
    with pytest.raises(LinkError, match="cannot open"):
        Robot("/dev/does-not-exist")


def test_a_base_reset_is_named_in_python_too():
    def respond(req, i):
        boot = 7 if i < 2 else 8
        if req.type == int(protocol.Type.ping):
            return version_reply(req.seq, boot)
        payload = struct.pack("<iiIH", 1020 if i < 2 else 3, 0, 5000, boot)
        return protocol.encode(protocol.Type.encoders, req.seq, payload)

    base = FakeBase(respond)
    try:
        robot = Robot(base.path, reply_timeout=0.05)
        assert robot.ping().boot_id == 7
        assert robot.encoders().left == 1020
        with pytest.raises(BaseReset) as err:
            robot.encoders()
        assert (err.value.previous_boot, err.value.current_boot) == (7, 8)
        assert robot.encoders().left == 3 and robot.boot_id == 8
        # the port is this robot's alone
        with pytest.raises(LinkError, match="in use"):
            Robot(base.path)
        link = robot.link  # a reference that outlives the Robot: the port is closed all the same
        robot.close()
        Robot(base.path).close()  # free again once closed
        with pytest.raises(LinkError, match="closed"):
            link.ping()
    finally:
        base.close()


def test_leaving_the_with_block_stops_the_wheels_and_switches_the_servos_off(bench):
    _, path = bench
    with Robot(path) as robot:
        robot.set_timeout(5000)
        robot.servo_power(True)
        robot.set_speed(120, 120)
        assert robot.status().speed_left == 120
    with Robot(path) as robot:
        status = robot.status()
        assert status.speed_left == 0 and status.speed_right == 0 and not status.servo_power


def test_a_retried_reset_encoders_executes_once():
    """A retry (same SEQ) of RESET_ENCODERS is answered from the base's last reply: the counts
    gathered since the first one survive."""
    import hmvproto as hp  # the firmware tests' independent implementation

    # fast wheels (600 rpm: 40 pulses/s) so that they count within the retry window
    proc = subprocess.Popen(
        [fil_binary(), "--speedup", "4", "--max-rpm", "600", "--stay"], stdout=subprocess.PIPE, text=True
    )
    path = proc.stdout.readline().strip()
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
    try:
        link = hp.FdLink(fd)
        assert link.request(hp.servo_power, 1).type == hp.ACK
        assert link.request(hp.set_timeout, 5000).type == hp.ACK
        assert link.request(hp.set_speed, 200, 200).type == hp.ACK
        frame = hp.reset_encoders(77)
        os.write(fd, frame)
        first = link.read_frames(1.0)[0]
        assert first.seq == 77 and first.type == hp.ACK
        time.sleep(0.15)  # 0.6 s of bench time at full speed, within the 1 s retry window
        os.write(fd, frame)  # the host's retry: same bytes, same SEQ
        again = link.read_frames(1.0)[0]
        assert again.seq == 77 and again.type == hp.ACK
        e = link.request(hp.get_encoders).decode()
        assert e["left"] > 4, e  # not zeroed again
        assert e["timestamp_us"] < protocol.RETRY_WINDOW_MS * 1000 * 3, e
        st = link.request(hp.get_status).decode()
        assert st["retries"] == 1
    finally:
        os.close(fd)
        proc.kill()
        proc.wait()


@pytest.fixture
def bench():
    proc = subprocess.Popen([fil_binary(), "--speedup", "4", "--stay"], stdout=subprocess.PIPE, text=True)
    path = proc.stdout.readline().strip()
    assert path.startswith("/dev/")
    yield proc, path
    proc.kill()
    proc.wait()


def test_the_firmware_in_the_loop(bench):
    proc, path = bench
    with Robot(path) as robot:
        assert robot.ping().protocol == protocol.PROTOCOL_VERSION
        robot.reset_encoders()
        robot.set_timeout(2000)
        robot.servo_power(True)
        robot.set_speed(200, 200)
        time.sleep(0.8)
        e1 = robot.encoders()
        assert e1.left > 4 and e1.right > 4
        robot.set_speed(200, -200)
        time.sleep(0.8)
        e2 = robot.encoders()
        assert e2.left > e1.left and e2.right < e1.right and e2.timestamp_us > e1.timestamp_us
        # the command timeout stops the wheels
        robot.set_timeout(100)
        robot.set_speed(150, 150)
        time.sleep(0.15)
        status = robot.status()
        assert status.timed_out and status.speed_left == 0 and status.speed_right == 0
    # leaving the block stopped the wheels and switched the servos off... then the bench goes away
    proc.kill()
    proc.wait()
    with pytest.raises(LinkError):
        Robot(path).ping()


def test_protocol_module_runs_without_a_display():
    # the driver imports pyserial only; nothing pulls in a GUI
    out = subprocess.run(
        [sys.executable, "-c", "import harmonav.robot, sys; print('matplotlib' in sys.modules)"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == "False"
