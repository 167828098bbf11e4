"""The navigation protocol: references recorded from navigation runs, pairs that know what they
were designed for, and the navigation loop taking dt and v_ref from them."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import warnings

import numpy as np
import pytest

import harmonav
from harmonav import design, nav, robot
from harmonav.cli.main import main
from harmonav.control import ControllerPair
from harmonav.nav.families import check_passage
from harmonav.nav.references import (
    design_worlds,
    generate_world,
    record_reference_pair,
    reference_pair_from_run,
)


def loop_defaults():
    return nav.default_config().loop


def test_the_papers_protocol_stays_the_default():
    p = design.Protocol()
    assert p == design.Protocol.paper() == design.Protocol.preset("paper")
    assert p.dt == 1.0 and p.references == "" and p.name == "paper" and p.rate_range_min == 0
    assert p.reference_speed == pytest.approx(0.15) and p.sampling_time == 1.0
    assert p.plant_simulation_time() == pytest.approx(300.0)  # six training references of 50 s
    assert p.headings == "spread" and len(p.training_seeds) == 6
    # the six generated training references head 60 degrees apart: both signs on both axes
    for axis in ("vx", "vy"):
        v = np.concatenate([getattr(t, axis) for t in p.training_paths()])
        assert v.min() < -0.12 and v.max() > 0.12
    first = design.Protocol.preset("paper-goal")  # the first reading: all head for +y
    assert first.headings == "goal" and first.plant_simulation_time() == pytest.approx(150.0)
    assert min(min(t.vy) for t in first.training_paths()) > 0.1
    with pytest.raises(harmonav.ConfigError, match="protocol"):
        design.Protocol.preset("fast")


def test_the_navigation_protocol_samples_and_moves_as_the_loop():
    p = design.Protocol.navigation()
    assert p == design.Protocol.preset("navigation")
    assert p.dt == loop_defaults().dt and p.sampling_time == loop_defaults().dt
    assert p.reference_speed == pytest.approx(loop_defaults().speed)
    assert p.rate_range_min == pytest.approx(loop_defaults().speed)
    assert (p.size, p.iterations, p.nu_x, p.nu_y) == (10, 200, 0.01, 0.1)  # the paper's optimiser settings
    assert p.name == "navigation"
    # the protocol survives the campaign's round trip through a dict
    assert design.Protocol.from_dict(json.loads(json.dumps(p.to_dict()))) == p
    # a reference set recorded at another sampling time is refused, naming dt
    with pytest.raises(harmonav.ConfigError, match="dt"):
        design.Protocol.navigation(dt=0.2)


def test_the_packaged_reference_set_comes_from_worlds_of_its_own():
    rs = design.load_reference_set("navigation")
    assert "navigation" in design.packaged_reference_sets()
    assert rs.sampling_time == loop_defaults().dt
    assert rs.reference_speed == pytest.approx(loop_defaults().speed)
    worlds = [e["world"] for e in rs.manifest["training"] + rs.manifest["test"]]
    assert len(set(worlds)) == len(worlds) == len(rs.training) + len(rs.test)
    assert not {w for w in worlds} & {"environment_1", "environment_2"}
    assert not any(w.startswith("barn") for w in worlds)
    assert not {e["world"] for e in rs.manifest["training"]} & {e["world"] for e in rs.manifest["test"]}
    for pair in rs.training + rs.test:
        np.testing.assert_allclose(np.diff(pair.t), rs.sampling_time, atol=1e-9)
        speed = np.hypot(pair.vx, pair.vy)
        moving = speed > 1e-9
        # the references move at v_ref (slower only across a corner of the planned path; standing
        # at the first step of a look)
        assert speed.max() <= rs.reference_speed * (1 + 1e-9)
        assert np.median(speed[moving]) == pytest.approx(rs.reference_speed, rel=1e-9)
        assert moving.mean() > 0.8
        # and the positions follow the velocities (linear between samples)
        step = np.hypot(np.diff(pair.x), np.diff(pair.y))
        assert step.max() < 0.4 and np.median(step) == pytest.approx(rs.reference_speed * rs.sampling_time)
        # the robot starts off the first point (an initial error to close)
        assert math.hypot(pair.x0 - pair.x[0], pair.y0 - pair.y[0]) == pytest.approx(0.3)
    # both axes see references of both signs
    vx = np.concatenate([p.vx for p in rs.training])
    vy = np.concatenate([p.vy for p in rs.training])
    for v in (vx, vy):
        assert v.min() < -0.8 * rs.reference_speed and v.max() > 0.8 * rs.reference_speed
    # recorded with the default robot, whose first step of a look sees r_m' = 0
    assert nav.robot_setup_from_json(json.dumps(rs.robot)).differences(nav.RobotSetup()) == []
    assert rs.first_step_rate is False


#: sha256 of the packaged design worlds (harmonav/data/worlds/design_*.json): the reference set
#: "navigation" was recorded in exactly these; a change to one is a change to the set.
DESIGN_WORLD_SHA256 = {
    "design_train_1": "e1fafb28e9b04dcf1eb87b8dcc0d92c984489c30ef4a0926b2165f28d17b6f97",
    "design_train_2": "e5550278c202d479242a3b6ccdc5ed414f7a6cf5bd2ca5253bbe67f58504835d",
    "design_train_3": "df7d2b41eb4676df7de7fdd33b325a3aecd1610ba819b17bd28683f61edf410f",
    "design_train_4": "1dbad163be4a7bbb0f6d1855dda90e5b6202cb796b0426a384ef566adac7cc7b",
    "design_train_5": "5ff163bf01c6354b295056bfa94900a122e34aaded50f3301b0887c0b0c97af4",
    "design_train_6": "9aa0c69b4701f29a7513b8264233a42430f1f6bcc5f36b4e318c142198a19917",
    "design_test_1": "423ba79e420ba8595261cf9ddb6c4c1a819b2fbb8f51c71ca58efb8abbbc0ded",
    "design_test_2": "f66ee034e0f2c81d3665eb84de48690a4700e1ed6989b61dbeb1483d3e13f744",
    "design_test_3": "a6000dc79f5669bf8a21791cebdcdc628ff95139a8a88d2ac8e05ca5ba22f65c",
    "design_test_4": "867cd1488f62243bfc8cc15318e1ae0299ffb123df8412a4b2ee9412252e365a",
    "design_test_5": "32cedc2f879c70ef12baba933bd0189bc3debb42c859724f81204c9b8f465164",
    "design_test_6": "5ee96461a851b93ec869d01ce5b31d86fc361599c125e28c22d55d983f880226",
}


def _surface_distance(point, obstacle: dict) -> float:
    """Distance [m] from `point` to an obstacle of a world file, from its JSON alone (no harmonav)."""
    c = np.asarray(obstacle["position"], dtype=float)
    if obstacle.get("shape", "cylinder") == "cylinder":
        return float(np.hypot(*(np.asarray(point) - c)) - obstacle["radius"])
    yaw = obstacle.get("yaw", 0.0)
    d = np.asarray(point) - c
    local = np.array(
        [math.cos(yaw) * d[0] + math.sin(yaw) * d[1], -math.sin(yaw) * d[0] + math.cos(yaw) * d[1]]
    )
    outside = np.maximum(np.abs(local) - 0.5 * np.asarray(obstacle["size"], dtype=float), 0.0)
    return float(np.hypot(*outside))


def test_the_design_worlds_ship_unchanged_and_fit_their_role():
    """The packaged design worlds, checked from their files: the bytes the set was recorded in
    (a stored sha256), six starting headings (+y, +x, -x, -y and the two upper diagonals), the goal
    4-6 m ahead along the heading, the start and the goal clear of every obstacle, and a passage
    for the default robot (a grid search over the footprint, not the generator)."""
    import hashlib

    folder = nav.data_dir() / "worlds"
    headings = [math.pi / 2, 0.0, math.pi, -math.pi / 2, math.pi / 4, 3 * math.pi / 4]
    radius = nav.RobotSetup().robot_radius
    for role, count in (("train", 6), ("test", 6)):
        for k in range(1, count + 1):
            name = f"design_{role}_{k}"
            path = folder / f"{name}.json"
            assert hashlib.sha256(path.read_bytes()).hexdigest() == DESIGN_WORLD_SHA256[name], name
            spec = json.loads(path.read_text())
            assert spec["format"] == "harmonav.world" and spec["name"] == name
            x0, y0, phi = spec["start"]
            heading = headings[(k if role == "train" else k + 6) % 6]
            assert (x0, y0) == (0.0, 0.0) and phi == pytest.approx(heading, abs=1e-6), name
            goal = np.asarray(spec["goal"], dtype=float)
            travel = math.atan2(goal[1], goal[0])
            assert abs(math.remainder(travel - heading, 2 * math.pi)) < 0.2, name
            assert 4.0 <= np.hypot(*goal) <= 6.1, name
            walls = [o for o in spec["obstacles"] if o["shape"] == "box" and min(o["size"]) <= 0.1 + 1e-9]
            assert len(walls) == 4 and 3 <= len(spec["obstacles"]) - 4 <= 6, name  # a room, 3-6 inside
            for o in spec["obstacles"]:
                assert _surface_distance((0.0, 0.0), o) > 2 * radius, (name, o)
                assert _surface_distance(goal, o) > spec["goal_tolerance"], (name, o)
            world = nav.example_world(name)
            assert len(world.obstacles) == len(spec["obstacles"])
            assert check_passage(world, radius).passable, name


def test_a_recorded_reference_is_what_the_loop_gave_the_controllers():
    world = nav.example_world("design_train_4")
    rec = record_reference_pair(world)
    r = rec.result
    assert r.success
    tracking = np.asarray(r.steps["tracking"], dtype=bool)
    np.testing.assert_allclose(rec.pair.x, np.asarray(r.steps["r_x"])[tracking], atol=1e-12)
    np.testing.assert_allclose(rec.pair.y, np.asarray(r.steps["r_y"])[tracking], atol=1e-12)
    assert len(rec.pair.t) == tracking.sum()
    # with a start offset only the robot's start moves, 0.3 m behind and to the right
    off = reference_pair_from_run(r, nav.default_config(), start_offset=0.3)
    np.testing.assert_array_equal(off.x, rec.pair.x)
    assert math.hypot(off.x0 - off.x[0], off.y0 - off.y[0]) == pytest.approx(0.3)
    k = int(np.argmax(np.hypot(off.vx, off.vy) > 0))
    ahead = np.array([off.vx[k], off.vy[k]])
    back = np.array([off.x0 - off.x[0], off.y0 - off.y[0]])
    assert np.dot(ahead, back) < 0  # behind
    assert ahead[0] * back[1] - ahead[1] * back[0] < 0  # to the right
    with pytest.raises(harmonav.ConfigError, match="start_offset"):
        reference_pair_from_run(r, nav.default_config(), start_offset=-1)


def test_recording_the_design_worlds_again_gives_the_packaged_set(tmp_path):
    """Recorded again (with the loop as it is now), the design worlds give a set like the packaged
    one: the same settings in the manifest, the same worlds reached with the same planner, each
    reference from the world's start to its goal at v_ref, the robot's start where it was, about
    as long. (The route round an obstacle may differ as the loop changes: not compared.)"""
    from harmonav.nav.references import record_reference_set

    rs = design.load_reference_set("navigation")
    worlds = design_worlds("training")[:2] + design_worlds("test")[:1]
    m = record_reference_set(tmp_path, worlds[:2], worlds[2:])
    again = design.load_reference_set(tmp_path)
    for key in ("format", "version", "sampling_time", "reference_speed", "track_fraction", "first_step_rate"):
        assert m[key] == rs.manifest[key], key
    assert m["robot"] == rs.manifest["robot"] and m["start_offset"] == rs.manifest["start_offset"] == 0.3
    entries = m["training"] + m["test"]
    packaged_entries = rs.manifest["training"][:2] + rs.manifest["test"][:1]
    packaged = (rs.training[0], rs.training[1], rs.test[0])
    v, dt = rs.reference_speed, rs.sampling_time
    for world, entry, old, fresh, pair in zip(
        worlds, entries, packaged_entries, again.training + again.test, packaged, strict=True
    ):
        assert entry["world"] == old["world"] == world.name
        assert entry["planner"] == old["planner"] and entry["outcome"] == old["outcome"] == "reached_goal"
        assert entry["samples"] == len(fresh.t) and old["samples"] == len(pair.t)
        assert abs(entry["looks_tracked"] - old["looks_tracked"]) <= 3, (entry, old)
        for ref in (fresh, pair):
            np.testing.assert_allclose(np.diff(ref.t), dt, atol=1e-9)
            assert math.hypot(ref.x[0] - world.start.x, ref.y[0] - world.start.y) < 1e-6
            end = math.hypot(ref.x[-1] - world.goal[0], ref.y[-1] - world.goal[1])
            assert end <= world.goal_tolerance + 0.1, (world.name, end)  # the last look stops short
            speed = np.hypot(ref.vx, ref.vy)
            assert speed.max() <= v * (1 + 1e-9) and np.median(speed[speed > 1e-9]) == pytest.approx(v)
        assert math.hypot(fresh.x0 - pair.x0, fresh.y0 - pair.y0) < 0.05, world.name
        assert fresh.duration == pytest.approx(pair.duration, rel=0.25)


def test_reference_sets_with_bad_parts_are_refused(tmp_path):
    from harmonav.nav.references import record_reference_set

    with pytest.raises(harmonav.ConfigError, match="references"):
        design.load_reference_set(tmp_path / "nothing")
    record_reference_set(tmp_path, design_worlds("training")[:1], design_worlds("test")[:1])
    manifest = json.loads((tmp_path / "references.json").read_text())
    bad = dict(manifest, sampling_time=-1)
    folder = tmp_path / "bad"
    folder.mkdir()
    for f in ("train_01.csv", "test_01.csv"):
        (folder / f).write_text((tmp_path / f).read_text())
    (folder / "references.json").write_text(json.dumps(bad))
    with pytest.raises(harmonav.ConfigError, match="sampling_time"):
        design.load_reference_set(folder)
    (folder / "references.json").write_text(json.dumps(dict(manifest, sampling_time=0.05)))
    with pytest.raises(harmonav.ConfigError, match="0.05 s apart"):
        design.load_reference_set(folder)
    (folder / "references.json").write_text(json.dumps(dict(manifest, format="other")))
    with pytest.raises(harmonav.ConfigError, match="format"):
        design.load_reference_set(folder)
    (folder / "references.json").write_text(json.dumps(dict(manifest, training=[])))
    with pytest.raises(harmonav.ConfigError, match="training"):
        design.load_reference_set(folder)


def test_generated_worlds_turn_with_their_heading_and_are_validated():
    w = generate_world(5, heading=0.0)
    assert w.start.phi == 0.0 and w.goal[0] > 3.5
    nav.Navigator(w, nav.default_controllers(), nav.default_camera(), nav.default_config())  # start is free
    field = generate_world(31, kind="field", obstacles=(25, 30))
    cylinders = [o for o in field.obstacles if o.shape == nav.Shape.cylinder]
    assert len(cylinders) > 15 and max(o.radius for o in cylinders) <= 0.14
    assert nav.world_to_json(generate_world(5, heading=0.0)) == nav.world_to_json(w)  # seeded
    with pytest.raises(harmonav.ConfigError, match="kind"):
        generate_world(1, kind="maze")


def test_a_pair_knows_what_it_was_designed_for():
    d = design.design_pair("DyHS-HASBA-Pref", design.Protocol.navigation(iterations=40), seed=3)
    meta = json.loads(d.pair.metadata_json)
    assert meta["sampling_time"] == loop_defaults().dt
    assert meta["reference_speed"] == pytest.approx(loop_defaults().speed)
    assert meta["protocol_name"] == "navigation" and meta["protocol"]["references"] == "navigation"
    # the r_m' input covers v_ref: its gain is at most 1 / v_ref
    for ctrl in (d.pair.x, d.pair.y):
        assert ctrl.fuzzy.input_gains[1] <= 1 / loop_defaults().speed + 1e-9
    paper = json.loads(design.design_pair("DyHSBA", design.Protocol(iterations=5), seed=1).pair.metadata_json)
    assert paper["sampling_time"] == 1.0 and paper["reference_speed"] == pytest.approx(0.15)
    # the navigation loop takes both from the pair
    s = nav.pair_settings(d.pair)
    assert (s.sampling_time, s.reference_speed) == (meta["sampling_time"], meta["reference_speed"])
    # and such a pair, designed on the spot, navigates environment I at them
    cfg = nav.default_config(controllers=d.pair)
    r = nav.Navigator(nav.example_world("environment_1"), d.pair, nav.default_camera(), cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message
    assert r.reference_speed == pytest.approx(meta["reference_speed"])
    assert np.diff(r.steps["t"]).min() == pytest.approx(meta["sampling_time"])


def test_default_config_applies_the_pairs_settings():
    pair = nav.default_controllers()
    cfg = nav.default_config(controllers=pair)  # no metadata: the defaults
    assert cfg.loop.dt == loop_defaults().dt and cfg.loop.auto_speed
    tagged = ControllerPair(
        x=pair.x, y=pair.y, metadata_json='{"sampling_time": 0.2, "reference_speed": 0.12}'
    )
    cfg = nav.default_config(controllers=tagged, robot_width=0.35)
    assert (cfg.loop.dt, cfg.loop.speed, cfg.loop.auto_speed) == (0.2, 0.12, False)
    assert cfg.loop.robot_radius == pytest.approx(0.175)
    s = nav.pair_settings(tagged)
    assert "dt 0.2 s and v_ref 0.12 m/s from the pair's metadata" in nav.settings_note(s)
    assert "overridden" in nav.settings_note(s, dt_given=True) and nav.settings_note(nav.PairSettings()) == ""
    with pytest.raises(harmonav.ConfigError, match=r"metadata\.sampling_time"):
        nav.settings_from_metadata('{"sampling_time": "slow"}')
    # the first step's rate as in the training references: the explicit field decides, nothing else
    assert nav.settings_from_metadata('{"first_step_rate": true}').first_step_rate is True
    assert nav.settings_from_metadata('{"first_step_rate": false}').first_step_rate is False
    assert nav.settings_from_metadata('{"protocol_name": "paper"}').first_step_rate is None
    assert nav.settings_from_metadata("{}").first_step_rate is None
    paper = ControllerPair(
        x=pair.x, y=pair.y, metadata_json='{"first_step_rate": true, "sampling_time": 1.0}'
    )
    assert nav.default_config(controllers=paper).track.first_step_rate
    assert not nav.default_config(controllers=pair).track.first_step_rate  # no metadata: off
    assert "first-step rate on" in nav.settings_note(nav.pair_settings(paper))
    with pytest.raises(harmonav.ConfigError, match=r"metadata\.first_step_rate"):
        nav.settings_from_metadata('{"first_step_rate": "yes"}')
    bad = ControllerPair(x=pair.x, y=pair.y, metadata_json='{"reference_speed": -1}')
    with pytest.raises(ValueError, match=r"metadata\.reference_speed"):
        nav.default_config(controllers=bad)


def test_the_shipped_pairs_reach_the_goal_at_their_own_settings():
    for config in design.shipped_configurations():
        pair = design.shipped_controllers(config)
        meta = json.loads(pair.metadata_json)
        assert meta["protocol_name"] == "navigation", config.name
        cfg = nav.default_config(controllers=pair)
        assert cfg.loop.dt == meta["sampling_time"] == loop_defaults().dt
        r = nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(), cfg).run()
        assert r.outcome == nav.Outcome.reached_goal, (config.name, r.message)


def test_pairs_of_both_protocols_ship_for_the_default_robot():
    for protocol, dt, first_step_rate in (("navigation", 0.1, False), ("paper", 1.0, True)):
        shipped = design.shipped_configurations(protocol)
        assert [c.name for c in shipped] == [c.name for c in design.CONFIGURATIONS], protocol
        for c in shipped:
            meta = json.loads(design.shipped_controllers(c, protocol).metadata_json)
            assert meta["protocol_name"] == protocol and meta["sampling_time"] == dt
            assert meta["first_step_rate"] is first_step_rate
            robot = nav.robot_setup_from_json(json.dumps(meta["robot"]))
            assert robot.differences(nav.RobotSetup()) == [], (protocol, c.name)
            assert meta["reference_speed"] == pytest.approx(nav.RobotSetup().reference_speed)
    with pytest.raises(harmonav.ConfigError, match="protocol"):
        design.shipped_path("DyHSBA", "fast")


def test_a_pair_run_on_another_robot_is_warned_about(tmp_path):
    pair = design.shipped_controllers()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cfg = nav.default_config(controllers=pair)  # its own robot: no warning
    assert nav.robot_mismatch(nav.pair_settings(pair), cfg) == ""
    fast = nav.RobotSetup(
        name="fast",
        wheel_base=0.34,
        wheel_radius=0.05,
        pulses_per_turn=512,
        servo=robot.ServoCalibration(max_speed=0.6),
        reference_speed=0.4,
    )
    with pytest.warns(nav.RobotMismatchWarning, match=r"robot 'paper'.*wheel_base: 0.3 vs 0.34"):
        cfg = nav.default_config(controllers=pair, robot=fast)
    assert (
        cfg.wheels.wheel_base == 0.34 and cfg.servo.max_speed == 0.6 and cfg.odometry.pulses_per_turn == 512
    )
    # a robot file, and a pair asking for references faster than this robot's wheels
    path = tmp_path / "fast.json"
    path.write_text(fast.to_json())
    quick = ControllerPair(x=pair.x, y=pair.y, metadata_json='{"reference_speed": 0.4}')
    with pytest.warns(nav.RobotMismatchWarning, match="faster than this robot's wheels"):
        nav.default_config(controllers=quick)
    assert nav.default_config(robot=str(path)).loop.speed == 0.4
    with pytest.raises(harmonav.ConfigError, match="robot"):
        nav.default_config(robot=str(tmp_path / "missing.json"))


def test_navigate_says_where_dt_and_speed_come_from(tmp_path, capsys):
    pair = str(design.shipped_path("DyHS-HASBA-Pref"))
    out = tmp_path / "out"
    args = [
        "navigate",
        "--world",
        "environment_2",
        "--controllers",
        pair,
        "--out",
        str(out),
        "--animation",
        "",
    ]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "from the pair's metadata" in text
    summary = json.loads((out / "summary.json").read_text())
    assert summary["dt_s"] == 0.1 and summary["v_ref_m_per_s"] == pytest.approx(loop_defaults().speed)
    # the pair's dt overridden: it still reaches the goal (exit 0), at 0.2 s
    assert main(args + ["--dt", "0.2", "--plot", "", "--csv", ""]) == 0
    assert "overridden on the command line" in capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    assert summary["dt_s"] == 0.2 and summary["outcome"] == "reached_goal" and summary["success"]
    # a run that ends before the goal exits 1, and says why
    assert main(args + ["--time-limit", "5", "--plot", "", "--csv", ""]) == 1
    assert "timeout" in capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "timeout" and not summary["success"] and summary["time_s"] <= 5.0 + 0.2


def test_bench_barn_and_figures_use_the_pairs_settings(tmp_path, capsys):
    pair = str(design.shipped_path("PSO-HASBA-Pref"))
    out = tmp_path / "barn"
    assert (
        main(["bench", "barn", "--worlds", "3", "--controllers", pair, "--out", str(out), "--worst", "0"])
        == 0
    )
    summary = json.loads((out / "summary.json").read_text())
    assert summary["dt_s"] == 0.1 and "metadata" in summary["settings"]
    assert "from the pair's metadata" in capsys.readouterr().out


def test_references_and_design_commands(tmp_path):
    refs = tmp_path / "refs"
    cmd = [sys.executable, "-m", "harmonav.cli.main"]
    res = subprocess.run(
        cmd + ["references", "--out", str(refs), "--training", "design_train_2", "--test", "design_test_3"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "reference set written" in res.stdout and (refs / "train_01.csv").exists()
    out = tmp_path / "pair.json"
    res = subprocess.run(
        cmd
        + [
            "design",
            "--protocol",
            "navigation",
            "--references",
            str(refs),
            "--iterations",
            "5",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "designed for dt 0.1 s and v_ref 0.15 m/s on the robot 'paper'" in res.stdout
    meta = json.loads(ControllerPair.load(str(out)).metadata_json)
    assert meta["protocol"]["references"] == str(refs) and meta["reference_speed"] == pytest.approx(0.15)
    # the paper's protocol refuses a set recorded at another sampling time
    bad = subprocess.run(
        cmd + ["design", "--references", str(refs), "--iterations", "5", "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "dt" in bad.stderr


def test_design_takes_a_robot_file_and_records_it(tmp_path):
    fast = nav.RobotSetup(
        name="fast", wheel_base=0.34, servo=robot.ServoCalibration(max_speed=0.6), reference_speed=0.4
    )
    robot_file = tmp_path / "fast.json"
    robot_file.write_text(fast.to_json())
    out = tmp_path / "pair.json"
    cmd = [sys.executable, "-m", "harmonav.cli.main", "design", "--iterations", "3", "--out", str(out)]
    res = subprocess.run(cmd + ["--robot", str(robot_file)], capture_output=True, text=True, check=True)
    assert "v_ref 0.4 m/s on the robot 'fast'" in res.stdout
    meta = json.loads(ControllerPair.load(str(out)).metadata_json)
    designed = nav.robot_setup_from_json(json.dumps(meta["robot"]))
    assert designed.name == "fast" and designed.differences(fast) == []
    assert meta["reference_speed"] == pytest.approx(0.4)  # generated references at the robot's v_ref
    # without --robot: the default robot, recorded whole
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    meta = json.loads(ControllerPair.load(str(out)).metadata_json)
    assert meta["robot"]["name"] == "paper" and meta["robot"]["wheel_base"] == 0.3
    # references faster than the robot's wheels, and a recorded set of another robot, are refused
    bad = subprocess.run(cmd + ["--speed", "0.3"], capture_output=True, text=True)
    assert bad.returncode == 2 and "faster than the robot 'paper'" in bad.stderr
    bad = subprocess.run(
        cmd + ["--protocol", "navigation", "--robot", str(robot_file)], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "recorded with the robot 'paper'" in bad.stderr


def test_the_navigation_iae_measures():
    """The three IAE of a navigation (docs/design.md, "The navigation IAE"): to the planned path
    (the paper's), to the step's reference point, and per axis summed; each eq. 11 over the
    tracking steps. The reference point lies on the planned path, so the path IAE is at most the
    distance IAE, and |d| <= |d_x| + |d_y| <= sqrt(2) |d| bounds the axes IAE by the distance IAE."""
    pair = design.shipped_controllers("DyHS-HASBA-Pref", "paper")
    cfg = nav.default_config(controllers=pair)
    r = nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(), cfg).run()
    assert r.outcome == nav.Outcome.reached_goal, r.message
    assert 0 < r.iae_path < r.iae_distance <= r.iae <= math.sqrt(2) * r.iae_distance + 1e-12
    assert r.iae == pytest.approx(r.iae_x + r.iae_y, rel=1e-12)
    # the robot lags behind its reference along the path: that lag is no distance from the path
    assert r.iae_path < 0.8 * r.iae_distance
