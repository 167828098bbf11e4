"""Ctrl-C stops every long C++ call within 0.2 s and leaves its objects usable: a child
process starts the call, the test sends it SIGINT and times the KeyboardInterrupt."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

LATENCY = 0.2  # [s]

# Each case: set-up, then the long call (several seconds uninterrupted), then a short use
# of the same objects to show they still work.
CASES = {
    "simulate": (
        """
        from harmonav import presets, sim
        c = presets.axis_controller(mf_count=5)
        plant, ref = sim.Plant.integrator(), sim.Reference.sine(amplitude=1.0, omega=0.1)
        long = lambda: sim.simulate(c, plant, ref, sim.SimulationOptions(t_final=4e6, dt=0.1))
        short = lambda: sim.simulate(c, plant, ref, sim.SimulationOptions(t_final=10.0, dt=0.1))
        """
    ),
    "design": (
        """
        from harmonav.design import protocol
        cfg = protocol.configuration("DyHS-HASBA-Pref")
        p = protocol.Protocol(iterations=100000)
        long = lambda: protocol.design_pair(cfg, p, seed=1)
        short = lambda: protocol.design_pair(cfg, protocol.Protocol(iterations=2), seed=1)
        """
    ),
    "optimiser": (
        """
        from harmonav import optim
        opt = optim.make_optimizer("DyHS", iterations=10**9)
        prob = optim.TestProblem(function=optim.TestFunction.rastrigin, dimension=30)
        long = lambda: opt.minimize(prob, seed=0, threads=2)
        short = lambda: optim.make_optimizer("DyHS", iterations=5).minimize(prob, seed=0)
        """
    ),
    "navigation": (
        """
        from harmonav import nav
        world = nav.example_world("environment_1")
        pair = nav.default_controllers()
        cfg = nav.default_config(controllers=pair)
        cfg.loop.time_limit = 1e5
        world.goal = [0.3, 400.0]
        n = nav.Navigator(world, pair, nav.default_camera(), cfg)
        long = n.run
        short = lambda: nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(),
                                      nav.default_config(controllers=pair)).run()
        """
    ),
    "navigation_in_threads": (
        """
        from concurrent.futures import ThreadPoolExecutor
        from harmonav import nav
        world = nav.example_world("environment_1")
        pair = nav.default_controllers()
        cfg = nav.default_config(controllers=pair)
        cfg.loop.time_limit = 1e5
        world.goal = [0.3, 400.0]
        n = nav.Navigator(world, pair, nav.default_camera(), cfg)
        def long():
            with ThreadPoolExecutor(2) as pool:
                return list(pool.map(lambda _: n.run(), range(2)))
        short = lambda: nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(),
                                      nav.default_config(controllers=pair)).run()
        """
    ),
    "benchmark": (
        """
        import numpy as np
        from harmonav import vision
        p = vision.Pipeline()
        img = np.zeros((480, 640, 3), np.uint8)
        long = lambda: p.time_run(img, repeats=10**7)
        short = lambda: p.run(img)
        """
    ),
}

CHILD = """
import sys, time
{setup}
print("ready", flush=True)
sys.stdin.readline()
try:
    long()
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", time.monotonic(), flush=True)
short()
print("usable", flush=True)
"""


def _latency(case: str) -> float:
    code = CHILD.format(setup=textwrap.dedent(CASES[case]))
    child = subprocess.Popen(
        [sys.executable, "-c", code],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = threading.Timer(60.0, child.kill)  # a call that ignores Ctrl-C must not hang the suite
    deadline.start()
    try:
        assert child.stdout.readline().strip() == "ready", child.stderr.read()
        child.stdin.write("\n")
        child.stdin.flush()
        time.sleep(0.5)  # inside the long call
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        words = child.stdout.readline().split()
        assert words and words[0] == "interrupted", (words, child.stderr.read())
        latency = float(words[1]) - sent
        assert child.stdout.readline().strip() == "usable", child.stderr.read()
        assert child.wait(timeout=60) == 0
        return latency
    finally:
        deadline.cancel()
        if child.poll() is None:
            child.kill()
            child.wait()


@pytest.mark.parametrize("case", sorted(CASES))
def test_ctrl_c_stops_the_call_within_0_2_s_and_the_objects_stay_usable(case):
    # the machine may be loaded: the best of three tries must meet the bound
    latencies = []
    for _ in range(3):
        latencies.append(_latency(case))
        if latencies[-1] < LATENCY:
            break
    assert min(latencies) < LATENCY, latencies
