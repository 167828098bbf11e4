#!/usr/bin/env python3
"""gpsim tests on the real firmware image (.cod from the SDCC build).

    test_gpsim.py FIRMWARE.cod {servo,encoders,uart,timeout,all}

servo     pulse widths within 2 us of the command and a 20 ms period on both
          channels for several speeds; no pulses while the servos are off
encoders  counts equal to the stimulus pulses, signed by the commanded
          direction, both channels at once at 10 kHz
uart      the protocol over the EUSART: replies, errors, malformed frames
          dropped and counted, sequence numbers echoed
timeout   wheels stopped by the command timeout; no watchdog reset while idle
"""

import importlib
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
g = importlib.import_module("gpsim_harness")
hp = g.hp

passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print(f"FAIL: {what}", file=sys.stderr)


def replies(res, seqs):
    by_seq = {}
    for f in res.frames:
        by_seq.setdefault(f.seq, f)
    return [by_seq.get(s) for s in seqs]


def test_servo(cod):
    s = g.Scenario(cod)
    t = g.cyc(0.03)
    s.send(t, hp.servo_power(1, 1) + hp.set_timeout(2, 60000))
    steps = [(250, -100), (-500, 500), (7, -333), (0, 0), (-1, 1)]
    seg = g.cyc(0.12)
    starts = []
    for i, (l, r) in enumerate(steps):
        at = g.cyc(0.06) + i * seg
        s.send(at, hp.set_speed(10 + i, l, r))
        starts.append(at)
    off_at = g.cyc(0.06) + len(steps) * seg
    s.send(off_at, hp.servo_power(30, 0))
    res = s.run(end=off_at + g.cyc(0.1))
    check(res.completed, "gpsim ran to the end")
    acks = replies(res, [1, 2] + [10 + i for i in range(len(steps))] + [30])
    check(
        all(a is not None and a.type == hp.ACK for a in acks),
        f"every command acknowledged: {acks}",
    )

    for bit, name, sign in ((0, "left", 1), (1, "right", -1)):
        pulses = res.pulses(bit)
        check(all(c > t for c, _ in pulses), f"{name}: no pulse before servo power on")
        check(
            all(c < off_at + g.cyc(0.021) for c, _ in pulses),
            f"{name}: no pulse after servo power off",
        )
        for i, (l, r) in enumerate(steps):
            want_us = 1500 + sign * (l if bit == 0 else r)
            lo = starts[i] + g.cyc(0.025)  # one full frame after the command
            hi = starts[i] + seg
            sel = [(c, w) for c, w in pulses if lo <= c < hi]
            widths = [g.us(w) for _, w in sel]
            check(len(sel) >= 4, f"{name} step {i}: {len(sel)} pulses")
            err = max((abs(w - want_us) for w in widths), default=99)
            check(
                err <= 2.0,
                f"{name} step {i}: widths {sorted({round(w, 2) for w in widths})} vs {want_us} us",
            )
            periods = [g.us(sel[k + 1][0] - sel[k][0]) for k in range(len(sel) - 1)]
            check(
                periods and max(abs(p - 20000) for p in periods) <= 2.0,
                f"{name} step {i}: periods {periods}",
            )
            print(
                f"  {name} command {l if bit == 0 else r:+4d} -> want {want_us} us, measured "
                f"{min(widths):.2f}..{max(widths):.2f} us, period {min(periods):.2f}..{max(periods):.2f} us"
            )


