"""The command line: a bad argument, file or setting gives one line on stderr and exit
status 2, never a traceback; Ctrl-C gives 'interrupted' and 130."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from harmonav.cli.main import main


def _error(capsys, *argv) -> str:
    """The stderr of a command that must fail with status 2 and one line."""
    try:
        code = main(list(argv))
    except SystemExit as exc:  # argparse
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, (argv, code, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    return lines[0]


@pytest.mark.parametrize(
    "argv, words",
    [
        (["bench", "barn", "--worlds", "300"], ["worlds", "300"]),
        (["bench", "barn", "--worlds", "5-2"], ["worlds", "5-2"]),
        (["bench", "barn", "--worlds", "x"], ["worlds", "x"]),
        (["bench", "barn", "--worlds", "-3"], ["worlds", "-3"]),
        (["design", "--seed", "-5"], ["--seed", "-5"]),
        (["design", "--seed", "2**64"], ["--seed", "2**64"]),
        (["design", "--seed", str(2**64)], ["--seed"]),
        (["reproduce", "table1", "--seed", str(2**64 + 1)], ["--seed"]),
        (["design", "--threads", "100000"], ["--threads"]),
        (["design", "--iterations", "0"], ["--iterations"]),
        (["simulate", "x.json", "--dt", "nan"], ["--dt"]),
        (["simulate", "x.json", "--dt", "-1"], ["--dt"]),
        (["navigate", "--world", "environment_1", "--fraction", "2"], ["--fraction"]),
        (["navigate", "--world", "environment_1", "--dt", "1e-9"], ["dt", "1e-09"]),
        (["navigate", "--world", "no_such_world"], ["world", "no_such_world"]),
        (["simulate", "no_such_file.json"], ["no_such_file.json"]),
        (["frobnicate"], ["frobnicate"]),
    ],
)
def test_bad_arguments_give_one_line_and_status_2(capsys, monkeypatch, tmp_path, argv, words):
    monkeypatch.chdir(tmp_path)
    line = _error(capsys, *argv)
    for w in words:
        assert w in line, line


def test_a_bad_file_gives_one_line(capsys, tmp_path, data_dir):
    text = json.loads((data_dir / "golden_controller.json").read_text())
    text["version"] = 4294967297
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(text))
    line = _error(capsys, "simulate", str(bad), "--plot", "")
    assert str(bad) in line and "version" in line


def test_a_missing_controller_file_is_named_before_any_world_is_generated(capsys, tmp_path):
    out = tmp_path / "b"
    line = _error(
        capsys,
        "bench",
        "worlds",
        "--count",
        "400",
        "--seed",
        "1",
        "--controllers",
        "nope.json",
        "--out",
        str(out),
    )
    assert "nope.json" in line
    assert not (out / "worlds").exists()  # nothing generated (400 worlds took half a minute first)


def test_a_simulation_too_long_to_record_is_refused_up_front(capsys, tmp_path, data_dir):
    line = _error(
        capsys,
        "simulate",
        str(data_dir / "golden_controller.json"),
        "--t-final",
        "1e9",
        "--plot",
        str(tmp_path / "p.png"),
    )
    assert "limit" in line


def test_a_goal_far_away_names_the_reason(capsys, tmp_path):
    world = json.loads(
        open(
            os.path.join(
                os.path.dirname(__file__),
                "..",
                "..",
                "python",
                "harmonav",
                "data",
                "worlds",
                "environment_1.json",
            )
        ).read()
    )
    world["goal"] = [1e6, 1e6]
    path = tmp_path / "far.json"
    path.write_text(json.dumps(world))
    line = _error(capsys, "navigate", "--world", str(path), "--out", str(tmp_path / "o"))
    assert "floor map" in line and "limit" in line


def test_an_unexpected_error_is_one_line_too(capsys, monkeypatch):
    from harmonav.cli import simulate

    def boom(args):
        raise IndexError("list index out of range")

    monkeypatch.setattr(simulate, "run", boom)
    line = _error(capsys, "simulate", "x.json")
    assert "IndexError" in line


def test_ctrl_c_on_the_command_line_is_one_line_and_130(tmp_path):
    child = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "harmonav",
            "bench",
            "barn",
            "--worlds",
            "0-299",  # all of BARN: many seconds even on a fast machine, so Ctrl-C comes mid-run
            "--jobs",
            "2",
            "--out",
            str(tmp_path / "b"),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(3.0)
    assert child.poll() is None, "the run ended before Ctrl-C: the test needs a longer one"
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=30)
    took = time.monotonic() - sent
    assert child.returncode == 130, err
    assert err.strip().splitlines()[-1].endswith("interrupted") and "Traceback" not in err
    assert took < 2.0  # the process ends at once (interpreter shutdown included)
