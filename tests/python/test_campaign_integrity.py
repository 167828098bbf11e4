"""Campaign results: records keyed by the seed and checked against the header, one writer
per folder, foreign lines refused by line number, workers that end with their parent,
I/O errors that name their file."""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from harmonav import ConfigError
from harmonav.design import CONFIGURATIONS, Protocol
from harmonav.experiments import Campaign, ResultsFile, run_campaign
from harmonav.experiments.campaign import FolderLock, record_key

SMALL = Protocol(iterations=4, training_seeds=(1,), test_seeds=(9,))
DYHS = [c for c in CONFIGURATIONS if c.optimizer == "DyHS"]


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A small finished campaign (seed 0) and its results file's text."""
    f = tmp_path_factory.mktemp("c") / "results.jsonl"
    records = run_campaign(Campaign("t", DYHS[:1], runs=2, protocol=SMALL), f, workers=1, progress=False)
    return records, f.read_text()


def test_records_are_keyed_by_the_seed(finished):
    records, _ = finished
    assert [r["key"] for r in records] == [record_key(DYHS[0].name, i, i) for i in range(2)]
    assert all(r["key"].endswith(f"seed={r['seed']}") for r in records)


def test_records_of_another_seed_are_refused_on_resume(finished, tmp_path):
    records, text = finished
    f = tmp_path / "results.jsonl"
    seven = Campaign("t", DYHS[:1], runs=2, protocol=SMALL, base_seed=7)
    lines = text.splitlines()
    # the seed-7 header, but the seed-0 records (as two writers on one file left it)
    header = json.dumps({"campaign": seven.descriptor()}, sort_keys=True)
    f.write_text("\n".join([header] + lines[1:]) + "\n")
    with pytest.raises(ConfigError) as err:
        run_campaign(seven, f, resume=True, workers=1, progress=False)
    assert err.value.field == "line 2" and err.value.source == str(f)
    assert "seed 0" in str(err.value) and "seed 7" in str(err.value)


@pytest.mark.parametrize(
    "line, words",
    [
        ("[1, 2, 3]", ["line 3", "not a run's record"]),
        ('{"hello": 1}', ["line 3", "no 'key'"]),
        ('{"campaign": {}}', ["line 3", "not a run's record"]),
        ("{not json", ["line 3", "malformed"]),
        ('{"a": 1, "a": 2}', ["line 3", "duplicate"]),
    ],
)
def test_foreign_lines_are_refused_with_their_line_number(finished, tmp_path, line, words):
    _, text = finished
    lines = text.splitlines()
    f = tmp_path / "results.jsonl"
    f.write_text("\n".join(lines[:2] + [line] + lines[2:]) + "\n")
    with pytest.raises(ConfigError) as err:
        ResultsFile(f).load()
    for w in words:
        assert w in str(err.value)
    assert err.value.source == str(f)


@pytest.mark.parametrize(
    "field, value, words",
    [
        ("configurations", 5, ["line 1: campaign.configurations", "list of configuration names", "5"]),
        ("configurations", [1], ["line 1: campaign.configurations", "an array of 1 values"]),
        ("configurations", None, ["line 1: campaign.configurations", "missing"]),
        ("base_seed", "7", ["line 1: campaign.base_seed", "integer"]),
        ("base_seed", -1, ["line 1: campaign.base_seed", "-1"]),
    ],
)
def test_a_malformed_header_is_refused_naming_its_field(finished, tmp_path, field, value, words):
    _, text = finished
    lines = text.splitlines()
    head = json.loads(lines[0])
    if value is None:
        del head["campaign"][field]
    else:
        head["campaign"][field] = value
    f = tmp_path / "results.jsonl"
    f.write_text("\n".join([json.dumps(head)] + lines[1:]) + "\n")
    with pytest.raises(ConfigError) as err:
        ResultsFile(f).load()
    for w in words:
        assert w in str(err.value)
    assert err.value.source == str(f)


def test_a_torn_last_line_is_still_repaired(finished, tmp_path):
    _, text = finished
    f = tmp_path / "results.jsonl"
    f.write_text(text + '{"key": "dyhs-pref-fi')
    header, done = ResultsFile(f).load()
    assert len(done) == 2 and f.read_text() == text


