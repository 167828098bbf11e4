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
flood     the line at full rate (RC7 driven at the PIC's own bit time, 1040
          cycles per byte): noise while driving, random bytes, 0xA5 bytes,
          back-to-back SET_SPEED frames; frames inside the flood answered, no
          byte lost, servo frames, heartbeat and command timeout on time, no
          watchdog reset
gaps      frames with a gap just under / just over the inter-byte timeout
          (5 ms default, 20 ms set), at 8 phases against the servo frame:
          accepted / dropped
phases    the command timeout at 8 phases against the servo frame for 20, 100
          and 500 ms: the first neutral pulse between timeout and timeout + 20
          ms after the SET_SPEED, every pulse before it driving
reset     a reset of the PIC mid-run: a new boot id in ENCODERS and STATUS,
          counts and clock restarted, servos off, the reset counted in EEPROM
intlatch  gpsim itself (int_latch.asm, not the firmware): an INT1 edge that
          arrives while a high-priority routine runs is dropped, where the
          PIC18 latches INT1IF; why the encoder tests keep their edges clear
          of the servo interrupts (an edge lost there is gpsim's, not the
          firmware's)
"""

import importlib
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
g = importlib.import_module("gpsim_harness")
hp = g.hp

check = importlib.import_module("checks").Checks("test_gpsim")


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
    # The servo events (frame starts and pulse ends of both channels) fall on
    # multiples of 1200 cycles with these speeds: the encoder edges sit half
    # way between them (see Result.in_servo_isr).
    s = g.Scenario(cod)
    s.send(
        g.cyc(0.02),
        hp.servo_power(1, 1) + hp.set_timeout(2, 60000) + hp.set_speed(3, 100, -100),
    )
    s.pulses("portb1", g.cyc(0.04) + 600, 37, g.cyc(0.001))
    s.pulses("portb2", g.cyc(0.04) + 600, 23, g.cyc(0.0025))
    s.send(g.cyc(0.12), hp.get_encoders(4))
    s.send(g.cyc(0.13), hp.set_speed(5, -100, 100))
    s.pulses("portb1", g.cyc(0.15) + 600, 11, g.cyc(0.002))
    s.send(g.cyc(0.2), hp.get_encoders(6))
    # both channels together at 10 kHz
    s.send(g.cyc(0.21), hp.reset_encoders(7))
    s.pulses("portb1", g.cyc(0.23) + 600, 500, g.cyc(0.0001))
    s.pulses("portb2", g.cyc(0.23) + 637, 500, g.cyc(0.0001))
    s.send(g.cyc(0.3), hp.get_encoders(8))
    res = s.run(end=g.cyc(0.32))
    check(res.completed, "gpsim ran to the end")
    clash = res.in_servo_isr(s.rising_edges("portb1") + s.rising_edges("portb2"))
    check(not clash, f"no encoder edge inside a servo interrupt (gpsim would drop it): {clash[:5]}")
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
        s2.get("speed_left") == 100 and s2.get("speed_right") == -50 and s2.get("flags", 0) & 1,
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
        print(f"  command at {received / g.FCY * 1e3:.2f} ms, first neutral pulse {stop_ms:.1f} ms later")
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


FLOOD_S = float(
    os.environ.get("HMV_GPSIM_FLOOD_S", "2")
)  # [s] of each flood (10: the long run, docs/firmware.md)


def no_sof(rng, n):
    return bytes(rng.choice(NO_SOF) for _ in range(n))


NO_SOF = [b for b in range(256) if b != hp.SOF]


def servo_on_time(res, t0, t1, what):
    """Both channels pulse every 20 ms between t0 and t1 (frame ticks kept).

    Tolerance 12 us: in gpsim 0.31 the servo (high-priority) interrupt waits
    for a running EUSART receive (low-priority) interrupt, 116 cycles = 9.7 us,
    instead of preempting it as the PIC18 does with IPEN set: under a flood
    every late edge (60-110 cycles) came right behind a receive interrupt."""
    for bit, name in ((0, "left"), (1, "right")):
        rises = [c for c, _ in res.pulses(bit) if t0 <= c <= t1]
        periods = [g.us(b - a) for a, b in zip(rises, rises[1:])]
        n_want = int((t1 - t0) / g.cyc(0.02)) - 1
        check(
            len(rises) >= n_want and periods and max(abs(p - 20000) for p in periods) <= 12,
            f"{what}: {name} servo frames every 20 ms: {len(rises)} pulses (>= {n_want}), "
            f"periods {min(periods, default=0):.1f}..{max(periods, default=0):.1f} us",
        )


def heartbeat_on_time(res, t0, t1, what):
    toggles = [c for c, _ in res.edges(3) if t0 <= c <= t1]
    gaps = [g.us(b - a) / 1e3 for a, b in zip(toggles, toggles[1:])]
    check(
        len(toggles) >= int((t1 - t0) / g.cyc(0.5)) - 1 and gaps and max(abs(x - 500) for x in gaps) <= 1,
        f"{what}: heartbeat every 500 ms: {[round(x, 1) for x in gaps][:8]}",
    )


def test_flood(cod):
    import random

    rng = random.Random(20261215)
    s = g.Scenario(cod)
    s.log_regs = ["_TXREG"]
    t = s.wire(g.cyc(0.02), hp.servo_power(1, 1) + hp.set_timeout(2, 100))
    # 1. noise that starts no frame while driving: only the command timeout
    # stops the wheels; GET_ENCODERS frames inside the noise answered
    drive = hp.set_speed(3, 200, 200)
    t_cmd = s.wire(g.cyc(0.05), drive)
    stream, seqs = bytearray(), []
    per = int(0.25 * 11538)
    n1 = max(4, int(FLOOD_S * 0.3 * 4))
    for k in range(n1):
        stream += no_sof(rng, per)
        stream += hp.get_encoders(10 + k)
        seqs.append(10 + k)
    # 2. random bytes (0xA5 included: error stops) with GET_STATUS inside
    n2 = max(4, int(FLOOD_S * 0.7 * 4))
    for k in range(n2):
        stream += bytes(rng.randrange(256) for _ in range(per))
        stream += hp.get_status(100 + k)
        seqs.append(100 + k)
    # 3. 0xA5 bytes, each a candidate start
    for k in range(8):
        stream += bytes([0xA5]) * 1000 + hp.get_status(200 + k)
        seqs.append(200 + k)
    t_flood_end = s.wire(t_cmd, bytes(stream))
    # 4. back-to-back SET_SPEED frames, each with its own SEQ or payload
    frames = []
    n4 = int(FLOOD_S * 11538 / 10)
    for k in range(n4):
        frames.append(hp.set_speed(k & 0xFF, 0, (k >> 8) % 200))
    t_frames_end = s.wire(t_flood_end, b"".join(frames))
    t_end = s.wire(t_frames_end, hp.get_status(250))
    res = s.run(end=t_end + g.cyc(0.02))
    check(res.completed, "gpsim ran to the end")
    check(res.wdt_resets == 0, "no watchdog message from gpsim")

    by_seq = {}
    for f in res.frames:
        by_seq.setdefault(f.seq, []).append(f)
    missing = [q for q in seqs if not any(f.type in (hp.ENCODERS, hp.STATUS) for f in by_seq.get(q, []))]
    check(not missing, f"every request inside the flood answered ({len(seqs)}), missing: {missing[:10]}")

    # the wheels: neutral by the command timeout, between 100 and 120 ms
    fast = [c for c, w in res.pulses(0) if abs(g.us(w) - 1700) <= 2]
    neutral = [c for c, w in res.pulses(0) if c > t_cmd and abs(g.us(w) - 1500) <= 2]
    if fast and neutral:
        stop_ms = (neutral[0] - t_cmd) / g.FCY * 1e3
        check(
            100 <= stop_ms <= 121, f"wheels neutral {stop_ms:.1f} ms after the SET_SPEED while noise flooded"
        )
        check(all(c < neutral[0] for c in fast), "no driving pulse after the stop")
        print(f"  noise flood: wheels neutral {stop_ms:.1f} ms after the SET_SPEED (timeout 100 ms)")
    else:
        check(False, f"driving pulses, then neutral ones: {len(fast)} {len(neutral)}")

    servo_on_time(res, g.cyc(0.06), t_end, "flood")
    heartbeat_on_time(res, g.cyc(0.06), t_end, "flood")
    acks = sum(1 for f in res.frames if f.type == hp.ACK)
    ack_seqs = [f.seq for f in res.frames if f.type == hp.ACK][3:]
    want = [k & 0xFF for k in range(n4)]
    first_diff = next((i for i, (a, b) in enumerate(zip(ack_seqs, want)) if a != b), None)
    check(
        acks == 3 + n4,
        f"back-to-back SET_SPEED frames all answered: {acks - 3} of {n4} (first missing at {first_diff})",
    )
    last = by_seq.get(250, [None])[-1]
    sd = last.decode() if last is not None and last.type == hp.STATUS else {}
    check(sd.get("rx_overflows") == 0, f"no received byte lost: {sd}")
    check(sd.get("reset_cause") == 0 and sd.get("boot_id") == 1, f"still the first boot: {sd}")
    check(sd.get("retries") == 0, f"no frame taken for a retry: {sd}")
    print(
        f"  {len(stream) + len(frames) * 10} bytes at full rate over {(t_end - t_cmd) / g.FCY:.1f} s: "
        f"{len(seqs)} requests inside the flood answered, {acks - 3} ACKs for {n4} SET_SPEED, status {sd}"
    )


def split_frame(s, t, f, at, gap_s):
    """Frame f onto RC7 from cycle t, with a gap of gap_s between byte at-1 and at."""
    t = s.wire(t, f[:at])
    return s.wire(t + g.cyc(gap_s), f[at:])


def test_gaps(cod):
    s = g.Scenario(cod)
    t = s.wire(g.cyc(0.02), hp.ping(1))
    cases = []  # (seq, gap [s], timeout [ms], accepted)
    seq = 10
    for timeout_ms, gaps in (
        (5, (0.001, 0.0045, 0.0055, 0.010)),
        (20, (0.010, 0.015, 0.0195, 0.0205, 0.025)),
    ):
        if timeout_ms != 5:
            t = s.wire(t + g.cyc(0.03), hp.set_interbyte(2, timeout_ms))
        for gap in gaps:
            for phase in range(8):
                # gaps at 8 phases against the 20 ms servo frame (2.5 ms apart)
                start = t + g.cyc(0.03) + g.cyc(0.0025) * phase
                f = hp.ping(seq) if seq % 2 else hp.get_encoders(seq)
                at = 1 + seq % 5
                t = split_frame(s, start, f, at, gap)
                cases.append((seq, gap, timeout_ms, gap * 1e3 + 0.087 < timeout_ms, f[at:].count(hp.SOF)))
                seq += 1
    t = s.wire(t + g.cyc(0.03), hp.get_status(250))
    res = s.run(end=t + g.cyc(0.01))
    check(res.completed, "gpsim ran to the end")
    got = {f.seq for f in res.frames}
    bad = [(q, gap, tmo) for q, gap, tmo, ok, _ in cases if (q in got) != ok]
    check(not bad, f"frames with gaps under the timeout answered, over it dropped: wrong {bad[:8]}")
    st = [f for f in res.frames if f.seq == 250]
    sd = st[0].decode() if st else {}
    # a dropped frame counts once, and once more for each start byte in its
    # tail (a candidate of its own, dropped too)
    dropped = sum(1 + c[4] for c in cases if not c[3])
    check(sd.get("frames_bad") == dropped, f"{dropped} dropped candidates counted: {sd}")
    for tmo in (5, 20):
        acc = sorted({gap * 1e3 for _, gap, tm, ok, _ in cases if tm == tmo and ok})
        rej = sorted({gap * 1e3 for _, gap, tm, ok, _ in cases if tm == tmo and not ok})
        print(f"  inter-byte timeout {tmo} ms: gaps {acc} ms accepted, {rej} ms dropped, 8 phases each")


def test_phases(cod):
    s = g.Scenario(cod)
    s.log_regs = ["_TXREG"]
    t = s.wire(g.cyc(0.02), hp.servo_power(1, 1))
    runs = []  # (timeout, phase, end of the command's last byte)
    seq = 10
    for tmo in (20, 100, 500):
        t = s.wire(t + g.cyc(0.01), hp.set_timeout(seq, tmo))
        seq += 1
        for phase in range(8):
            start = t + g.cyc(0.03) + g.cyc(0.0025) * phase + 137 * phase
            end = s.wire(start, hp.set_speed(seq, 200, 200))
            runs.append((tmo, phase, end, seq))
            seq += 1
            t = end + g.cyc(tmo / 1e3 + 0.03)
    res = s.run(end=t + g.cyc(0.01))
    check(res.completed, "gpsim ran to the end")
    acked = {f.seq for f in res.frames if f.type == hp.ACK}
    tx = [c for c, _ in g.parse_writes(res.log_text, "_TXREG")]
    worst = {}
    for tmo, phase, end, q in runs:
        check(q in acked, f"SET_SPEED {q} acknowledged")
        acc = next((c for c in tx if c >= end), end)  # the reply starts once it was executed
        for bit, name, drive in ((0, "left", 1700), (1, "right", 1300)):
            until = end + g.cyc(tmo / 1e3 + 0.03)  # the next command comes later
            ps = [(c, g.us(w)) for c, w in res.pulses(bit) if end < c < until]
            first_neutral = next((c for c, w in ps if abs(w - 1500) <= 2), None)
            driving = [c for c, w in ps if abs(w - drive) <= 2]
            if first_neutral is None:
                check(False, f"{tmo} ms phase {phase} {name}: no neutral pulse")
                continue
            ms = (first_neutral - end) / g.FCY * 1e3
            hi = (acc - end) / g.FCY * 1e3 + tmo + 20
            before = [c for c, w in ps if c < first_neutral]
            check(
                tmo <= ms <= hi and all(abs(w - drive) <= 2 for c, w in ps if c < first_neutral) and before,
                f"{tmo} ms phase {phase} {name}: first neutral pulse {ms:.2f} ms after the command, "
                f"in [{tmo}, {hi:.2f}], {len(before)} driving pulses before it",
            )
            check(
                all(c < first_neutral for c in driving),
                f"{tmo} ms phase {phase} {name}: no driving pulse after",
            )
            lo_err, hi_err = worst.get(tmo, (99, -99))
            worst[tmo] = (min(lo_err, ms - tmo), max(hi_err, ms - tmo))
    for tmo, (a, b) in worst.items():
        print(
            f"  timeout {tmo} ms: first neutral pulse {a:+.2f}..{b:+.2f} ms after the deadline over 8 phases x 2 wheels"
        )


def test_reset(cod):
    s = g.Scenario(cod)
    s.send(g.cyc(0.02), hp.servo_power(1, 1) + hp.set_timeout(2, 60000) + hp.set_speed(3, 100, 100))
    s.pulses("portb1", g.cyc(0.04) + 600, 20, g.cyc(0.001))
    s.send(g.cyc(0.07), hp.get_encoders(4) + hp.ping(5))
    t_reset = g.cyc(0.08)
    s.events.append((t_reset, ["reset"]))  # gpsim's processor reset (a power-on reset)
    s.send(g.cyc(0.13), hp.get_encoders(6) + hp.get_status(7) + hp.ping(8) + hp.set_speed(9, 100, 100))
    res = s.run(end=g.cyc(0.16))
    check(res.completed, "gpsim ran to the end")
    e1, v1, e2, st, v2, sp = replies(res, [4, 5, 6, 7, 8, 9])
    d1 = e1.decode() if e1 else {}
    d2 = e2.decode() if e2 else {}
    sd = st.decode() if st else {}
    b1 = v1.decode().get("boot_id") if v1 else None
    b2 = v2.decode().get("boot_id") if v2 else None
    check(d1.get("left") == 20 and d1.get("boot_id") == b1, f"before the reset: 20 pulses, boot {b1}: {d1}")
    check(
        b1 is not None and d2.get("boot_id") == sd.get("boot_id") == b2 == (b1 + 1) & 0xFFFF,
        f"a new boot id in ENCODERS, STATUS and VERSION after the reset: {b1} -> {d2.get('boot_id')}, "
        f"{sd.get('boot_id')}, {b2}",
    )
    check(d2.get("left") == 0 and d2.get("right") == 0, f"counts restarted: {d2}")
    ts = d2.get("timestamp_us", 1 << 31)
    check(ts < (g.cyc(0.13) - t_reset) / g.FCY * 1e6, f"clock restarted: {ts} us")
    check(not (sd.get("flags", 1) & hp.FLAG_SERVO_POWER) and sd.get("timeout_ms") == 500, f"boot state: {sd}")
    check(
        sp is not None and sp.type == hp.ERROR and sp.decode()["code"] == hp.ERR_POWER_OFF,
        f"driving refused until the host sets the base up again: {sp}",
    )
    late = [c for c, _ in res.pulses(0) if c > t_reset + g.cyc(0.001)]
    check(not late, f"no servo pulse after the reset: {late[:3]}")
    print(f"  reset: boot {b1} -> {b2}, counts {d1.get('left')} -> {d2.get('left')}, clock {ts} us after")


def test_intlatch(_cod):
    import re
    import subprocess
    import tempfile

    asm = os.path.join(os.path.dirname(os.path.abspath(__file__)), "int_latch.asm")
    n, period, busy_cycles, t0_period = 1000, 1777, 600, 2048
    counts = {}
    with tempfile.TemporaryDirectory(prefix="hmv-intlatch-") as d:
        for busy in (0, 1):
            out = os.path.join(d, f"busy{busy}.hex")
            subprocess.run(["gpasm", f"-DBUSY={busy}", "-o", out, asm], check=True, capture_output=True)
            s = g.Scenario(out[:-4] + ".cod")
            s.log_latd = False
            s.pulses("portb1", 5000, n, period, high=300)
            end = 5000 + n * period + 5000
            stc = os.path.join(d, "t.stc")
            with open(stc, "w") as f:
                f.write(s.script("/dev/null", end).replace("echo @@END", "echo @@END\nreg(0x20)\nreg(0x21)"))
            text = subprocess.run(
                ["gpsim", "-i", "-c", stc], capture_output=True, text=True, timeout=300, check=False
            ).stdout
            regs = dict(re.findall(r"REG02([01])\S* = \$([0-9a-fA-F]+)", text))
            counts[busy] = int(regs.get("1", "0"), 16) * 256 + int(regs.get("0", "0"), 16)
    lost = n - counts[1]
    check(counts[0] == n, f"no high-priority routine: {counts[0]} of {n} edges counted")
    frac = busy_cycles / t0_period
    check(
        abs(lost / n - frac) < 0.05,
        f"high-priority routine busy {100 * frac:.0f} % of the time: {lost} of {n} edges lost in gpsim",
    )
    print(
        f"  gpsim: {counts[0]}/{n} edges counted without, {counts[1]}/{n} with a high routine busy {100 * frac:.0f} %"
    )


TESTS = {
    "servo": test_servo,
    "encoders": test_encoders,
    "uart": test_uart,
    "timeout": test_timeout,
    "flood": test_flood,
    "gaps": test_gaps,
    "phases": test_phases,
    "reset": test_reset,
    "intlatch": test_intlatch,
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
    check.name = f"test_gpsim {argv[2]}"
    return check.summary()


if __name__ == "__main__":
    sys.exit(main(sys.argv))
