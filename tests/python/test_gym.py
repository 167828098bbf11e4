"""harmonav.gym: the Gymnasium environment harmonav/Navigation-v0 and the navigation loop as its policy."""

import json
import math
import signal
import subprocess
import sys
import textwrap
import time
import warnings

import gymnasium
import numpy as np
import pytest
from conftest import ROOT
from gymnasium.utils.env_checker import check_env

import harmonav.gym as hg
from harmonav import ConfigError, nav
from harmonav.design import shipped_controllers
from harmonav.robot import WheelAction, WheelSpeeds, speed_heading, wheel_speeds, wrap_angle


@pytest.fixture(scope="module")
def pair():
    return shipped_controllers("DyHS-HASBA-Pref")


def mover_world():
    """An obstacle coming head-on at the robot."""
    spec = {
        "format": "harmonav.world",
        "version": 1,
        "name": "mover",
        "start": [0, 0, math.pi / 2],
        "goal": [0, 4],
        "obstacles": [
            {
                "shape": "cylinder",
                "position": [0, 3.0],
                "radius": 0.2,
                "height": 0.6,
                "motion": {"kind": "line", "to": [0, -1.0], "speed": 0.5},
            }
        ],
    }
    return nav.world_from_json(json.dumps(spec))


def open_world(goal=(0.0, 3.0)):
    spec = {
        "format": "harmonav.world",
        "version": 1,
        "name": "open",
        "start": [0, 0, math.pi / 2],
        "goal": list(goal),
        "goal_tolerance": 0.25,
        "obstacles": [],
    }
    return nav.world_from_json(json.dumps(spec))


def run_policy(env, policy, seed=None, options=None):
    obs, info = env.reset(seed=seed, options=options)
    action = policy.reset(obs, info)
    n, ret, terminated, truncated = 0, 0.0, False, False
    while action is not None:
        assert not (terminated or truncated), "the loop asked for a step after the episode ended"
        obs, reward, terminated, truncated, info = env.step(action)
        n, ret = n + 1, ret + reward
        action = policy.act(obs, info)
    return policy.result(), info, n, ret, terminated, truncated


def assert_same_run(a, b):
    assert a.outcome == b.outcome and a.message == b.message
    sa, sb = a.steps, b.steps
    assert len(sa["t"]) == len(sb["t"]) > 0
    for k in sb:
        assert np.array_equal(sa[k], sb[k]), k
    for la, lb in zip(a.looks_log, b.looks_log, strict=True):  # the frames seen, pixel for pixel
        assert la.t == lb.t and la.action == lb.action
        assert (la.frame is None) == (lb.frame is None)
        if la.frame is not None:
            assert np.array_equal(la.frame, lb.frame) and np.array_equal(la.binary, lb.binary)
    assert (a.looks, a.time, a.iae, a.path_length, a.min_clearance, a.collided_with) == (
        b.looks,
        b.time,
        b.iae,
        b.path_length,
        b.min_clearance,
        b.collided_with,
    )


# ---------------------------------------------------------------------- the Gymnasium API
@pytest.mark.parametrize(
    "kwargs",
    [
        {},
        {"worlds": "examples", "observe": ("image", "binary", "pose"), "action": "controls"},
        {"worlds": "rooms", "step_mode": "platform", "observe": ("image", "pose")},
        {"worlds": "fields", "observe": "binary", "render_mode": "rgb_array"},
    ],
)
def test_the_registered_environment_passes_gymnasiums_checker_without_a_warning(kwargs):
    env = gymnasium.make(hg.ENV_ID, **kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a warning of the checker fails the test
        check_env(env.unwrapped)
    env.close()
    env.close()  # twice is allowed


def test_observation_and_action_spaces_follow_the_options():
    env = gymnasium.make(hg.ENV_ID, worlds="examples", observe=("image", "binary", "pose"))
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"image", "binary", "pose"}
    assert obs["image"].shape == (240, 320, 3) and obs["image"].dtype == np.uint8
    assert obs["binary"].shape == (240, 320) and set(np.unique(obs["binary"])) <= {0, 255}
    assert 0 < (obs["binary"] == 255).mean() < 1  # Algorithm 2 sees floor and obstacles
    np.testing.assert_array_equal(
        obs["pose"], [env.unwrapped.world.start.x, env.unwrapped.world.start.y, env.unwrapped.world.start.phi]
    )
    vmax = env.unwrapped.config.wheels.max_wheel_speed
    assert env.action_space.shape == (2,) and list(env.action_space.high) == [vmax, vmax]
    img = gymnasium.make(hg.ENV_ID, worlds="examples")
    assert isinstance(img.reset(seed=0)[0], np.ndarray)  # the image alone: no dict
    plat = gymnasium.make(hg.ENV_ID, worlds="examples", step_mode="platform")
    assert set(plat.action_space) == {"kind", "action", "duration"}


