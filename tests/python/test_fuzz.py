"""Coverage-guided fuzzing (atheris) of every loader and of the vision and navigation entry
points, within a fixed budget (about 60 s in all), from the seed corpus in tests/fuzz/corpus.
A crash, a hang (an input taking over 20 s), an unexpected exception or a process over
3 GB fails the test; libFuzzer's report and the offending input are in the test's output.
A longer run: python tests/fuzz/fuzz_TARGET.py -max_total_time=600 /tmp/c tests/fuzz/corpus/TARGET"""

from __future__ import annotations

import os
import subprocess
import sys

import atheris  # noqa: F401  (a test dependency, the test extra of pyproject.toml: fails here if missing)
import pytest

BUDGET = {"loaders": 20, "vision": 15, "navigation": 15}  # [s]
#: libFuzzer's seed: the suite explores the same inputs in the same order on every run, so that it
#: passes or fails the same way (a faster machine goes further along the same sequence). Runs with
#: fresh seeds, to find new faults, are the longer runs by hand (docs/robustness.md).
SEED = 1


@pytest.mark.parametrize("target", sorted(BUDGET))
def test_fuzz(target, root_dir, tmp_path):
    fuzz = root_dir / "tests" / "fuzz"
    corpus = tmp_path / "corpus"  # new inputs go here, the kept seeds stay as they are
    corpus.mkdir()
    cmd = [
        sys.executable,
        str(fuzz / f"fuzz_{target}.py"),
        f"-max_total_time={BUDGET[target]}",
        f"-seed={SEED}",
        "-timeout=20",
        "-rss_limit_mb=3072",
        f"-artifact_prefix={tmp_path}/",
        "-print_final_stats=1",
        str(corpus),
        str(fuzz / "corpus" / target),
    ]
    out = subprocess.run(
        cmd,
        capture_output=True,
        text=True,
        timeout=BUDGET[target] + 120,
        env={**os.environ, "MPLBACKEND": "Agg"},
    )
    report = out.stdout[-3000:] + out.stderr[-6000:]
    crashes = [
        p.name for p in tmp_path.iterdir() if p.name.startswith(("crash-", "timeout-", "oom-", "leak-"))
    ]
    assert out.returncode == 0 and not crashes, report
    assert "stat::number_of_executed_units" in out.stderr, report
    runs = int(out.stderr.split("stat::number_of_executed_units:")[1].split()[0])
    assert runs >= 100, report  # the budget was spent fuzzing, not starting up
