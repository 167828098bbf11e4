"""Round trip through the FIL bench with the Python driver (pyserial).

Usage: python bench/robot/bench_python_driver.py PTY [requests]
"""

import sys
import time

import numpy as np

from harmonav.robot import Robot


def main() -> None:
    path = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 5000
    robot = Robot(path)
    robot.servo_power(True)
    robot.set_timeout(60000)
    cases = {
        "PING": robot.ping,
        "SET_SPEED": lambda: robot.set_speed(50, 50),
        "GET_ENCODERS": robot.encoders,
        "GET_STATUS": robot.status,
    }
    print(f"{'request':14s} {'median':>10s} {'p99':>10s} {'max':>10s}   ({n} requests each)")
    for name, call in cases.items():
        for _ in range(100):
            call()
        us = np.empty(n)
        for i in range(n):
            t0 = time.perf_counter()
            call()
            us[i] = (time.perf_counter() - t0) * 1e6
        print(f"{name:14s} {np.median(us):8.1f} us {np.percentile(us, 99):8.1f} us {us.max():8.1f} us")
    robot.stop()
    robot.close()


if __name__ == "__main__":
    main()