def test_seeded_resets_draw_the_same_world_and_first_frame():
    env = gymnasium.make(hg.ENV_ID, worlds="barn")
    names = []
    for seed in (5, 6, 5):
        obs, info = env.reset(seed=seed)
        names.append((info["world"], obs.tobytes()))
    assert names[0] == names[2] and names[0][0] != names[1][0]
    rooms = gymnasium.make(hg.ENV_ID, worlds="rooms")
    a = rooms.reset(seed=11)[1]["world"]
    assert rooms.reset(seed=11)[1]["world"] == a != rooms.reset(seed=12)[1]["world"]


def test_worlds_from_a_folder_and_a_generator(tmp_path):
    for name in ("environment_1", "environment_2"):
        nav.example_world(name).save(str(tmp_path / f"{name}.json"))
    env = gymnasium.make(hg.ENV_ID, worlds=str(tmp_path))
    seen = {env.reset(seed=s)[1]["world"] for s in range(12)}
    assert seen == {"environment_1", "environment_2"}
    assert env.reset(options={"world": 1})[1]["world"] == "environment_2"
    assert env.reset(options={"world": "environment_1"})[1]["world"] == "environment_1"
    made = []

    def family(rng):
        made.append(int(rng.integers(100)))
        return open_world()

    gen = gymnasium.make(hg.ENV_ID, worlds=family)
    assert gen.reset(seed=1)[1]["world"] == "open" and len(made) == 1
    with pytest.raises(ConfigError, match="missing' is not a folder, a world file"):
        gymnasium.make(hg.ENV_ID, worlds=str(tmp_path / "missing"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(ConfigError, match="no world files"):
        gymnasium.make(hg.ENV_ID, worlds=str(tmp_path / "empty"))
    with pytest.raises(ConfigError, match="not a harmonav.nav.World"):
        gymnasium.make(hg.ENV_ID, worlds=lambda rng: "a world").reset(seed=0)


def test_bad_options_and_actions_are_named():
    with pytest.raises(ConfigError, match="action: expected 'wheels' or 'controls'"):
        gymnasium.make(hg.ENV_ID, action="torque")
    with pytest.raises(ConfigError, match="observe"):
        gymnasium.make(hg.ENV_ID, observe=("image", "depth"))
    with pytest.raises(ConfigError, match="step_mode"):
        gymnasium.make(hg.ENV_ID, step_mode="fast")
    with pytest.raises(ConfigError, match=r"reward\.goal"):
        hg.Reward(goal=float("nan"))
    env = hg.NavigationEnv("examples")
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.1, 0.1])
    env.reset(seed=0)
    with pytest.raises(ConfigError, match="two finite numbers"):
        env.step([0.1, float("nan")])
    with pytest.raises(ConfigError, match="two finite numbers"):
        env.step([0.1, 0.2, 0.3])
    plat = hg.NavigationEnv("examples", step_mode="platform")
    plat.reset(seed=0)
    with pytest.raises(ConfigError, match="duration"):
        plat.step({"kind": hg.DRIVE, "action": [0.1, 0.1], "duration": [-0.1]})
    with pytest.raises(ConfigError, match="action.kind"):
        plat.step({"kind": 7, "action": [0.1, 0.1], "duration": [0.1]})
    with pytest.raises(ConfigError, match="a dict"):
        plat.step([0.1, 0.1])
    with pytest.raises(ConfigError, match="duration"):
        plat.platform.drive(WheelSpeeds(left=0.1, right=0.1), float("inf"))


