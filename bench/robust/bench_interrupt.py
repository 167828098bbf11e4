"""Ctrl-C response time of the long C++ calls from Python: for each case of
tests/python/test_interrupt.py (simulate, design, optimiser, navigation, navigation in
threads, benchmark), a child process starts the call, SIGINT is sent 0.5 s into it and
the time to its KeyboardInterrupt is measured; every try also checks that the objects
stay usable. Prints the median and the worst of N tries per case, in milliseconds.

Usage: .venv/bin/python bench/robust/bench_interrupt.py [--tries N] [--case NAME ...]
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import statistics

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _test_module():
    path = os.path.join(ROOT, "tests", "python", "test_interrupt.py")
    spec = importlib.util.spec_from_file_location("test_interrupt", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main() -> int:
    t = _test_module()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tries", type=int, default=10, help="tries per case")
    ap.add_argument("--case", nargs="+", choices=sorted(t.CASES), default=sorted(t.CASES))
    args = ap.parse_args()
    print(f"machine: {platform.node()}, {os.cpu_count()} cores; {args.tries} tries per case")
    print("| call | median [ms] | worst [ms] | bound [ms] |")
    print("| --- | --- | --- | --- |")
    for case in args.case:
        ms = [1000.0 * t._latency(case) for _ in range(args.tries)]
        print(
            f"| {case} | {statistics.median(ms):.1f} | {max(ms):.1f} | {1000 * t.LATENCY:.0f} |", flush=True
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
