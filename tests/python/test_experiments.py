"""Campaigns: resumable results, a reduced Table 1 end to end, Dask on loopback, statistics."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harmonav.design import CONFIGURATIONS, Protocol
from harmonav.experiments import Campaign, ResultsFile, friedman_test, holm, pairwise_wilcoxon, run_campaign
from harmonav.experiments.tables import summarize, table_markdown

SMALL = Protocol(iterations=8, training_seeds=(1,), test_seeds=(9,))
DYHS = [c for c in CONFIGURATIONS if c.optimizer == "DyHS"]


def strip(records):
    return [{k: v for k, v in r.items() if k != "seconds"} for r in records]


def test_resume_skips_done_runs_and_repairs_a_torn_line(tmp_path):
    camp = Campaign("t", DYHS[:2], runs=3, protocol=SMALL)
    f = tmp_path / "results.jsonl"
    full = run_campaign(camp, f, workers=1, progress=False)
    assert len(full) == 6
    # simulate a crash: keep the header and 2 records, then half a line
    lines = f.read_bytes().split(b"\n")
    f.write_bytes(b"\n".join(lines[:3]) + b"\n" + lines[3][:40])
    header, done = ResultsFile(f).load()
    assert header["name"] == "t" and len(done) == 2
    assert f.read_bytes().endswith(b"\n")  # torn tail removed atomically
    seen = []
    again = run_campaign(camp, f, resume=True, workers=2, progress=False, on_record=seen.append)
    assert len(seen) == 4  # only the missing runs were done
    assert strip(again) == strip(full)  # and they give the same numbers
    with pytest.raises(ValueError, match="another campaign"):
        run_campaign(
            Campaign("t", DYHS[:2], runs=3, protocol=SMALL, base_seed=5), f, resume=True, progress=False
        )


def test_reduced_table1_end_to_end(tmp_path):
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "harmonav.cli.main",
        "reproduce",
        "table1",
        "--runs",
        "3",
        "--iterations",
        "6",
        "--out",
        str(out),
        "--workers",
        "2",
    ]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert "| DyHS-HASBA-Pref-V |" in res.stdout and "wall time" in res.stdout
    assert "Friedman test over 6 configurations and 3 paired runs" in res.stdout
    md = (out / "table1.md").read_text()
    assert md.count("\n") == 8  # header, rule, 6 rows
    csv = (out / "table1.csv").read_text().splitlines()
    assert csv[0].startswith("configuration,runs,mfs_x") and len(csv) == 7
    assert "0.9031" in md  # the paper's best IAE of DyHS-HASBA-Pref
    plots = os.listdir(out / "plots")
    assert "convergence.png" in plots and "boxes.png" in plots and any("mfs" in p for p in plots)
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()[1:]]
    assert len(records) == 18 and all(np.isfinite(r["test_iae"]) for r in records)
    # resume: nothing left to do
    res2 = subprocess.run(cmd + ["--resume", "--no-plots"], capture_output=True, text=True, check=True)
    assert "wall time" in res2.stdout


def test_dask_cluster_on_loopback_gives_the_local_results(tmp_path):
    distributed = pytest.importorskip("distributed")
    camp = Campaign("d", [DYHS[2], CONFIGURATIONS[4]], runs=2, protocol=SMALL)
    local = run_campaign(camp, tmp_path / "local.jsonl", workers=1, progress=False)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tcp://127.0.0.1:")
        remote = run_campaign(camp, tmp_path / "dask.jsonl", scheduler=address, progress=False)
    assert strip(remote) == strip(local)


def test_statistics():
    assert holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    rng = np.random.default_rng(0)
    records = []
    for run in range(12):
        for j, name in enumerate(["A", "B", "C"]):
            records.append(
                {"configuration": name, "run": run, "test_iae": 1.0 + j * 0.5 + 0.05 * rng.standard_normal()}
            )
    pw = pairwise_wilcoxon(records, ["A", "B", "C"])
    ab = next(r for r in pw if r["a"] == "A" and r["b"] == "B")
    assert ab["better"] == "A" and ab["p"] < 0.001 and ab["p_holm"] <= 3 * ab["p"] + 1e-12
    f = friedman_test(records, ["A", "B", "C"])
    assert f["p"] < 1e-4 and f["mean_ranks"]["A"] == pytest.approx(1.0)


def test_summary_columns():
    recs = [
        {
            "configuration": "DyHSBA",
            "run": i,
            "seed": i,
            "test_iae": v,
            "mf_counts_x": [5, 5],
            "mf_counts_y": [5, 5],
            "training_cost_x": 1.0,
            "training_cost_y": 1.0,
            "evaluations": 10,
            "simulations": 30,
            "seconds": 0.1,
        }
        for i, v in enumerate([1.0, 2.0, 3.0])
    ]
    rows = summarize(recs, ["DyHSBA"])
    assert (
        rows[0]["best_iae"] == 1.0
        and rows[0]["average_iae"] == 2.0
        and rows[0]["std_iae"] == pytest.approx(1.0)
    )
    assert (
        "| DyHSBA | 5 | 5 | 1.0000 | 2.0000 | 1.0000 | 3 | 5 | 5 | 1.0176 | 1.5029 | 0.3371 |"
        in table_markdown(rows, 1)
    )