# ---------------------------------------------------------------------- dynamics and reward
def test_a_sampling_step_is_one_drive_of_the_platform_and_the_reward_is_as_documented():
    w = hg.Reward(progress=2.0, time=0.5, goal=7.0, collision=3.0)
    env = hg.NavigationEnv(open_world(), reward=w, observe=("image", "pose"))
    obs, info = env.reset(seed=0)
    twin = nav.SimulatedPlatform(open_world(), env.camera, env.config)
    d0 = info["distance_to_goal"]
    obs, r, term, trunc, info = env.step([0.3, 0.3])
    d = twin.drive(WheelSpeeds(left=0.3, right=0.3), env.config.loop.dt)
    assert info["pose"][1] == twin.pose.y and info["time"] == twin.time == env.config.loop.dt
    assert tuple(info["dp"]) == (d.dp_left, d.dp_right)
    assert r == pytest.approx(2.0 * (d0 - info["distance_to_goal"]) - 0.5 * env.config.loop.dt, abs=1e-12)
    frame, _, _ = twin.capture()
    assert np.array_equal(obs["image"], frame)  # the frame after the step, from where the robot stands
    # odometry (eq. 25) counts whole pulses (the default robot's: 4 per turn, 5.5 cm of wheel each,
    # more than one step moves): it moves ahead as the robot does, pulse by pulse
    odometry_y = [obs["pose"][1]]
    ended = False
    while not ended:
        obs, r, term, trunc, info = env.step([0.5, 0.5])
        odometry_y.append(obs["pose"][1])
        ended = term or trunc
    assert odometry_y[0] >= 0 and odometry_y[-1] > 2.0 and np.all(np.diff(odometry_y) >= 0)
    assert term and info["outcome"] == "reached_goal" and r > 7.0 - 0.5 * env.config.loop.dt
    with pytest.raises(RuntimeError, match="reached_goal"):
        env.step([0.1, 0.1])


def test_a_collision_ends_the_episode_with_the_penalty():
    env = hg.NavigationEnv(mover_world(), reward=hg.Reward(progress=0.0, time=0.0, collision=5.0))
    env.reset(seed=0)
    for _ in range(200):
        _, r, term, trunc, info = env.step([0.0, 0.0])
        if term or trunc:
            break
    assert term and not trunc and info["outcome"] == "collision" and info["collided_with"] == 0
    assert r == -5.0 and not info["platform_ok"] and info["clearance"] < 0


def test_controls_go_through_eq_24_and_algorithm_3_with_the_odometry_heading():
    env = hg.NavigationEnv(open_world(), action="controls", observe=("image", "pose"))
    wheels_env = hg.NavigationEnv(open_world(), observe=("image", "pose"))
    obs, _ = env.reset(seed=0)
    wheels_env.reset(seed=0)
    for u in ([0.3, 0.1], [-0.2, 0.2], [0.0, -0.3]):  # ahead-right, a pivot, behind: a spin
        sh = speed_heading(*u)
        ws = wheel_speeds(sh.speed, wrap_angle(sh.heading - obs["pose"][2]), env.config.wheels)
        obs, *_ = env.step(u)
        obs_w, *_ = wheels_env.step([ws.left, ws.right])
        np.testing.assert_array_equal(obs["pose"], obs_w["pose"])
    assert ws.action in (WheelAction.spin_left, WheelAction.spin_right)


def test_platform_steps_look_wait_and_drive_for_a_duration():
    env = hg.NavigationEnv(open_world(), step_mode="platform", observe=("image", "binary"))
    obs0, info = env.reset(seed=0)
    obs, r, *_, info = env.step({"kind": hg.WAIT, "action": [0, 0], "duration": [0.5]})
    assert info["time"] == 0.5 and r == pytest.approx(-0.05 * 0.5)
    obs, *_, info = env.step({"kind": hg.DRIVE, "action": [0.4, 0.4], "duration": [0.05]})
    assert info["time"] == 0.55 and np.array_equal(obs["image"], obs0["image"])  # no frame taken
    obs, *_ = env.step({"kind": "look", "action": [0, 0], "duration": [0]})
    assert not np.array_equal(obs["image"], obs0["image"])  # the look's frame
    assert np.array_equal(obs["binary"], env._pipeline.run(obs["image"]))  # and its Algorithm 2


def test_the_time_limit_truncates_after_a_drive():
    cfg = nav.default_config()
    cfg.loop.time_limit = 0.25
    env = hg.NavigationEnv(open_world(), config=cfg)
    env.reset(seed=0)
    ends = [env.step([0.0, 0.0])[2:4] for _ in range(3)]
    assert ends == [(False, False), (False, False), (False, True)]
    capped = hg.NavigationEnv(open_world(), max_steps=2)
    capped.reset(seed=0)
    assert capped.step([0, 0])[3] is False and capped.step([0, 0])[3] is True


