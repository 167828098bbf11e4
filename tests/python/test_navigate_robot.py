"""harmonav-navigate, the on-robot executable, against the firmware-in-the-loop
bench: replayed camera frames -> pipeline and planner -> the two controllers ->
wheel commands over the serial link -> the firmware's wheel and encoder model ->
encoder counts -> odometry."""

from __future__ import annotations

import csv
import itertools
import json
import os
import re
import shutil
import signal
import subprocess
import sysconfig
import time

import cv2
import numpy as np
import pytest

from harmonav import control, nav, sim

CORRIDOR = {
    "format": "harmonav.world",
    "version": 1,
    "name": "corridor",
    "start": [0.0, 0.0, 0.0],
    "goal": [1.2, 0.0],
    "goal_tolerance": 0.2,
    "walls": [[-0.5, -1.0, 3.0, -1.0], [-0.5, 1.0, 3.0, 1.0]],
    "obstacles": [
        {"shape": "cylinder", "position": [1.5, 0.6], "radius": 0.15, "height": 0.5, "colour": [30, 60, 150]}
    ],
}


def app(name: str) -> str:
    path = shutil.which(
        name, path=os.pathsep.join([sysconfig.get_path("scripts"), os.environ.get("PATH", "")])
    )
    assert path, f"{name} is installed with the package (cpp/apps)"
    return path


@pytest.fixture
def bench():
    proc = subprocess.Popen([app("harmonav-fil"), "--stay"], stdout=subprocess.PIPE, text=True)
    pty = proc.stdout.readline().strip()
    assert pty.startswith("/dev/")
    yield proc, pty
    if proc.poll() is None:
        proc.kill()
    proc.wait()


@pytest.fixture
def replay(tmp_path):
    """Frames the robot's camera would see driving down a corridor, and a controller pair."""
    world = nav.world_from_json(json.dumps(CORRIDOR))
    renderer = nav.Renderer(nav.default_camera())
    frames = tmp_path / "frames"
    frames.mkdir()
    for i, x in enumerate(np.linspace(0.0, 1.2, 16)):
        cv2.imwrite(str(frames / f"frame_{i:03d}.png"), renderer.render(world, sim.Pose(x=float(x)), 0.0))
    nav.default_controllers().save(str(tmp_path / "pair.json"))
    return tmp_path


def navigate_command(replay, pty, *extra):
    return [
        app("harmonav-navigate"),
        "--port", pty, "--source", str(replay / "frames"), "--controllers", str(replay / "pair.json"),
        "--goal", "1.0,0", "--log", str(replay / "cycles.csv"), "--summary", str(replay / "summary.json"),
        "--time-limit", "30",
        "--look-around", "off",  # replayed frames of a straight drive cannot turn with the robot
        *extra,
    ]  # fmt: skip


def run_navigate(replay, pty, *extra, timeout=60):
    return subprocess.run(
        navigate_command(replay, pty, *extra), capture_output=True, text=True, timeout=timeout
    )


