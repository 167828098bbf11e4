#!/usr/bin/env python3
"""Firmware benchmarks, standard library only.

    run_bench.py [--build DIR] [--fil PATH] [--json OUT] [--quick]

1. request/reply round trip through the firmware-in-the-loop bench (pty, real
   time): PING and GET_ENCODERS, median and 99th percentile
2. interrupt service time in instruction cycles for the servo (CCP, high
   priority) and encoder (INT1, low priority) interrupts, measured in gpsim
   with execution breakpoints at the vector and at the RETFIE
3. highest encoder pulse rate counted without loss in gpsim (both channels at
   once, servos running)
4. flash and RAM use of the .hex

DIR is the firmware build directory holding harmonav.{hex,cod,map,lst}
(default firmware/build, made by `make -C firmware`); PATH the hmv_fil
executable (default: built here with gcc).
"""

import argparse
import importlib
import itertools
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import termios
import time
import tty

HERE = os.path.dirname(os.path.abspath(__file__))
FW = os.path.normpath(os.path.join(HERE, "..", "..", "firmware"))
sys.path.insert(0, os.path.join(FW, "tests"))
sys.path.insert(0, os.path.join(FW, "tests", "gpsim"))

g = importlib.import_module("gpsim_harness")
hp = importlib.import_module("hmvproto")


def build_fil(out):
    src = [
        os.path.join(FW, p)
        for p in (
            "sim/hmv_fil.c",
            "src/app.c",
            "src/servo.c",
            "src/encoder.c",
            "src/cmd_timeout.c",
            "protocol/hmv_protocol.c",
        )
    ]
    subprocess.run(
        [
            "gcc",
            "-std=c99",
            "-O2",
            "-I" + os.path.join(FW, "protocol"),
            "-I" + os.path.join(FW, "src"),
            *src,
            "-lm",
            "-o",
            out,
        ],
        check=True,
    )
    return out


def pct(xs, q):
    xs = sorted(xs)
    k = min(len(xs) - 1, max(0, round(q / 100.0 * (len(xs) - 1))))
    return xs[k]


def round_trip(fil, n):
    proc = subprocess.Popen([fil, "--speedup", "1"], stdout=subprocess.PIPE, text=True)
    try:
        path = proc.stdout.readline().strip()
        fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(fd)
        termios.tcflush(fd, termios.TCIOFLUSH)
        link = hp.FdLink(fd)
        out = {}
        for name, build in (("ping", hp.ping), ("get_encoders", hp.get_encoders)):
            for _ in range(50):  # warm-up
                link.request(build)
            ts = []
            for _ in range(n):
                t0 = time.perf_counter()
                r = link.request(build)
                ts.append((time.perf_counter() - t0) * 1e6)
                assert r.type in (hp.VERSION, hp.ENCODERS)
            out[name] = {
                "n": n,
                "median_us": statistics.median(ts),
                "p99_us": pct(ts, 99),
                "max_us": max(ts),
            }
        os.close(fd)
        return out
    finally:
        proc.terminate()
        proc.wait(timeout=5)


def break_cycles(out):
    """[(address, cycle)] for each breakpoint hit in gpsim's output: the cycle
    is that of the last instruction executed before the break address."""
    hits = []
    lines = out.splitlines()
    for i, line in enumerate(lines):
        m = re.search(r"Execution at \S+\(0x([0-9a-fA-F]+)\)", line)
        if not m:
            continue
        for nxt in lines[i + 1 : i + 4]:
            c = re.search(r"^0x([0-9A-Fa-f]{16})\s+p18f4550\s+0x([0-9A-Fa-f]+)", nxt)
            if c:
                hits.append((int(m.group(1), 16), int(c.group(1), 16)))
                break
    return hits


def isr_cycles(build, which, runs, source="encoder"):
    """Cycles of the interrupt routine `which` per entry; for isr_low the
    interrupt comes from encoder pulses (source "encoder") or from received
    EUSART bytes ("uart")."""
    isr = g.isr_ranges(os.path.join(build, "harmonav.map"), os.path.join(build, "harmonav.lst"))[which]
    s = g.Scenario(os.path.join(build, "harmonav.cod"))
    s.log_latd = False
    s.send(
        g.cyc(0.01),
        hp.servo_power(1, 1) + hp.set_timeout(2, 60000) + hp.set_speed(3, 100, 100),
    )
    if which == "isr_low" and source == "encoder":
        s.pulses("portb1", g.cyc(0.03) + 777, 200, g.cyc(0.0005))
    base = s.script("/dev/null", g.cyc(0.03)).replace("echo @@END\nquit\n", "")
    tx = []
    if which == "isr_low" and source == "uart":
        # bytes that start no frame: the receive interrupt alone
        tx = [f"U1.tx = 0x{b:02X}" for b in range(1, 2 * runs + 2)]
    lines = (
        [base, f"break e 0x{isr['vector']:x}", f"break e 0x{isr['retfie']:x}"]
        + tx
        + ["run"] * (2 * runs)
        + ["quit"]
    )
    with tempfile.TemporaryDirectory() as d:
        stc = os.path.join(d, "isr.stc")
        with open(stc, "w") as f:
            f.write("\n".join(lines) + "\n")
        out = g.run_gpsim(stc, timeout=300)
    hits = break_cycles(out)
    durs = []
    for (a1, c1), (a2, c2) in itertools.pairwise(hits):
        if a1 == isr["vector"] and a2 == isr["retfie"]:
            # +2: the 2-cycle instruction before RETFIE, +2: RETFIE itself
            durs.append(c2 - c1 + 4)
    return durs


