"""MCAP run logs: `harmonav navigate --mcap` writes ROS 2 messages that the mcap reader
(with mcap-ros2-support) and rosbags read back, with the topics, counts and timestamps
of the run."""

from __future__ import annotations

import json
import math
from collections import Counter

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from test_navigate_robot import bench, navigate_command, replay  # noqa: F401  (fixtures)

from harmonav import ConfigError, nav
from harmonav.cli.main import main
from harmonav.mcap import TOPICS, Writer, WriterParams, write_run
from harmonav.sim import Pose


def _world():
    w = nav.World(name="simple", start=Pose(x=0.0, y=0.0, phi=math.pi / 2), goal=np.array([0.2, 3.5]))
    w.obstacles = [nav.Obstacle(shape=nav.Shape.cylinder, position=np.array([0.1, 1.7]), radius=0.2)]
    return w


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    out = tmp_path_factory.mktemp("mcap")
    world = out / "w.json"
    _world().save(str(world))
    assert (
        main(["navigate", "--world", str(world), "--out", str(out), "--mcap", "run.mcap", "--animation", ""])
        == 0
    )
    cfg = nav.default_config()
    cfg.look.record_frames_every = 1
    result = nav.Navigator(_world(), nav.default_controllers(), nav.default_camera(), cfg).run()
    return out / "run.mcap", result, json.loads((out / "summary.json").read_text())


def test_mcap_reader_reads_every_topic_with_its_ros2_type_and_counts(logged):
    path, result, summary = logged
    steps = result.steps
    looks = [look for look in result.looks_log]
    framed = [look for look in looks if look.frame is not None]
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        stats = reader.get_summary().statistics
        channels = reader.get_summary().channels
        schemas = reader.get_summary().schemas
        assert reader.get_header().profile == "ros2"
        topics = {c.topic: schemas[c.schema_id].name for c in channels.values()}
        assert topics == TOPICS
        counts = Counter()
        times = {}
        decoded = {}
        for _schema, channel, message, ros in reader.iter_decoded_messages():
            counts[channel.topic] += 1
            times.setdefault(channel.topic, []).append(message.log_time)
            decoded.setdefault(channel.topic, ros)
    n = len(steps["t"])
    assert summary["success"] and n > 10
    assert (
        counts["/pose"]
        == counts["/pose/true"]
        == counts["/wheels/command"]
        == counts["/wheels/encoders"]
        == n
    )
    assert counts["/camera/image"] == counts["/camera/binary"] == len(framed) >= 3
    assert counts["/path/planned"] == counts["/path/tracked"] == sum(len(look.path) > 0 for look in looks)
    assert stats.message_count == sum(counts.values())
    # log times are the run's times [ns], in order
    np.testing.assert_array_equal(np.array(times["/pose"]), np.round(steps["t"] * 1e9).astype(np.int64))
    assert times["/camera/image"] == [round(look.t * 1e9) for look in framed]
    # the messages decode to what the run held
    image = decoded["/camera/image"]
    frame = framed[0].frame
    assert (image.height, image.width, image.encoding, image.step) == (
        frame.shape[0],
        frame.shape[1],
        "bgr8",
        3 * frame.shape[1],
    )
    np.testing.assert_array_equal(np.frombuffer(image.data, np.uint8).reshape(frame.shape), frame)
    assert decoded["/camera/binary"].encoding == "mono8"
    pose = decoded["/pose"].pose
    assert (pose.position.x, pose.position.y) == (steps["x_est"][0], steps["y_est"][0])
    assert pose.orientation.w == pytest.approx(math.cos(steps["phi_est"][0] / 2))
    assert list(decoded["/wheels/command"].data) == [steps["v_left"][0], steps["v_right"][0]]
    planned = decoded["/path/planned"]
    first = next(look for look in looks if len(look.path))
    assert len(planned.poses) == len(first.path) and planned.header.frame_id == "world"
    assert planned.poses[-1].pose.position.x == first.path[-1, 0]