def start_navigate(replay, pty):
    """A run toward a far goal, in the background."""
    cmd = navigate_command(replay, pty, "--goal", "3,0")
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def read_cycles(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_a_short_navigation_through_the_firmware(replay, bench):
    _, pty = bench
    out = run_navigate(replay, pty)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "reached_goal" in out.stdout
    summary = json.loads((replay / "summary.json").read_text())
    assert summary["outcome"] == "reached_goal" and summary["looks"] >= 1
    rows = read_cycles(replay / "cycles.csv")
    assert len(rows) == summary["cycles"] > 10
    # wheel commands went out, the firmware turned the wheels, the encoders counted, odometry followed
    assert max(int(r["left_us"]) for r in rows) > 0 and max(int(r["right_us"]) for r in rows) > 0
    counts = [int(r["left_count"]) for r in rows]
    assert counts == sorted(counts) and counts[-1] > 5
    assert float(rows[-1]["x"]) > 0.5
    assert summary["latency_samples"] >= 1 and 0 < summary["latency_median"] < 0.5


def test_the_pairs_design_settings_are_used_unless_given(replay, bench):
    _, pty = bench
    pair = control.ControllerPair.load(str(replay / "pair.json"))
    control.ControllerPair(
        x=pair.x, y=pair.y, metadata_json='{"sampling_time": 0.2, "reference_speed": 0.15}'
    ).save(str(replay / "pair.json"))
    out = run_navigate(replay, pty)
    assert "dt 0.2 s, v_ref 0.15 m/s" in out.stdout, out.stdout + out.stderr
    assert "capped" not in out.stderr
    rows = read_cycles(replay / "cycles.csv")
    assert len(rows) > 2
    out = run_navigate(replay, pty, "--dt", "0.1", "--speed", "0.12")
    assert "dt 0.1 s, v_ref 0.12 m/s" in out.stdout, out.stdout + out.stderr


SERVO_MAX = 0.18326  # the robot file's default servo.max_speed [m/s] (docs/robot.md)


@pytest.mark.parametrize("source", ["metadata", "command line"])
def test_the_wheels_limits_win_over_the_pair_and_the_command_line(replay, bench, source):
    _, pty = bench
    pair = control.ControllerPair.load(str(replay / "pair.json"))
    meta = '{"sampling_time": 0.2, "reference_speed": 0.3}' if source == "metadata" else "{}"
    control.ControllerPair(x=pair.x, y=pair.y, metadata_json=meta).save(str(replay / "pair.json"))
    extra = ("--speed", "0.3") if source == "command line" else ()
    out = run_navigate(replay, pty, "--time-limit", "1", *extra)
    assert f"v_ref {SERVO_MAX:.3g} m/s" in out.stdout, out.stdout + out.stderr
    assert "reference speed 0.3 m/s capped at the servos' max_speed 0.1833 m/s" in out.stderr
    settings = json.loads((replay / "summary.json").read_text())["settings"]
    assert settings["speed"] == pytest.approx(SERVO_MAX)
    # and no wheel command beyond the servos' saturation: |offset| <= saturation_us
    assert all(
        abs(int(r[k])) <= 200 for r in read_cycles(replay / "cycles.csv") for k in ("left_us", "right_us")
    )


def documented_options() -> set[str]:
    out = subprocess.run([app("harmonav-navigate"), "--help"], capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    return set(re.findall(r"^\s+(--[a-z][a-z-]*)", out.stdout, re.MULTILINE))


def test_every_documented_option_works(replay, bench, tmp_path):
    """Each option of --help given at once, with a value other than its default: the run takes
    every one (the summary's settings, the files written, a quiet stdout)."""
    _, pty = bench
    camera = tmp_path / "camera.json"
    nav.default_camera().save(str(camera))
    robot = tmp_path / "robot.json"
    robot.write_text(json.dumps({"format": "harmonav.robot", "version": 1, "wheel_base": 0.28}))
    log, summary = tmp_path / "c.csv", tmp_path / "s.json"
    given = {
        "--port": pty,
        "--source": str(replay / "frames"),
        "--controllers": str(replay / "pair.json"),
        "--goal": "2.5,0.5",
        "--goal-tolerance": "0.35",
        "--camera": str(camera),
        "--robot": str(robot),
        "--dt": "0.15",
        "--speed": "0.11",
        "--fraction": "0.4",
        "--time-limit": "1.5",
        "--planner": "image",
        "--turns": "held",
        "--first-step-rate": "on",
        "--look-around": "off",
        "--on-base-reset": "reinit",
        "--log": str(log),
        "--summary": str(summary),
        "--mcap": str(tmp_path / "run.mcap"),
        "--width": "640",
        "--height": "480",
        "--quiet": None,
    }
    assert documented_options() - {"--help"} == set(given), "every documented option is tested here"
    args = [a for k, v in given.items() for a in ((k,) if v is None else (k, v))]
    out = subprocess.run([app("harmonav-navigate"), *args], capture_output=True, text=True, timeout=60)
    assert out.returncode == 4, out.stdout + out.stderr  # the time limit
    assert out.stdout == ""  # --quiet
    s = json.loads(summary.read_text())["settings"]
    assert s["goal"] == [2.5, 0.5] and s["goal_tolerance"] == 0.35
    assert s["camera"] == str(camera) and s["robot"] == str(robot) and s["wheel_base"] == 0.28
    assert (s["dt"], s["speed"], s["fraction"], s["time_limit"]) == (0.15, 0.11, 0.4, 1.5)
    assert (s["planner"], s["turns"], s["first_step_rate"]) == ("image", "held", True)
    assert s["look_around"] is False
    assert s["on_base_reset"] == "reinit" and s["camera_size"] == [640, 480] and s["log"] == str(log)
    assert len(read_cycles(log)) >= 1
    assert s["mcap"] == str(tmp_path / "run.mcap") and (tmp_path / "run.mcap").stat().st_size > 100


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--goal-tolerance", "-1"], "--goal-tolerance"),
        (["--speed", "fast"], "--speed"),
        (["--width", "0"], "--width"),
        (["--on-base-reset", "ignore"], "--on-base-reset"),
        (["--first-step-rate", "maybe"], "--first-step-rate"),
        (["--look-around", "sometimes"], "--look-around"),
        (["--no-such-option", "1"], "--no-such-option"),
    ],
)
def test_bad_option_values_are_named(replay, bench, args, message):
    _, pty = bench
    out = run_navigate(replay, pty, *args)
    assert out.returncode == 2, out.stdout + out.stderr
    assert message in out.stderr