def encoder_rate(build, rates_khz, duration_s=0.05):
    results = []
    for khz in rates_khz:
        period = round(g.FCY / (khz * 1000.0))
        n = int(duration_s * khz * 1000)
        s = g.Scenario(os.path.join(build, "harmonav.cod"))
        s.log_latd = False
        s.send(
            g.cyc(0.01),
            hp.servo_power(1, 1) + hp.set_timeout(2, 60000) + hp.set_speed(3, 100, 100),
        )
        t0 = g.cyc(0.03)
        s.pulses("portb1", t0, n, period)
        s.pulses("portb2", t0 + period // 3, n, period)
        t_end = t0 + n * period + g.cyc(0.002)
        s.send(t_end, hp.get_encoders(4))
        res = s.run(end=t_end + g.cyc(0.01))
        enc = [f for f in res.frames if f.seq == 4]
        d = enc[0].decode() if enc else {"left": -1, "right": -1}
        results.append(
            {
                "khz": khz,
                "pulses": n,
                "left": d["left"],
                "right": d["right"],
                "lost": 2 * n - d["left"] - d["right"],
            }
        )
    return results


def uart_response(build):
    """Cycles from the receive interrupt storing a request's last byte to the
    first reply byte written to TXREG, for a few request types."""
    s = g.Scenario(os.path.join(build, "harmonav.cod"))
    s.log_latd = False
    s.log_regs = ["_uart_rx_head", "_TXREG"]
    reqs = [
        ("ping", hp.ping(1)),
        ("set_speed", hp.set_speed(2, 0, 0)),
        ("get_encoders", hp.get_encoders(3)),
        ("get_status", hp.get_status(4)),
    ]
    at = [g.cyc(0.02 + 0.01 * i) for i in range(len(reqs))]
    for t, (_, f) in zip(at, reqs, strict=True):
        s.send(t, f)
    res = s.run(end=at[-1] + g.cyc(0.01))
    rx = g.parse_writes(res.log_text, "_uart_rx_head")
    tx = g.parse_writes(res.log_text, "_TXREG")
    out = {}
    for i, (name, f) in enumerate(reqs):
        end = at[i + 1] if i + 1 < len(at) else res.end
        stored = [c for c, _ in rx if at[i] <= c < end]
        if len(stored) < len(f):
            continue
        last = stored[len(f) - 1]
        first_tx = [c for c, _ in tx if last <= c < end]
        if first_tx:
            out[name] = first_tx[0] - last
    return out


def symbol_address(map_path, name):
    """Data-space address of a variable from the gplink map."""
    m = re.search(
        r"^\s*" + re.escape(name) + r"\s+0x([0-9a-f]+)\s+data", hp.read_text(map_path), re.MULTILINE
    )
    return int(m.group(1), 16)


def byte_cost(build, batches=8, ring=64):
    """Main-loop cycles per received byte, measured without the line's pace:
    gpsim writes `ring` bytes straight into the EUSART receive ring (and moves
    its head) at once, and the main loop's reads of the ring (`log w
    _uart_rx_tail`) are timed while it drains the backlog. Contents: random
    bytes, 0xA5 bytes (each a candidate frame start) and back-to-back valid
    SET_SPEED frames (each answered with an ACK). The receive interrupt's own
    cycles per byte come on top (isr_cycles(..., "uart"))."""
    import random

    rng = random.Random(1042)
    buf = symbol_address(os.path.join(build, "harmonav.map"), "_uart_rx_buf")
    frames = b"".join(hp.set_speed(100 + i, 0, 0) for i in range(ring // 10))
    kinds = {
        "random": lambda: bytes(rng.randrange(256) for _ in range(ring)),
        "0xA5": lambda: bytes([0xA5] * ring),
        "A5 18 (LEN 24 candidates, bad CRC)": lambda: bytes([0xA5, 0x18] * (ring // 2)),
        "A5 01 (LEN 1 candidates, bad CRC)": lambda: bytes([0xA5, 0x01] * (ring // 2)),
        "set_speed frames": lambda: frames + bytes(ring - len(frames)),
    }
    out = {}
    for kind, make in kinds.items():
        s = g.Scenario(os.path.join(build, "harmonav.cod"))
        s.log_latd = False
        s.log_regs = ["_uart_rx_tail"]
        starts = []
        for k in range(batches):
            t = g.cyc(0.02) + k * g.cyc(0.01)
            data = make()
            lines = [f"reg(0x{buf + i:x}) = 0x{b:02x}" for i, b in enumerate(data)]
            lines.append(f"_uart_rx_head = {((k + 1) * ring) & 0xFF}")
            s.events.append((t, lines))
            starts.append(t)
        res = s.run(end=starts[-1] + g.cyc(0.01))
        tw = g.parse_writes(res.log_text, "_uart_rx_tail")
        tails = [c for c, _ in tw]
        per = []
        for t in starts:
            w = [c for c in tails if t <= c < t + g.cyc(0.01)]
            if len(w) == ring:
                # from the poke to the last read: the pass that notices the
                # backlog counts too
                per.append((w[-1] - t) / ring)
        # valid frames: replies seen
        answered = len([f for f in res.frames if f.type == hp.ACK])
        out[kind] = {"cycles_per_byte": per, "acks": answered, "batches": batches}
    return out


def machine():
    info = {"nproc": os.cpu_count(), "platform": platform.platform()}
    try:
        info["lscpu"] = subprocess.run(
            ["lscpu"], capture_output=True, text=True, check=False
        ).stdout.splitlines()[:10]
    except OSError:
        pass
    return info


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(FW, "build"))
    ap.add_argument("--fil")
    ap.add_argument("--json")
    ap.add_argument("--quick", action="store_true", help="fewer samples")
    a = ap.parse_args()

    out = {"machine": machine()}
    with tempfile.TemporaryDirectory() as d:
        fil = a.fil or build_fil(os.path.join(d, "hmv_fil"))
        out["round_trip"] = round_trip(fil, 200 if a.quick else 2000)
    for k, v in out["round_trip"].items():
        print(
            f"round trip {k:13s}: median {v['median_us']:7.1f} us, p99 {v['p99_us']:7.1f} us, "
            f"max {v['max_us']:7.1f} us (n={v['n']})"
        )

    hi = isr_cycles(a.build, "isr_high", 8)
    lo = isr_cycles(a.build, "isr_low", 8)
    out["isr_cycles"] = {"servo_high": hi, "encoder_low": lo}
    for name, xs in (("servo (CCP, high)", hi), ("encoder (INT1, low)", lo)):
        if xs:
            print(f"ISR {name:20s}: {min(xs)}..{max(xs)} cycles = {min(xs) / 12:.1f}..{max(xs) / 12:.1f} us")

    rx = isr_cycles(a.build, "isr_low", 8, source="uart")
    out["isr_cycles"]["uart_rx_low"] = rx
    if rx:
        print(
            f"ISR {'EUSART receive (low)':20s}: {min(rx)}..{max(rx)} cycles = {min(rx) / 12:.1f}..{max(rx) / 12:.1f} us"
        )
    bc = byte_cost(a.build)
    out["byte_cost"] = bc
    for k, v in bc.items():
        xs = sorted(v["cycles_per_byte"])
        if xs:
            tot = statistics.median(xs) + (max(rx) if rx else 0)
            print(
                f"main loop per byte, {k:36s}: median {statistics.median(xs):6.0f} cycles, max {max(xs):6.0f}"
                f" (+ receive ISR = {tot:.0f} of {g.UART_BYTE_CYCLES - 1} cycles per byte at 115200)"
            )

    resp = uart_response(a.build)
    out["uart_response_cycles"] = resp
    for k, v in resp.items():
        print(
            f"EUSART response {k:13s}: {v} cycles = {v / 12:.1f} us (last request byte stored -> first reply byte)"
        )

    rates = [5, 10, 20, 25, 30, 40, 50] if not a.quick else [10, 30, 50]
    er = encoder_rate(a.build, rates)
    out["encoder_rate"] = er
    ok = [r["khz"] for r in er if r["lost"] == 0]
    for r in er:
        print(
            f"encoders {r['khz']:5.1f} kHz x2: {r['left']}/{r['pulses']} + {r['right']}/{r['pulses']}, lost {r['lost']}"
        )
    out["encoder_max_lossless_khz"] = max(ok) if ok else None

    mem = subprocess.run(
        [
            sys.executable,
            os.path.join(FW, "tools", "mem_report.py"),
            os.path.join(a.build, "harmonav.hex"),
            os.path.join(a.build, "harmonav.map"),
            "--json",
        ],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    out["memory"] = json.loads(mem)
    print(
        f"flash {out['memory']['flash_bytes']} / 32768 bytes, RAM {out['memory']['ram_bytes']} / 2048 bytes"
    )
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