def test_a_second_writer_is_refused_naming_the_holder(tmp_path):
    with FolderLock(tmp_path):
        with pytest.raises(ConfigError) as err:
            run_campaign(
                Campaign("t", DYHS[:1], runs=1, protocol=SMALL), tmp_path / "r.jsonl", progress=False
            )
        assert f"pid {os.getpid()}" in str(err.value)
        assert err.value.source == str(tmp_path / FolderLock.NAME)
    with FolderLock(tmp_path):  # released with its holder
        pass


def test_a_second_writer_in_another_process_is_refused(tmp_path):
    code = textwrap.dedent(
        f"""
        import time
        from harmonav.experiments.campaign import FolderLock
        with FolderLock({str(tmp_path)!r}):
            print("locked", flush=True)
            time.sleep(60)
        """
    )
    holder = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(ConfigError, match=f"pid {holder.pid} on "):
            with FolderLock(tmp_path):
                pass
    finally:
        holder.kill()
        holder.wait()
    with FolderLock(tmp_path):  # a killed holder leaves no stale lock
        pass


def test_an_io_error_names_the_file(tmp_path, monkeypatch):
    rf = ResultsFile("/dev/full")
    with pytest.raises(OSError) as err:
        rf.append({"key": "x"})
    assert err.value.errno == errno.ENOSPC and err.value.filename == "/dev/full"
    # a full disk under the atomic writer
    real_fsync = os.fsync

    def full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    target = tmp_path / "results.jsonl"
    with pytest.raises(OSError) as err:
        ResultsFile(target).start({"name": "x"})
    monkeypatch.setattr(os, "fsync", real_fsync)
    assert err.value.filename == str(target) and not target.exists()


def test_workers_end_with_their_parent(tmp_path):
    code = textwrap.dedent(
        f"""
        import os
        from harmonav.design import CONFIGURATIONS, Protocol
        from harmonav.experiments import Campaign, run_campaign
        camp = Campaign("k", [c for c in CONFIGURATIONS if c.optimizer == "DyHS"][:2], runs=4,
                        protocol=Protocol(iterations=100000, training_seeds=(1,), test_seeds=(9,)))
        run_campaign(camp, {str(tmp_path / "r.jsonl")!r}, workers=2, progress=False)
        """
    )
    parent = subprocess.Popen([sys.executable, "-c", code])
    children: list[int] = []
    for _ in range(300):
        time.sleep(0.1)
        children = _children(parent.pid)
        if len(children) >= 2:
            break
    assert len(children) >= 2
    parent.send_signal(signal.SIGKILL)
    parent.wait()
    for _ in range(100):
        if not any(_alive(c) for c in children):
            break
        time.sleep(0.1)
    alive = [c for c in children if _alive(c)]
    for c in alive:
        os.kill(c, signal.SIGKILL)
    assert not alive


def _children(pid: int) -> list[int]:
    out = subprocess.run(["ps", "-o", "pid=", "--ppid", str(pid)], capture_output=True, text=True).stdout
    return [int(x) for x in out.split()]


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def test_ctrl_c_stops_a_campaign_at_once_and_keeps_its_finished_runs(tmp_path):
    f = tmp_path / "r.jsonl"
    code = textwrap.dedent(
        f"""
        import time
        from harmonav.design import CONFIGURATIONS, Protocol
        from harmonav.experiments import Campaign, run_campaign
        camp = Campaign("k", [c for c in CONFIGURATIONS if c.optimizer == "DyHS"][:2], runs=6,
                        protocol=Protocol(iterations=3000, training_seeds=(1,), test_seeds=(9,)))
        try:
            run_campaign(camp, {str(f)!r}, workers=2, progress=False,
                         on_record=lambda r: print("record", flush=True))
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
        """
    )
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    deadline = threading.Timer(120.0, child.kill)  # a campaign that ignores Ctrl-C must not hang the suite
    deadline.start()
    assert child.stdout.readline().strip() == "record"  # one run finished
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    words = child.stdout.read().split()
    child.wait(timeout=30)
    deadline.cancel()
    assert "interrupted" in words, words
    assert float(words[words.index("interrupted") + 1]) - sent < 1.0
    assert not _children(child.pid)
    header, done = ResultsFile(f).load()
    assert header["name"] == "k" and len(done) >= 1
