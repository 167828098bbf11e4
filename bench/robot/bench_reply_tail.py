#!/usr/bin/env python3
"""The reply latency tail of the firmware-in-the-loop bench, and its cause.

    bench_reply_tail.py [--fil PATH] [-n N]

Three probes, interleaved request by request so that they share the machine's
load:

1. FIL: a PING to ``harmonav-fil`` over its pseudo-terminal, wait for the
   VERSION reply (what the drivers see);
2. echo: the same 6 bytes to a 30-line C program that echoes them back over a
   pseudo-terminal of its own (the operating system's part: two wake-ups and
   two pty transfers, no firmware logic);
3. timer: ``select`` with a 1 ms timeout on nothing, the overshoot (the
   scheduler's wake-up latency alone).

Prints median, p99, p99.9 and max of each [us] and the load average. When the
FIL's tail follows the echo's and the timer's, it is the machine's, not the
bench's. Standard library, gcc.
"""

import argparse
import os
import select
import shutil
import statistics
import subprocess
import sys
import sysconfig
import tempfile
import time
import tty

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "firmware", "tests"))
import hmvproto as hp  # noqa: E402

ECHO_C = r"""
#define _DEFAULT_SOURCE
#define _XOPEN_SOURCE 600
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>
int main(void) {
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0 || grantpt(m) || unlockpt(m)) return 1;
    int s = open(ptsname(m), O_RDWR | O_NOCTTY); /* held open: no hang-up between clients */
    struct termios t;
    tcgetattr(s, &t);
    cfmakeraw(&t);
    tcsetattr(s, TCSANOW, &t);
    printf("%s\n", ptsname(m));
    fflush(stdout);
    unsigned char b[256];
    for (;;) {
        ssize_t n = read(m, b, sizeof b);
        if (n <= 0) return 0;
        if (write(m, b, (size_t)n) != n) return 1;
    }
}
"""


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, max(0, round(q / 100.0 * (len(xs) - 1))))]


def open_raw(path):
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
    tty.setraw(fd)
    return fd


def round_trip(fd, data, want):
    t0 = time.perf_counter()
    os.write(fd, data)
    got = b""
    while len(got) < want:
        r, _, _ = select.select([fd], [], [], 1.0)
        if not r:
            raise TimeoutError("no reply within 1 s")
        got += os.read(fd, 256)
    return (time.perf_counter() - t0) * 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fil", help="harmonav-fil (default: the one installed with the package)")
    ap.add_argument("-n", type=int, default=5000)
    a = ap.parse_args()
    fil = a.fil or shutil.which(
        "harmonav-fil", path=os.pathsep.join([sysconfig.get_path("scripts"), os.environ.get("PATH", "")])
    )
    if not fil:
        sys.exit("bench_reply_tail: harmonav-fil not found (--fil PATH)")
    with tempfile.TemporaryDirectory(prefix="hmv-tail-") as d:
        src, exe = os.path.join(d, "echo.c"), os.path.join(d, "echo")
        with open(src, "w") as f:
            f.write(ECHO_C)
        subprocess.run(["gcc", "-O2", "-o", exe, src], check=True)
        procs = [
            subprocess.Popen([fil, "--stay"], stdout=subprocess.PIPE, text=True),
            subprocess.Popen([exe], stdout=subprocess.PIPE, text=True),
        ]
        try:
            fil_fd, echo_fd = (open_raw(p.stdout.readline().strip()) for p in procs)
            ping = hp.ping(1)
            reply = len(hp.frame(hp.VERSION, 1, bytes(hp.PAYLOAD_LEN[hp.VERSION])))
            load0 = os.getloadavg()
            out = {"FIL PING -> VERSION": [], "echo (pty, C)": [], "timer (select 1 ms)": []}
            for i in range(a.n):
                ping = hp.ping(i & 0xFF)
                out["FIL PING -> VERSION"].append(round_trip(fil_fd, ping, reply))
                out["echo (pty, C)"].append(round_trip(echo_fd, ping, len(ping)))
                t0 = time.perf_counter()
                select.select([], [], [], 0.001)
                out["timer (select 1 ms)"].append((time.perf_counter() - t0) * 1e6 - 1000.0)
            load1 = os.getloadavg()
        finally:
            for p in procs:
                p.terminate()
                p.wait(timeout=5)
    print(f"{a.n} requests each, load average {load0[0]:.1f} -> {load1[0]:.1f} on {os.cpu_count()} cores")
    print(f"{'probe':22s} {'median':>10s} {'p99':>10s} {'p99.9':>10s} {'max':>10s}  [us]")
    for k, v in out.items():
        print(f"{k:22s} {statistics.median(v):10.1f} {pct(v, 99):10.1f} {pct(v, 99.9):10.1f} {max(v):10.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
