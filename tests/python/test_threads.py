"""Bound classes whose calls release the GIL, shared by real threads: each gives what a
private object (or a sequential call) gives, whatever the interleaving."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from harmonav import nav, optim, presets, sim, vision
from harmonav.sim import Plant, Pose, Reference, SimulationOptions

THREADS = 8


def _in_threads(fn, items, rounds: int = 3):
    with ThreadPoolExecutor(THREADS) as pool:
        return [list(pool.map(fn, items)) for _ in range(rounds)]


def _frames(seed: int = 0) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    # sizes differ, so that a shared object's buffers would be reallocated under another thread
    shapes = [(240, 320, 3), (61, 97), (480, 640, 3), (7, 5), (240, 320), (333, 211, 3)]
    return [rng.integers(0, 256, size=s, dtype=np.uint8) for s in shapes for _ in range(4)]


def test_a_shared_pipeline_gives_each_thread_its_own_binary():
    frames = _frames()
    expected = [vision.Pipeline().run(f) for f in frames]
    shared = vision.Pipeline()
    for got in _in_threads(shared.run, frames):
        for g, e in zip(got, expected, strict=True):
            np.testing.assert_array_equal(g, e)
    stages = _in_threads(lambda f: shared.run_stages(f)["binary"], frames, rounds=1)[0]
    for g, e in zip(stages, expected, strict=True):
        np.testing.assert_array_equal(g, e)


def test_a_shared_renderer_gives_each_thread_its_frame():
    world = nav.example_world("environment_1")
    camera = nav.default_camera()
    poses = [Pose(x=0.1 * k, y=0.2 * k, phi=1.5 + 0.05 * k) for k in range(16)]
    expected = [nav.Renderer(camera).render(world, p) for p in poses]
    shared = nav.Renderer(camera)
    for got in _in_threads(lambda p: shared.render(world, p), poses):
        for g, e in zip(got, expected, strict=True):
            np.testing.assert_array_equal(g, e)


def test_a_shared_image_planner_plans_each_binary():
    camera = nav.default_camera()
    rng = np.random.default_rng(3)
    binaries = []
    for k in range(16):  # free floor with random blocks: every plan differs
        b = np.full((camera.height, camera.width), 255, np.uint8)
        for _ in range(1 + k % 5):
            r, c = rng.integers(0, camera.height - 40), rng.integers(0, camera.width - 40)
            b[r : r + rng.integers(10, 60), c : c + rng.integers(10, 80)] = 0
        binaries.append(b)
    goals = [np.array([rng.uniform(-2, 2), rng.uniform(1, 4)]) for _ in binaries]
    expected = [vision.ImagePlanner(camera).plan(b, g) for b, g in zip(binaries, goals, strict=True)]
    assert len({round(p.cost, 9) for p in expected}) > 4
    shared = vision.ImagePlanner(camera)
    for got in _in_threads(lambda bg: shared.plan(*bg), list(zip(binaries, goals, strict=True)), rounds=4):
        for g, e in zip(got, expected, strict=True):
            assert (g.status, g.cost) == (e.status, e.cost)
            np.testing.assert_array_equal(g.waypoints, e.waypoints)


def test_a_shared_navigator_runs_the_same_navigation_in_every_thread():
    world = nav.example_world("environment_1")
    pair = nav.default_controllers()
    cfg = nav.default_config(controllers=pair)
    cfg.loop.time_limit = 20.0
    navigator = nav.Navigator(world, pair, nav.default_camera(), cfg)
    expected = navigator.run()
    for got in _in_threads(lambda _: navigator.run(), range(4), rounds=1):
        for r in got:
            assert (r.outcome, len(r.steps), r.iae) == (expected.outcome, len(expected.steps), expected.iae)


def test_a_shared_controller_and_plant_simulate_alike_in_threads():
    controller = presets.axis_controller(mf_count=5)
    plant, ref = Plant.integrator(), Reference.sine(amplitude=1.0, omega=0.1)
    options = [SimulationOptions(t_final=200.0 + 10 * k, dt=0.1) for k in range(8)]
    expected = [sim.simulate(controller, plant, ref, o).iae for o in options]
    for got in _in_threads(lambda o: sim.simulate(controller, plant, ref, o).iae, options):
        assert got == expected


@pytest.mark.parametrize("name", ["DyHS", "GA", "PSO"])
def test_a_shared_optimiser_and_problem_give_each_seed_its_result(name):
    opt = optim.make_optimizer(name, iterations=60)
    problem = optim.TestProblem(function=optim.TestFunction.rastrigin, dimension=4)
    expected = [opt.minimize(problem, seed=s).best_cost for s in range(8)]
    for got in _in_threads(lambda s: opt.minimize(problem, seed=s, threads=2).best_cost, range(8)):
        assert got == expected