# ---------------------------------------------------------------------- the loop as the policy
@pytest.mark.parametrize(
    "worlds, seed, change",
    [
        ("examples", 13, {}),  # environment I
        ("barn", 7, {"barn": True}),
        ("rooms", 4, {"noise": 6.0, "look_time": 0.2}),  # noisy frames, waits after each look
        ("examples", 7, {"turns": "held", "planner": "image"}),  # environment II, the paper's readings
        (None, 0, {"turns": "held", "planner": "floor_map"}),  # the mover: a collision
    ],
)
def test_the_navigation_loop_as_the_policy_makes_the_navigators_run(pair, worlds, seed, change):
    cfg = nav.barn_config(controllers=pair) if change.get("barn") else nav.default_config(controllers=pair)
    cfg.render.noise_std = change.get("noise", 0.0)
    cfg.look.look_time = change.get("look_time", 0.0)
    cfg.look.record_frames_every = 1
    if "turns" in change:
        cfg.track.turns = nav.TurnMode.__members__[change["turns"]]
        cfg.plan.kind = nav.PlannerKind.__members__[change["planner"]]
    env = gymnasium.make(hg.ENV_ID, worlds=worlds or mover_world(), config=cfg, step_mode="platform")
    policy = hg.PilotPolicy(env, pair)
    result, info, n, ret, terminated, truncated = run_policy(env, policy, seed=seed)
    world = env.unwrapped.world
    direct = nav.Navigator(world, pair, nav.default_camera(), cfg).run()
    assert_same_run(result, direct)
    s = direct.steps
    np.testing.assert_array_equal(info["pose"], [s["x"][-1], s["y"][-1], s["phi"][-1]])
    assert info["time"] == direct.time or direct.outcome.name == "collision"
    if direct.outcome.name in ("reached_goal", "collision"):
        assert terminated and info["outcome"] == direct.outcome.name
    assert n >= len(s["t"])
    if worlds is None:
        assert direct.outcome.name == "collision"


