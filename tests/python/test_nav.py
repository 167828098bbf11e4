"""harmonav.nav: worlds, the loop, metrics and the commands."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import harmonav
from harmonav import nav
from harmonav.cli.main import main
from harmonav.sim import Pose


def simple_world():
    w = nav.World(name="simple", start=Pose(x=0.0, y=0.0, phi=math.pi / 2), goal=np.array([0.2, 3.5]))
    w.obstacles = [nav.Obstacle(shape=nav.Shape.cylinder, position=np.array([0.1, 1.7]), radius=0.2)]
    return w


@pytest.mark.parametrize("planner", ["floor_map", "image"])
@pytest.mark.parametrize("feedback", ["odometry", "true_pose"])
def test_a_short_navigation_reaches_the_goal(planner, feedback):
    cfg = nav.default_config(robot_width=0.35, planner=planner, feedback=feedback)
    r = nav.Navigator(simple_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message
    assert r.success and r.min_clearance > 0
    steps = r.steps
    assert np.hypot(steps["x"][-1] - 0.2, steps["y"][-1] - 3.5) <= 0.3 + 0.05
    assert r.iae > 0 and r.path_length > 3.0 and r.score > 0


def test_reference_speed_follows_the_controllers_design_range():
    slow = nav.default_controllers(rate_range=0.12)
    cfg = nav.default_config(robot_width=0.35)
    r = nav.Navigator(simple_world(), slow, nav.default_camera(), cfg).run()
    assert r.reference_speed == pytest.approx(0.12)
    assert r.outcome == nav.Outcome.reached_goal, r.message
    cfg.loop.auto_speed = False
    assert nav.Navigator(
        simple_world(), slow, nav.default_camera(), cfg
    ).run().reference_speed == pytest.approx(nav.RobotSetup().reference_speed)  # the robot's v_ref


def test_the_stall_limit_ends_a_run_without_progress_and_spares_one_with_it():
    slow = nav.default_config(robot_width=0.35)
    slow.loop.auto_speed = False
    slow.loop.speed = 0.01  # 0.1 m in 10 s: less than stall_progress
    slow.loop.stall_time = 10.0
    r = nav.Navigator(simple_world(), nav.default_controllers(), nav.default_camera(), slow).run()
    assert r.outcome == nav.Outcome.timeout and "no progress" in r.message
    assert 10.0 <= r.time < 15.0  # long before the 120-s time limit
    brisk = nav.default_config(robot_width=0.35)
    brisk.loop.stall_time = 10.0
    r = nav.Navigator(simple_world(), nav.default_controllers(), nav.default_camera(), brisk).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message
    with pytest.raises(harmonav.ConfigError, match="stall_time"):
        brisk.loop.stall_time = -1.0
        brisk.validate()


def _turns(turns: str, dt: float):
    cfg = nav.default_config(robot_width=0.35, feedback="true_pose")
    cfg.loop.dt = dt
    cfg.track.turns = nav.TurnMode.__members__[turns]
    r = nav.Navigator(simple_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
    s = r.steps
    pivot = np.isin(s["action"], [2, 3])  # robot.WheelAction turn_left, turn_right
    assert pivot.any(), "the run has pivot turns"
    wheel_base = cfg.wheels.wheel_base
    omega = np.abs(s["v_right"] - s["v_left"]) / wheel_base
    turned = np.angle(np.exp(1j * (s["phi"] - s["phi_est"])))  # heading change over the step
    return r, pivot, omega, turned, s["heading_error"]


def test_settled_turns_stop_on_the_heading_and_held_turns_pass_it():
    r, pivot, omega, turned, wanted = _turns("settle", 0.5)
    assert r.outcome == nav.Outcome.reached_goal, r.message
    short = pivot & (np.abs(wanted) < omega * 0.5)  # turns shorter than the step
    assert short.any()
    # turned onto the heading (to the servos' 1-us steps: the wheels turn at what the offset gives)
    assert np.allclose(turned[short], wanted[short], atol=2e-3)
    _, pivot, omega, turned, wanted = _turns("held", 0.5)
    short = pivot & (np.abs(wanted) < omega * 0.5)
    assert short.any()
    assert np.allclose(np.abs(turned[short]), omega[short] * 0.5, atol=2e-3)  # the whole step
    assert (np.abs(turned[short]) > np.abs(wanted[short])).all()  # past the heading


def test_the_first_step_of_a_look_can_feed_forward_the_paths_rate():
    speeds = {}
    for fsr in (False, True):
        cfg = nav.default_config(robot_width=0.35)
        cfg.track.first_step_rate = fsr
        r = nav.Navigator(simple_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
        assert r.outcome == nav.Outcome.reached_goal, r.message
        s = r.steps
        tracking = s["tracking"] > 0
        first = tracking & np.r_[True, s["look"][1:] != s["look"][:-1]]
        speeds[fsr] = np.median(s["speed"][first])
    v_ref = nav.RobotSetup().reference_speed
    assert speeds[False] < 0.05 < 0.7 * v_ref < speeds[True]  # about 0 without, about v_ref with


def dark_floor_world():
    w = simple_world()
    w.floor = nav.FloorStyle(colour=np.array([60, 60, 70]), colour2=np.array([50, 50, 60]))
    w.sky = np.array([200, 200, 200])
    for o in w.obstacles:
        o.colour = np.array([220, 230, 240])
    return w


def test_the_free_side_follows_the_floor_the_robot_starts_on():
    from harmonav import vision

    cam = nav.default_camera()
    dark = nav.Renderer(cam).render(dark_floor_world(), Pose(x=0.0, y=0.0, phi=math.pi / 2), 0.0)
    light = nav.Renderer(cam).render(simple_world(), Pose(x=0.0, y=0.0, phi=math.pi / 2), 0.0)
    floor = vision.Pipeline(vision.PipelineParams(free_side=vision.FreeSide.floor))
    bright = vision.Pipeline(vision.PipelineParams(free_side=vision.FreeSide.bright))
    st = floor.run_stages(dark)
    assert st["free_side"] == vision.FreeSide.dark
    assert np.array_equal(st["binary"], 255 - bright.run(dark))
    assert st["binary"][-20:].mean() > 250  # the floor in front is free
    assert np.array_equal(floor.run(light), bright.run(light))
    one_class = floor.run_stages(np.full((60, 80), 40, np.uint8))
    assert one_class["free_side"] == vision.FreeSide.bright  # one class: the bright rule
    # the navigator decides on its first frame and keeps it
    cfg = nav.default_config(robot_width=0.35)
    assert cfg.pipeline.free_side == vision.FreeSide.floor
    r = nav.Navigator(dark_floor_world(), nav.default_controllers(), cam, cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message
    assert r.free_side == vision.FreeSide.dark
    cfg.pipeline.free_side = vision.FreeSide.bright  # the paper's reading: a bright floor
    cfg.plan.no_path_timeout = 5.0
    r = nav.Navigator(dark_floor_world(), nav.default_controllers(), cam, cfg).run()
    assert r.outcome == nav.Outcome.no_path  # a safe stop at once, saying why
    assert "floor in front of the robot reads as obstacle" in r.message and r.path_length < 0.01


def test_the_shipped_designed_pairs_reach_the_goal_of_a_short_navigation():
    from harmonav import design

    for config in design.shipped_configurations():
        pair = design.shipped_controllers(config)
        r = nav.Navigator(
            simple_world(), pair, nav.default_camera(), nav.default_config(controllers=pair)
        ).run()
        assert r.outcome == nav.Outcome.reached_goal, (config.name, r.message)
        s = r.steps
        assert np.hypot(s["x"][-1] - 0.2, s["y"][-1] - 3.5) <= 0.25 + 0.05, config.name
        assert r.min_clearance > 0 and r.time < 60.0, (config.name, r.time)


def test_the_paper_camera_works_too():
    cam = harmonav.vision.FloorAngleCamera(
        harmonav.vision.FloorAngleParams(height=0.5, blind_distance=0.3, view_depth=2.5, lateral_reach=0.35)
    )
    cfg = nav.default_config(robot_width=0.3, planner="image")
    r = nav.Navigator(simple_world(), nav.default_controllers(), cam, cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message


def test_a_blocked_world_ends_in_a_safe_stop():
    w = simple_world()
    w.obstacles = [
        nav.Obstacle(
            shape=nav.Shape.cylinder, position=np.array([1.0 * math.cos(a), 1.0 * math.sin(a)]), radius=0.1
        )
        for a in np.arange(0, 2 * math.pi, 0.1)
    ]
    cfg = nav.default_config(robot_width=0.35)
    cfg.plan.no_path_timeout = 6.0
    r = nav.Navigator(w, nav.default_controllers(), nav.default_camera(), cfg).run()
    assert r.outcome == nav.Outcome.no_path
    assert r.min_clearance > 0


def test_the_floor_map_sees_an_obstacle_and_measures_clearance():
    world = simple_world()
    cam = nav.default_camera()
    binary = harmonav.vision.Pipeline().run(nav.Renderer(cam).render(world, world.start, 0.0))
    fmap = nav.FloorMap(np.array([-2.0, -1.0, 2.0, 5.0]), cam)
    fmap.integrate(binary, world.start)
    edge = np.array([0.1, 1.5])  # the near side of the cylinder at (0.1, 1.7), radius 0.2
    assert fmap.occupied(edge + [0.0, 0.03]) and not fmap.occupied(np.array([0.0, 0.8]))
    assert abs(fmap.clearance(np.array([0.1, 1.0])) - 0.5) < 0.08
    path = nav.GridPlanner().plan(fmap, np.array([0.0, 0.0]), np.array([0.2, 3.5]), 0.25)
    assert len(path) >= 2 and all(world.clearance(p) > 0.15 for p in path)


def test_moving_obstacles_move():
    o = nav.Obstacle(
        position=np.array([0.0, 0.0]),
        motion=nav.Motion(kind=nav.MotionKind.line, to=np.array([1.0, 0.0]), speed=0.5),
    )
    np.testing.assert_allclose(o.position_at(1.0), [0.5, 0.0])
    np.testing.assert_allclose(o.position_at(3.0), [0.5, 0.0])


def test_bad_worlds_get_clear_errors(tmp_path):
    w = simple_world()
    w.obstacles = [nav.Obstacle(position=np.array([0.05, 0.0]), radius=0.2)]
    with pytest.raises(harmonav.ConfigError, match="start"):
        nav.Navigator(w, nav.default_controllers(), nav.default_camera(), nav.default_config())
    bad = tmp_path / "bad.json"
    bad.write_text(
        '{"format": "harmonav.world", "version": 1, "start": [0, 0, 0], "goal": [1, 1], '
        '"obstacles": [{"position": [1, 2], "radius": "big"}]}'
    )
    with pytest.raises(harmonav.ConfigError, match=r"obstacles\[0\]\.radius") as info:
        nav.load_world(str(bad))
    assert info.value.field == "obstacles[0].radius" and str(bad) in str(info.value)
    bad.write_text('{"start": [0, 0, 0], "goal": [1, 1]')
    with pytest.raises(harmonav.ConfigError, match="malformed"):
        nav.load_world(str(bad))
    with pytest.raises(harmonav.ConfigError, match="start"):
        nav.world_from_json('{"start": [NaN, 0], "goal": [1, 1]}')
    with pytest.raises(harmonav.ConfigError, match="planner"):
        nav.default_config(planner="astar")
    with pytest.raises(harmonav.ConfigError, match="speed"):
        nav.NavParams(speed=-1.0)
    with pytest.raises(harmonav.ConfigError, match="pose"):
        nav.Renderer(nav.default_camera()).render(simple_world(), Pose(x=math.nan, y=0.0, phi=0.0))


def test_barn_scenes_are_packaged_with_their_licence():
    paths = nav.barn_paths()
    assert len(paths) == 300
    assert (paths[0].parent / "LICENSE.BARN").exists()
    w = nav.barn_world(123)
    assert w.name == "barn_123" and len(w.obstacles) > 50 and w.reference_path_length > 9
    assert nav.barn_score(True, 10.0, 10.0) == 0.5


def _coloured_fraction(image: np.ndarray) -> float:
    """The share of pixels with a colour (lines, markers), not white, grey or black."""
    rgb = image[..., :3].astype(int)
    return float(((rgb.max(axis=2) - rgb.min(axis=2)) > 60).mean())


def test_navigate_command_writes_plot_animation_and_log(tmp_path, capsys):
    import csv

    import imageio.v2 as imageio
    from PIL import Image

    world = tmp_path / "w.json"
    simple_world().save(str(world))
    pair = tmp_path / "pair.json"
    nav.default_controllers().save(str(pair))
    out = tmp_path / "out"
    code = main(
        [
            "navigate",
            "--world",
            str(world),
            "--controllers",
            str(pair),
            "--out",
            str(out),
            "--planner",
            "image",
        ]
    )
    assert code == 0, capsys.readouterr()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["success"] and summary["outcome"] == "reached_goal" and summary["world"] == "simple"
    assert summary["dt_s"] == 0.1 and summary["looks"] >= 3 and summary["path_length_m"] > 3.0
    # the step log: one row a sampling step, numbers in every column, the run from start to goal
    with open(out / "steps.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert {"t", "x", "y", "r_x", "r_y", "u_x", "u_y", "v_left", "v_right", "action", "look"} <= set(rows[0])
    t = np.array([float(r["t"]) for r in rows])
    x, y = (np.array([float(r[k]) for r in rows]) for k in ("x", "y"))
    assert len(rows) >= 100 and np.all(np.diff(t) > 0) and t[-1] <= summary["time_s"]
    assert np.hypot(x[0], y[0]) < 0.05 and np.hypot(x[-1] - 0.2, y[-1] - 3.5) <= 0.3 + 0.05
    assert {r["action"] for r in rows} <= set(harmonav.robot.WheelAction.__members__)
    looks = sorted({int(r["look"]) for r in rows})
    assert len(looks) >= 3 and looks[-1] <= summary["looks"]
    # the trajectory plot decodes and has the run drawn on it
    plot = imageio.imread(out / "trajectory.png")
    assert plot.ndim == 3 and min(plot.shape[:2]) >= 300 and _coloured_fraction(plot) > 0.002
    # the animation: one frame a look, all of one size, each showing something else
    with Image.open(out / "run.gif") as gif:
        frames = []
        for k in range(gif.n_frames):
            gif.seek(k)
            frames.append(np.asarray(gif.convert("RGB")))
    assert len(frames) >= 3 and len({f.shape for f in frames}) == 1 and min(frames[0].shape[:2]) >= 100
    assert all(not np.array_equal(a, b) for a, b in zip(frames, frames[1:], strict=False))
    assert main(["navigate", "--world", str(tmp_path / "missing.json"), "--out", str(out)]) == 2


def test_navigate_in_an_empty_world_writes_valid_json(tmp_path):
    world = tmp_path / "empty.json"
    nav.World(name="empty", start=Pose(x=0.0, y=0.0, phi=0.0), goal=np.array([2.0, 0.5])).save(str(world))
    out = tmp_path / "out"
    assert main(["navigate", "--world", str(world), "--out", str(out), "--animation", "", "--plot", ""]) == 0
    summary = json.loads((out / "summary.json").read_text())  # strict JSON: no Infinity
    assert summary["success"] and summary["min_clearance_m"] is None


#: BARN worlds 0, 15, ..., 285: every fifteenth, across the set's range of difficulty.
BARN_SUBSET = list(range(0, 300, 15))
#: All 20 reached the goal when the test was written (the default robot, pair and loop; 7 s on
#: two threads); a change to the loop that loses three of them fails the test.
BARN_SUBSET_MIN_SUCCESS = 0.85


def test_bench_barn_on_a_subset(tmp_path):
    import csv

    import imageio.v2 as imageio

    out = tmp_path / "barn"
    worlds = ",".join(str(i) for i in BARN_SUBSET)
    assert main(["bench", "barn", "--worlds", worlds, "--jobs", "2", "--out", str(out), "--worst", "2"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["worlds"] == len(BARN_SUBSET) and summary["robot_width_m"] == 0.43
    assert summary["v_ref_m_per_s"] == pytest.approx(nav.RobotSetup().reference_speed)
    assert summary["success_rate"] >= BARN_SUBSET_MIN_SUCCESS, summary
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["world"]) for r in rows] == BARN_SUBSET
    assert [r["name"] for r in rows] == [f"barn_{i:03d}" for i in BARN_SUBSET]
    for r in rows:  # what each outcome implies
        success, score = int(r["success"]), float(r["score"])
        assert success == (r["outcome"] == "reached_goal"), r
        assert (0 < score <= 0.5) if success else score == 0, r  # t_opt / clip(t, 2 t_opt, 8 t_opt)
        assert 0 < float(r["time_s"]) <= 300 and float(r["path_length_m"]) > 0, r
        if r["outcome"] != "collision":
            assert float(r["min_clearance_m"]) > 0, r
    outcomes = [r["outcome"] for r in rows]
    n = len(rows)
    assert summary["reached"] == outcomes.count("reached_goal") == round(summary["success_rate"] * n)
    assert summary["collisions"] == outcomes.count("collision") == round(summary["collision_rate"] * n)
    rates = ("success_rate", "collision_rate", "no_path_rate", "timeout_rate", "error_rate")
    assert sum(summary[k] for k in rates) == pytest.approx(1.0)
    assert summary["mean_score"] == pytest.approx(np.mean([float(r["score"]) for r in rows]), abs=1e-4)
    worst = imageio.imread(out / "worst.png")
    assert worst.ndim == 3 and min(worst.shape[:2]) >= 200 and _coloured_fraction(worst) > 0.002


def test_bench_imports_the_plotting_while_navigating_and_keeps_to_its_jobs():
    # navigate_all(plots=True) imports what the plot of the worst runs needs on a thread of its own
    # while the worlds are navigated (a fresh interpreter: nothing imported before), and never
    # navigates more worlds at once than `jobs`.
    import subprocess
    import sys

    code = (
        "import sys, threading\n"
        "from harmonav.cli import bench\n"
        "from harmonav import nav\n"
        "from harmonav.cli.navigate import make_config\n"
        "peak = [0, 0]\n"
        "lock = threading.Lock()\n"
        "real = nav.Navigator\n"
        "class Counting:\n"
        "    def __init__(self, *a):\n"
        "        self.n = real(*a)\n"
        "    def run(self):\n"
        "        with lock:\n"
        "            peak[0] += 1; peak[1] = max(peak)\n"
        "        try:\n"
        "            return self.n.run()\n"
        "        finally:\n"
        "            with lock:\n"
        "                peak[0] -= 1\n"
        "nav.Navigator = Counting\n"
        "assert 'matplotlib.figure' not in sys.modules\n"
        "paths = nav.barn_paths()\n"
        "worlds = [nav.load_world(str(paths[i])) for i in (0, 15, 30, 45)]\n"
        "cfg = nav.default_config(robot_width=0.43)\n"
        "plots = sys.argv[1] == 'on'\n"
        "_, results, wall = bench.navigate_all(worlds, nav.default_controllers(), nav.default_camera(), cfg, 2, plots)\n"
        "assert len(results) == 4 and all(r.success for r in results)\n"
        "print(int('matplotlib.figure' in sys.modules), int('harmonav.nav.plots' in sys.modules), peak[1])\n"
    )
    for plots, want in (("on", "1 1"), ("off", "0 0")):
        out = subprocess.run([sys.executable, "-c", code, plots], capture_output=True, text=True, check=True)
        imported, peak = out.stdout.split()[:2], int(out.stdout.split()[2])
        assert " ".join(imported) == want, (plots, out.stdout, out.stderr)
        assert 1 <= peak <= 2, (plots, peak)


def test_figures_command(tmp_path):
    import imageio.v2 as imageio

    target = tmp_path / "fig.png"
    assert main(["figures", "--world", "environment_1", "--out", str(target)]) == 0
    panels = json.loads((tmp_path / "fig.json").read_text())
    assert len(panels) == 6
    figure = imageio.imread(target)  # a PNG that decodes ...
    assert figure.ndim == 3 and min(figure.shape[:2]) >= 200
    assert _coloured_fraction(figure) > 0.002  # ... with the runs drawn on it


def test_pulse_interpolation_keeps_the_odometry_near_the_truth_with_four_pulses_a_turn():
    errors = {}
    for on in (True, False):
        cfg = nav.default_config(robot_width=0.35)
        assert cfg.odometry.pulses_per_turn == 4  # the paper's robot: 5.5 cm a pulse
        cfg.loop.pulse_interpolation = on
        r = nav.Navigator(simple_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
        assert r.outcome == nav.Outcome.reached_goal, r.message
        s = r.steps
        errors[on] = float(np.hypot(s["x"] - s["x_est"], s["y"] - s["y_est"]).max())
    assert errors[True] < 0.04 and errors[True] < 0.5 * errors[False], errors