def test_the_end_of_the_recording_is_a_safe_stop(replay, bench):
    for f in sorted((replay / "frames").iterdir())[1:]:
        f.unlink()  # one frame only: the second look finds none
    _, pty = bench
    out = run_navigate(replay, pty, "--goal", "5,0")
    assert out.returncode == 5, out.stdout + out.stderr
    assert "no more recorded frames" in out.stdout


def test_a_lost_link_stops_with_a_clear_message(replay, bench):
    proc, pty = bench
    nav_proc = start_navigate(replay, pty)
    log = replay / "cycles.csv"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and nav_proc.poll() is None:  # a few cycles, however loaded the machine
        if log.exists() and len(read_cycles(log)) >= 4:
            break
        time.sleep(0.05)
    logged = len(read_cycles(log))
    assert logged >= 4, "the run got going before the base vanished"
    proc.kill()  # the base vanishes mid-run
    stdout, stderr = nav_proc.communicate(timeout=30)
    assert nav_proc.returncode == 3, stdout + stderr
    assert "serial link" in stdout + stderr and "vanished" in stdout + stderr
    rows = read_cycles(log)
    assert len(rows) >= logged  # every cycle before the loss reached the log


def wait_for_cycles(nav_proc, log, n):
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and nav_proc.poll() is None:  # however loaded the machine
        if log.exists() and len(read_cycles(log)) >= n:
            return len(read_cycles(log))
        time.sleep(0.02)
    return len(read_cycles(log)) if log.exists() else 0


def odometry_steps(rows):
    return [
        ((float(b["x"]) - float(a["x"])) ** 2 + (float(b["y"]) - float(a["y"])) ** 2) ** 0.5
        for a, b in itertools.pairwise(rows)
    ]