def test_encoders(cod):
    s = g.Scenario(cod)
    s.send(
        g.cyc(0.02),
        hp.servo_power(1, 1) + hp.set_timeout(2, 60000) + hp.set_speed(3, 100, -100),
    )
    s.pulses("portb1", g.cyc(0.04), 37, g.cyc(0.001))
    s.pulses("portb2", g.cyc(0.04), 23, g.cyc(0.0025))
    s.send(g.cyc(0.12), hp.get_encoders(4))
    s.send(g.cyc(0.13), hp.set_speed(5, -100, 100))
    s.pulses("portb1", g.cyc(0.15), 11, g.cyc(0.002))
    s.send(g.cyc(0.2), hp.get_encoders(6))
    # both channels together at 10 kHz
    s.send(g.cyc(0.21), hp.reset_encoders(7))
    s.pulses("portb1", g.cyc(0.23), 500, g.cyc(0.0001))
    s.pulses("portb2", g.cyc(0.23) + 37, 500, g.cyc(0.0001))
    s.send(g.cyc(0.3), hp.get_encoders(8))
    res = s.run(end=g.cyc(0.32))
    check(res.completed, "gpsim ran to the end")
    e1, e2, ack, e3 = replies(res, [4, 6, 7, 8])
    d1 = e1.decode() if e1 else {}
    d2 = e2.decode() if e2 else {}
    d3 = e3.decode() if e3 else {}
    check(
        d1.get("left") == 37 and d1.get("right") == -23,
        f"counts after 37/23 pulses: {d1}",
    )
    check(
        d2.get("left") == 37 - 11 and d2.get("right") == -23,
        f"left counts down when commanded back: {d2}",
    )
    check(ack is not None and ack.type == hp.ACK, "reset acknowledged")
    check(
        d3.get("left") == -500 and d3.get("right") == 500,
        f"500 + 500 pulses at 10 kHz: {d3}",
    )
    t1, t2 = d1.get("timestamp_us", 0), d2.get("timestamp_us", 0)
    check(abs((t2 - t1) - 80000) < 2000, f"timestamps 80 ms apart: {t1} {t2}")
    print(f"  encoders: {d1} {d2} {d3}")


def test_uart(cod):
    s = g.Scenario(cod)
    s.send(g.cyc(0.02), hp.ping(1))
    bad_crc = bytearray(hp.get_status(2))
    bad_crc[-1] ^= 0x10
    unknown = hp.frame(0x42, 3, b"\x01\x02")
    s.send(
        g.cyc(0.03),
        bytes([0x00, 0x13, 0x37]) + bytes(bad_crc) + unknown + bytes([0xA5, 0x30]),
    )
    s.send(g.cyc(0.04), hp.ping(4)[:4])  # truncated, then silence
    s.send(g.cyc(0.10), hp.get_status(5))
    s.send(g.cyc(0.11), hp.set_speed(6, 600, 0))
    s.send(g.cyc(0.12), hp.frame(hp.SET_TIMEOUT, 7, b"\x10"))
    s.send(g.cyc(0.13), hp.frame(hp.ACK, 8, b"\x01"))
    s.send(
        g.cyc(0.14),
        hp.servo_power(9, 1) + hp.set_speed(10, 100, -50) + hp.get_status(11),
    )
    s.send(g.cyc(0.16), hp.set_timeout(12, 10))
    res = s.run(end=g.cyc(0.18))
    check(res.completed, "gpsim ran to the end")
    got = {f.seq for f in res.frames}
    check(not ({2, 3, 4} & got), f"malformed frames get no reply: {sorted(got)}")
    v, st, e6, e7, e8, a9, a10, st2, e12 = replies(res, [1, 5, 6, 7, 8, 9, 10, 11, 12])
    vd = v.decode() if v else {}
    check(
        v is not None and v.type == hp.VERSION and vd.get("protocol") == hp.PROTOCOL_VERSION,
        f"ping -> version: {v}",
    )
    check(vd.get("transports", 0) & 2, f"EUSART transport reported: {vd}")
    sd = st.decode() if st else {}
    # bad: the CRC error, the LEN 0x30 > 16 candidate, the truncated ping
    check(
        sd.get("frames_bad") == 3 and sd.get("frames_unknown") == 1,
        f"status counts 3 bad (CRC, length, truncated) and 1 unknown frame: {sd}",
    )
    check(sd.get("frames_ok") == 2, f"2 good frames before the status request: {sd}")
    check(sd.get("flags", 0) & hp.FLAG_ERROR_STOP, f"error stop flagged: {sd}")
    for f, code, what in (
        (e6, hp.ERR_RANGE, "speed 600"),
        (e7, hp.ERR_BAD_LENGTH, "short SET_TIMEOUT"),
        (e8, hp.ERR_NOT_REQUEST, "reply type sent"),
        (e12, hp.ERR_RANGE, "timeout 10 ms"),
    ):
        check(
            f is not None and f.type == hp.ERROR and f.decode()["code"] == code,
            f"{what} -> error {code}: {f}",
        )
    check(
        a9 is not None and a9.type == hp.ACK and a10 is not None and a10.type == hp.ACK,
        "power + speed acked",
    )
    s2 = st2.decode() if st2 else {}
    check(
        s2.get("speed_left") == 100
        and s2.get("speed_right") == -50
        and s2.get("flags", 0) & 1,
        f"status shows the speeds and power: {s2}",
    )
    check(
        not (s2.get("flags", 0) & hp.FLAG_ERROR_STOP),
        "error flag cleared by a good SET_SPEED",
    )
    print(f"  status after malformed frames: {sd}")


