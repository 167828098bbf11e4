#!/usr/bin/env python3
"""Talk to the firmware-in-the-loop bench over its pty, as a host driver would.

    test_fil.py path/to/hmv_fil

Checks: ping/version, servo power, speeds, encoder counts growing at the rate
the wheel model predicts (sign from the commanded direction), the command
timeout stopping the wheels, and the bench exiting when the peer closes."""

import importlib
import os
import subprocess
import sys
import termios
import time
import tty

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
hp = importlib.import_module("hmvproto")

check = importlib.import_module("checks").Checks("test_fil")


def main():
    exe = sys.argv[1]
    speedup = 10.0
    max_rpm, ppr, dead, sat = 60.0, 4, 20.0, 200.0
    import tempfile

    tmp = tempfile.mkdtemp(prefix="hmv-fil-")
    log_path = os.path.join(tmp, "wheels.csv")
    link_path = os.path.join(tmp, "robot")
    proc = subprocess.Popen(
        [
            exe,
            "--speedup",
            str(speedup),
            "--max-rpm",
            str(max_rpm),
            "--ppr",
            str(ppr),
            "--deadband-us",
            str(dead),
            "--saturation-us",
            str(sat),
            "--tau-ms",
            "1",
            "--log",
            log_path,
            "--log-period-ms",
            "100",
            "--link",
            link_path,
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        path = proc.stdout.readline().strip()
        check(path.startswith("/dev/pts/"), f"pty path printed first: {path!r}")
        fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(fd)
        termios.tcflush(fd, termios.TCIOFLUSH)
        link = hp.FdLink(fd)

        r = link.request(hp.ping)
        check(
            r.type == hp.VERSION and r.decode()["protocol"] == hp.PROTOCOL_VERSION,
            f"ping -> version: {r}",
        )

        # Motion refused while the servos are unpowered.
        r = link.request(hp.set_speed, 100, 100)
        check(
            r.type == hp.ERROR and r.decode()["code"] == hp.ERR_POWER_OFF,
            f"power-off error: {r}",
        )
        check(link.request(hp.servo_power, 1).type == hp.ACK, "servo power on")
        # A long command timeout while counting: a busy machine may delay this process by
        # more than a short timeout, and the wheels would stop (tested on its own below).
        check(link.request(hp.set_timeout, 3000).type == hp.ACK, "set timeout 3000 ms")
        check(link.request(hp.reset_encoders).type == hp.ACK, "reset encoders")

        # Left forward at 110 us (half speed), right backward at 200 us (full).
        left_cmd, right_cmd = 110, -200
        w0a = time.monotonic()
        e0 = link.request(hp.get_encoders).decode()
        w0b = time.monotonic()
        sim_s = 4.0
        t_end = time.monotonic() + sim_s / speedup
        while time.monotonic() < t_end:  # keep commanding, as the navigation loop does
            r = link.request(hp.set_speed, left_cmd, right_cmd)
            check(r.type == hp.ACK, f"set speed ack: {r}")
            time.sleep(0.05 / speedup * 2)
        w1a = time.monotonic()
        e1 = link.request(hp.get_encoders).decode()
        w1b = time.monotonic()
        dt = ((e1["timestamp_us"] - e0["timestamp_us"]) & 0xFFFFFFFF) * 1e-6
        # The bench's clock is the wall clock times the speed-up: the two replies were made
        # between the two requests' send and receive times (a loaded machine only widens that).
        # A bench starved of CPU may fall behind by a little: 2 % of the interval is allowed.
        lo, hi = (w1a - w0b) * speedup * 0.98 - 0.05, (w1b - w0a) * speedup + 0.05
        check(
            lo <= dt <= hi and dt >= sim_s - 0.05,
            f"timestamps advance in simulated time: {dt:.3f} s in [{lo:.3f}, {hi:.3f}]",
        )

        def expect(cmd):
            frac = min(1.0, (abs(cmd) - dead) / (sat - dead))
            return (1 if cmd > 0 else -1) * frac * max_rpm / 60.0 * ppr * dt

        dl, dr = e1["left"] - e0["left"], e1["right"] - e0["right"]
        el, er = expect(left_cmd), expect(right_cmd)
        check(dl > 0 and abs(dl - el) <= 2, f"left count {dl} ~ {el:.1f}")
        check(
            dr < 0 and abs(dr - er) <= 2,
            f"right count {dr} ~ {er:.1f} (negative: commanded backwards)",
        )

        # Stop commanding: the timeout stops the wheels.
        check(link.request(hp.set_timeout, 300).type == hp.ACK, "set timeout 300 ms")
        time.sleep(0.6 / speedup)
        st = link.request(hp.get_status).decode()
        check(st["flags"] & hp.FLAG_TIMED_OUT, f"timed-out flag set: {st}")
        check(
            st["speed_left"] == 0 and st["speed_right"] == 0,
            "speeds zero after timeout",
        )
        check(st["timeouts"] >= 1, "timeout counted")
        a = link.request(hp.get_encoders).decode()
        time.sleep(1.0 / speedup)
        b = link.request(hp.get_encoders).decode()
        check(
            a["left"] == b["left"] and a["right"] == b["right"],
            f"wheels stand after the timeout: {a} {b}",
        )

        # Noise and a corrupted frame on the line: dropped, the next request answered.
        os.write(fd, bytes([0x00, 0xA5, 0x10, 0x42]) + hp.set_speed(9, 50, 50)[:-1] + b"\x00")
        r = link.request(hp.get_status)
        check(
            r.type == hp.STATUS and r.decode()["frames_bad"] >= 1,
            f"bad frame counted: {r.decode()}",
        )

        # The inter-byte timeout in simulated time (the bench runs x speedup):
        # 1000 ms set; a gap of 20 ms wall (200 ms simulated) inside a frame
        # is accepted, one of 250 ms wall (2500 ms simulated) drops the frame.
        check(link.request(hp.set_interbyte, 1000).type == hp.ACK, "inter-byte timeout 1000 ms")
        bad0 = link.request(hp.get_status).decode()["frames_bad"]

        def split_ping(seq, gap_s):
            f = hp.ping(seq)
            link.send(f[:3])
            time.sleep(gap_s)
            link.send(f[3:])
            end = time.monotonic() + 1.0
            while time.monotonic() < end:
                if any(r.seq == seq for r in link.read_frames(end - time.monotonic())):
                    return True
            return False

        check(split_ping(201, 0.02), "a frame with a gap under the inter-byte timeout answered")
        check(not split_ping(202, 0.25), "a frame with a gap over the inter-byte timeout dropped")
        st = link.request(hp.get_status).decode()
        check(st["frames_bad"] == bad0 + 1 and st["interbyte_ms"] == 1000, f"the dropped frame counted: {st}")
        check(link.request(hp.set_interbyte, 5).type == hp.ACK, "inter-byte timeout back to 5 ms")

        check(os.path.realpath(link_path) == path, "--link symlink points at the pty")
        os.close(fd)
        try:
            proc.wait(timeout=5)
            check(proc.returncode == 0, "bench exits 0 when the peer closes")
        except subprocess.TimeoutExpired:
            check(False, "bench exits when the peer closes")
        rows = hp.read_text(log_path).splitlines()
        check(rows and rows[0].startswith("t_s,servo_power,left_pulse_us"), "log header")
        moving = [r.split(",") for r in rows[1:] if r.split(",")[2] == "1610"]
        check(
            len(moving) >= 20,
            f"log rows while the left wheel ran at 1610 us: {len(moving)}",
        )
        check(
            all(float(r[4]) > 0 and float(r[5]) < 0 for r in moving[5:]),
            "log: left wheel forward, right wheel backward as commanded (right servo mirrored)",
        )
    finally:
        if proc.poll() is None:
            proc.terminate()
            proc.wait(timeout=5)
    return check.summary()


if __name__ == "__main__":
    sys.exit(main())