def test_rosbags_reads_the_same_file(logged):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    path, result, _ = logged
    counts = Counter()
    last = {}
    with AnyReader([path], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == TOPICS
        for connection, timestamp, raw in reader.messages():
            counts[connection.topic] += 1
            last[connection.topic] = (timestamp, reader.deserialize(raw, connection.msgtype))
        assert reader.start_time == 0
        assert reader.end_time == round(result.steps["t"][-1] * 1e9) + 1
    assert counts["/pose"] == len(result.steps["t"])
    timestamp, encoders = last["/wheels/encoders"]
    assert timestamp == round(result.steps["t"][-1] * 1e9)
    assert list(encoders.data) == [
        round(np.sum(result.steps["dp_left"])),
        round(np.sum(result.steps["dp_right"])),
    ]
    _, image = last["/camera/image"]
    assert image.encoding == "bgr8" and len(image.data) == image.height * image.step


def test_writer_validates_and_reports_io_errors(tmp_path):
    with pytest.raises(ConfigError, match="cannot write"):
        Writer(str(tmp_path / "no" / "such" / "dir.mcap"))
    with pytest.raises(ConfigError, match="chunk_size"):
        Writer(str(tmp_path / "a.mcap"), WriterParams(chunk_size=10))
    with Writer(str(tmp_path / "b.mcap"), WriterParams(chunk_size=1024)) as w:
        s = w.add_schema(name="x", encoding="jsonschema", data="{}")
        c = w.add_channel(topic="/x", schema_id=s, message_encoding="json")
        for k in range(500):  # several chunks
            w.write(c, k * 1000, json.dumps({"k": k}).encode())
        with pytest.raises(ConfigError, match="no channel 7"):
            w.write(7, 0, b"")
    with open(tmp_path / "b.mcap", "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert len(summary.chunk_indexes) > 1 and summary.statistics.message_count == 500
        ks = [json.loads(m.data)["k"] for _, _, m in reader.iter_messages()]
    assert ks == list(range(500))
    with pytest.raises(ConfigError, match="closed"):
        w.write(c, 0, b"")


def test_write_run_without_frames_logs_no_images(tmp_path):
    result = nav.Navigator(
        _world(), nav.default_controllers(), nav.default_camera(), nav.default_config()
    ).run()
    count = write_run(result, str(tmp_path / "r.mcap"), simulated=False)
    with open(tmp_path / "r.mcap", "rb") as f:
        summary = make_reader(f).get_summary()
    topics = Counter()
    for channel_id, n in summary.statistics.channel_message_counts.items():
        topics[summary.channels[channel_id].topic] = n
    assert "/pose/true" not in {c.topic for c in summary.channels.values()}
    assert topics["/camera/image"] == 0 and topics["/pose"] == len(result.steps["t"])
    assert count == summary.statistics.message_count


def test_harmonav_navigate_on_the_robot_writes_the_same_log(replay, bench):  # noqa: F811  (fixtures)
    """harmonav-navigate through the firmware-in-the-loop bench, with --mcap."""
    import subprocess

    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    _, pty = bench
    log = replay / "robot.mcap"
    out = subprocess.run(
        [*navigate_command(replay, pty), "--mcap", str(log)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stdout + out.stderr
    summary = json.loads((replay / "summary.json").read_text())
    assert summary["settings"]["mcap"] == str(log)
    counts = Counter()
    with AnyReader([log], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        for connection, _, raw in reader.messages():
            counts[connection.topic] += 1
            if connection.topic == "/wheels/encoders":
                last = reader.deserialize(raw, connection.msgtype)
    assert topics == {k: v for k, v in TOPICS.items() if k != "/pose/true"}  # no true pose on the robot
    assert counts["/pose"] == counts["/wheels/command"] == summary["cycles"] > 10
    assert counts["/camera/image"] == counts["/camera/binary"] == summary["looks"] >= 1
    assert last.data[0] > 5  # the firmware turned the wheels, the encoders counted


def test_a_robot_run_killed_midway_leaves_its_mcap_readable_up_to_the_last_chunk(replay, bench):  # noqa: F811
    """harmonav-navigate streams its log: chunks of one second reach the file during the run,
    so that SIGKILL (no chance to finish the file) leaves every chunk but the open one."""
    import signal
    import subprocess
    import time

    from mcap.exceptions import EndOfFile
    from mcap.reader import NonSeekingReader
    from test_navigate_robot import read_cycles

    _, pty = bench
    log = replay / "killed.mcap"
    cycles = replay / "cycles.csv"
    proc = subprocess.Popen(
        [*navigate_command(replay, pty, "--goal", "3,0"), "--mcap", str(log)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None:  # 3.5 s of run, however loaded the machine
            rows = read_cycles(cycles) if cycles.exists() else []
            if rows and float(rows[-1]["t"]) >= 3.5:
                break
            time.sleep(0.05)
        assert proc.poll() is None, proc.communicate()
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == -signal.SIGKILL
    t_killed = float(read_cycles(cycles)[-1]["t"])
    times: dict[str, list[int]] = {}
    with open(log, "rb") as f:
        reader = NonSeekingReader(f, decoder_factories=[DecoderFactory()])
        with pytest.raises(EndOfFile):  # no summary, no footer: the run never finished the file
            for _, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
                times.setdefault(channel.topic, []).append(message.log_time)
                if channel.topic == "/pose":
                    assert math.isfinite(decoded.pose.position.x) and decoded.header.frame_id == "world"
                if channel.topic == "/camera/image":
                    assert (decoded.encoding, decoded.height, decoded.width) == ("bgr8", 240, 320)
    assert set(times) >= {"/camera/image", "/camera/binary", "/pose", "/wheels/command", "/wheels/encoders"}
    per_step = [len(times[t]) for t in ("/pose", "/wheels/command", "/wheels/encoders")]
    assert (
        min(per_step) >= 10 and max(per_step) - min(per_step) <= 1
    )  # a chunk may close inside a step's three
    for topic, ts in times.items():
        assert ts == sorted(ts), topic
    # chunks close each second of log time: the file holds the run up to at most ~1 s before the kill
    assert times["/pose"][-1] / 1e9 >= t_killed - 2.0, (times["/pose"][-1] / 1e9, t_killed)