def test_the_example_makes_the_run_of_harmonav_navigate(tmp_path):
    out = tmp_path / "gym"
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "03_gym.py"), "--out", str(out), "--seed", "13"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["world"] == "environment_1" and summary["outcome"] == "reached_goal"
    cli = subprocess.run(
        [
            sys.executable, "-m", "harmonav", "navigate", "--world", str(out / "world.json"),
            "--controllers", str(out / "pair.json"), "--out", str(tmp_path / "navigate"),
            "--animation", "", "--plot", "",
        ],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert cli.returncode == 0, cli.stdout + cli.stderr
    navigate = json.loads((tmp_path / "navigate" / "summary.json").read_text())
    assert navigate["outcome"] == summary["outcome"]
    ours = (out / "steps.csv").read_text().splitlines()
    theirs = (tmp_path / "navigate" / "steps.csv").read_text().splitlines()
    assert len(ours) - 1 == summary["sampling_steps"] == len(theirs) - 1
    assert ours == theirs  # every step, to the last bit
    last = dict(zip(theirs[0].split(","), theirs[-1].split(","), strict=True))
    assert [float(last[k]) for k in ("x", "y", "phi")] == summary["final_pose"]


def test_the_policy_needs_platform_steps_and_refuses_misuse(pair):
    with pytest.raises(ConfigError, match="step_mode='platform'"):
        hg.PilotPolicy(gymnasium.make(hg.ENV_ID, worlds="examples"), pair)
    env = gymnasium.make(hg.ENV_ID, worlds="examples", step_mode="platform")
    policy = hg.PilotPolicy(env, pair)
    with pytest.raises(RuntimeError, match="reset"):
        policy.act(None, {})
    obs, info = env.reset(seed=0)
    policy.reset(obs, info)
    policy._busy.acquire()  # another thread in a call
    try:
        with pytest.raises(RuntimeError, match="not for sharing"):
            policy.act(obs, info)
    finally:
        policy._busy.release()
    with pytest.raises(ConfigError, match="env.reset"):
        obs, _, _, _, info = env.step({"kind": hg.WAIT, "action": [0, 0], "duration": [0.1]})
        policy.reset(obs, info)


def test_env_close_and_reset_end_the_loops_run(pair):
    env = gymnasium.make(hg.ENV_ID, worlds="examples", step_mode="platform")
    policy = hg.PilotPolicy(env, pair)
    obs, info = env.reset(seed=13)
    action = policy.reset(obs, info)
    for _ in range(30):
        obs, _, _, _, info = env.step(action)
        action = policy.act(obs, info)
    assert not policy.finished
    env.reset(seed=1)  # a reset at the worst moment
    assert policy.finished and policy.result().outcome.name == "stopped"
    obs, info = env.reset(seed=13)
    action = policy.reset(obs, info)
    obs, _, _, _, info = env.step(action)
    policy.act(obs, info)
    env.close()
    assert policy.finished and policy.result().message == "the run was closed"


def test_an_interrupt_while_the_policy_waits_ends_the_run(pair, monkeypatch):
    env = gymnasium.make(hg.ENV_ID, worlds="examples", step_mode="platform")
    policy = hg.PilotPolicy(env, pair)
    obs, info = env.reset(seed=13)
    action = policy.reset(obs, info)
    obs, _, _, _, info = env.step(action)
    stepped = policy._stepped

    class Interrupted:
        def __getattr__(self, name):
            return getattr(stepped, name)

        def next_call(self, *a):
            raise KeyboardInterrupt

    policy._stepped = Interrupted()
    with pytest.raises(KeyboardInterrupt):
        policy.act(obs, info)
    assert stepped.finished and stepped.result().outcome.name == "stopped"


def test_ctrl_c_ends_a_process_running_the_policy_cleanly():
    script = textwrap.dedent(
        """
        import gymnasium, harmonav.gym as hg
        from harmonav.design import shipped_controllers
        pair = shipped_controllers("DyHS-HASBA-Pref")
        env = gymnasium.make(hg.ENV_ID, worlds="barn", step_mode="platform")
        policy = hg.PilotPolicy(env, pair)
        seed = 0
        while True:
            obs, info = env.reset(seed=seed)
            action = policy.reset(obs, info)
            while action is not None:
                obs, r, term, trunc, info = env.step(action)
                action = policy.act(obs, info)
            print("episode", seed, flush=True)
            seed += 1
        """
    )
    p = subprocess.Popen(
        [sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        assert p.stdout.readline().startswith("episode"), p.stderr.read()
        time.sleep(0.3)  # inside an episode
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=20)
    finally:
        if p.poll() is None:
            p.kill()
    # Python ends on an unhandled KeyboardInterrupt by re-raising SIGINT: -2, no abort, no hang
    assert p.returncode == -signal.SIGINT and "KeyboardInterrupt" in err, (p.returncode, err[-2000:])
    assert "terminate called" not in err


def test_ctrl_c_reaches_python_while_next_call_waits_for_the_loop():
    """SteppedPilot.next_call waits with the GIL released and checks for signals: an interrupt
    while the loop is busy (here: a look at a large camera's frame) raises at once."""
    import _thread
    import threading

    world = nav.example_world("environment_1")
    cam = nav.default_camera(width=2560, height=1920)
    cfg = nav.default_config()
    raised_inside = False
    for _attempt in range(3):  # the look must outlast the timer; a loaded machine only slows the look
        p = nav.SimulatedPlatform(world, cam, cfg)
        s = nav.SteppedPilot(
            nav.default_controllers(),
            cam,
            cfg,
            world,
            nav.CallAnswer(time=0.0, pose=p.pose, min_clearance=p.min_clearance),
        )
        assert s.next_call().kind == nav.PlatformCall.Kind.capture
        frame, _, _ = p.capture()
        s.answer(nav.CallAnswer(frame=frame, time=p.time, pose=p.pose, min_clearance=p.min_clearance))
        timer = threading.Timer(0.02, _thread.interrupt_main)
        interrupted = False
        try:
            timer.start()
            try:
                s.next_call()
            except KeyboardInterrupt:
                interrupted = True
            time.sleep(2.0)  # the look ends meanwhile; a late interrupt lands here
        except KeyboardInterrupt:
            pass
        finally:
            timer.cancel()
        if interrupted:
            # raised while waiting, not after next_call returned: the call made since was never handed out
            try:
                s.answer(nav.CallAnswer(time=p.time, pose=p.pose))
            except RuntimeError as e:
                raised_inside = "no call handed out" in str(e)
        s.close()
        assert s.finished and s.result().outcome.name == "stopped"
        if raised_inside:
            break
    assert raised_inside