def test_timeout(cod):
    s = g.Scenario(cod)
    s.send(g.cyc(0.02), hp.servo_power(1, 1) + hp.set_timeout(2, 100))
    cmd = g.cyc(0.05)
    frame = hp.set_speed(3, 200, 200)
    s.send(cmd, frame)
    received = cmd + len(frame) * g.UART_BYTE_CYCLES
    s.send(g.cyc(0.30), hp.get_status(4))
    s.send(g.cyc(1.50), hp.get_status(5) + hp.get_encoders(6))
    res = s.run(end=g.cyc(1.52))
    check(res.completed, "gpsim ran to the end")
    pulses = res.pulses(0)
    fast = [c for c, w in pulses if abs(g.us(w) - 1700) <= 2]
    after = [c for c, w in pulses if c > received and abs(g.us(w) - 1500) <= 2]
    check(len(fast) >= 4, f"{len(fast)} pulses at the commanded speed")
    if fast and after:
        stop_ms = (after[0] - received) / g.FCY * 1e3
        check(
            100 <= stop_ms <= 125,
            f"wheels back to neutral {stop_ms:.1f} ms after the command (timeout 100 ms)",
        )
        check(all(c > fast[-1] for c in after), "no fast pulse after the stop")
        print(
            f"  command at {received / g.FCY * 1e3:.2f} ms, first neutral pulse {stop_ms:.1f} ms later"
        )
    else:
        check(False, "pulses before and after the timeout")
    st, st2, enc = replies(res, [4, 5, 6])
    sd = st.decode() if st else {}
    check(
        sd.get("flags", 0) & hp.FLAG_TIMED_OUT and sd.get("timeouts") == 1,
        f"timed-out flag: {sd}",
    )
    s2 = st2.decode() if st2 else {}
    check(
        s2.get("reset_cause") == 0,
        f"still the power-on boot after 1.5 s (no watchdog reset): {s2}",
    )
    ts = enc.decode()["timestamp_us"] if enc else 0
    check(1.45e6 < ts < 1.55e6, f"uptime 1.5 s: {ts} us")
    check(res.wdt_resets == 0, "no watchdog message from gpsim")


TESTS = {
    "servo": test_servo,
    "encoders": test_encoders,
    "uart": test_uart,
    "timeout": test_timeout,
}


def main(argv):
    if len(argv) != 3 or (argv[2] not in TESTS and argv[2] != "all"):
        print(__doc__, file=sys.stderr)
        return 2
    cod = argv[1]
    names = list(TESTS) if argv[2] == "all" else [argv[2]]
    for n in names:
        print(f"[{n}]")
        TESTS[n](cod)
    print(f"test_gpsim {argv[2]}: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