@pytest.mark.parametrize("policy", ["stop", "reinit"])
def test_a_base_reset_mid_run_is_a_safe_stop_or_a_new_set_up_without_an_odometry_jump(replay, bench, policy):
    proc, pty = bench
    nav_proc = subprocess.Popen(
        navigate_command(replay, pty, "--goal", "3,0", "--on-base-reset", policy),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    log = replay / "cycles.csv"
    assert wait_for_cycles(nav_proc, log, 6) >= 6, "the run got going before the reset"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and nav_proc.poll() is None:
        before = read_cycles(log)
        if int(before[-1]["left_count"]) >= 3:
            break
        time.sleep(0.02)
    assert int(before[-1]["left_count"]) >= 3  # the wheels turned: a reset restarts the counts
    proc.send_signal(signal.SIGUSR1)  # the base resets: counters, settings and servo power back to boot state
    if policy == "reinit":
        wait_for_cycles(nav_proc, log, len(before) + 8)
        nav_proc.send_signal(signal.SIGINT)
    stdout, stderr = nav_proc.communicate(timeout=60)
    rows = read_cycles(log)
    resets = [i for i, r in enumerate(rows) if r["action"] == "base_reset"]
    assert len(resets) == 1, stdout + stderr
    i = resets[0]
    # the step of the reset cycle is unknown: none is taken, never the way back to the
    # origin (the counts restarted at 0: a step from them would go back by every pulse so far,
    # 3 pulses = 16.5 cm). A row's pose is the one its cycle started from.
    xs = [float(r["x"]) for r in rows]
    assert all(b >= a - 1e-3 for a, b in itertools.pairwise(xs)), xs  # down the corridor, never back
    summary = json.loads((replay / "summary.json").read_text())
    logged = sum(odometry_steps(rows))
    # the odometry's path: the logged steps, the reset's zero step, at most one more cycle's
    slack = 1e-3 if policy == "stop" else 0.06
    assert logged - 1e-3 <= summary["path_length"] <= logged + slack, (summary["path_length"], logged)
    assert summary["base_resets"] == 1
    if policy == "stop":
        assert nav_proc.returncode == 6, stdout + stderr
        assert "base reset" in stdout + stderr
        assert len(rows) == i + 1  # the run ended at the reset
    else:
        assert nav_proc.returncode == 5, stdout + stderr  # stopped by the operator afterwards
        after = rows[i + 1 :]
        assert len(after) >= 4 and int(after[-1]["left_count"]) > 0  # set up again: driving and counting
    # the wheels are stopped on the way out either way
    from harmonav.robot import Robot

    with Robot(pty) as robot:
        status = robot.status()
        assert status.speed_left == 0 and status.speed_right == 0 and not status.servo_power


def test_ctrl_c_stops_the_wheels(replay, bench):
    _, pty = bench
    nav_proc = start_navigate(replay, pty)
    # Ctrl-C in the middle of the run (not before its handlers are set, however loaded the machine)
    assert wait_for_cycles(nav_proc, replay / "cycles.csv", 3) >= 3 and nav_proc.poll() is None
    nav_proc.send_signal(signal.SIGINT)
    stdout, stderr = nav_proc.communicate(timeout=30)
    assert nav_proc.returncode == 5, stdout + stderr
    assert "stopped by the operator" in stdout
    # the wheels were stopped on the way out: the base reports neutral speeds and servo power off
    from harmonav.robot import Robot

    with Robot(pty) as robot:
        status = robot.status()
        assert status.speed_left == 0 and status.speed_right == 0 and not status.servo_power


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--goal", "forward"], "--goal"),
        (["--controllers", "/nonexistent/pair.json"], "/nonexistent/pair.json"),
        (["--source", "/nonexistent/frames"], "no such file or folder"),
        (["--dt", "nan"], "--dt"),
        (["--planner", "magic"], "planner"),
    ],
)
def test_bad_arguments_are_named(replay, bench, args, message):
    _, pty = bench
    out = run_navigate(replay, pty, *args)
    assert out.returncode == 2, out.stdout + out.stderr
    assert message in out.stderr


def test_frames_of_another_shape_than_the_camera_are_refused(replay, bench):
    frames = replay / "frames"
    for f in sorted(frames.iterdir()):
        img = cv2.imread(str(f))
        cv2.imwrite(str(f), cv2.resize(img, (300, 300)))
    _, pty = bench
    out = run_navigate(replay, pty)
    assert out.returncode == 3, out.stdout + out.stderr
    assert "300 x 300 but the camera model is 320 x 240" in out.stdout


def test_frames_of_another_resolution_are_scaled(replay, bench):
    frames = replay / "frames"
    for f in sorted(frames.iterdir()):
        img = cv2.imread(str(f))
        cv2.imwrite(str(f), cv2.resize(img, (640, 480)))
    _, pty = bench
    out = run_navigate(replay, pty)
    assert out.returncode == 0, out.stdout + out.stderr
