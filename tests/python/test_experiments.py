"""Campaigns: resumable results, a reduced Table 1 end to end, Dask on loopback, statistics."""

import csv
import io
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harmonav.control import ControllerPair
from harmonav.design import CONFIGURATIONS, Protocol
from harmonav.experiments import Campaign, ResultsFile, friedman_test, holm, pairwise_wilcoxon, run_campaign
from harmonav.experiments.claims import CLAIMS, claims_csv, claims_markdown, evaluate_claims
from harmonav.experiments.stats import campaign_statistics_markdown
from harmonav.experiments.tables import summarize, table_csv, table_markdown

SMALL = Protocol(iterations=8, training_seeds=(1,), test_seeds=(9,))
DYHS = [c for c in CONFIGURATIONS if c.optimizer == "DyHS"]


def strip(records):
    """Records without their timings (everything else is deterministic)."""

    def clean(v):
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items() if k not in ("seconds", "navigation_seconds")}
        return v

    return [clean(r) for r in records]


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
        "--no-environments",
    ]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert "| DyHS-HASBA-Pref-V |" in res.stdout and "wall time: design campaign" in res.stdout
    assert "0 runs navigated, --no-environments" in res.stdout
    assert "Friedman test over 6 configurations and 3 paired runs" in res.stdout
    md = (out / "table1.md").read_text()
    assert md.count("\n") == 10 and "Environment" not in md  # title, blank, header, rule, 6 rows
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
    # the whole table for the file, only the significant pairs for a console
    full = campaign_statistics_markdown(records, ["A", "B", "C"])
    short = campaign_statistics_markdown(records, ["A", "B", "C"], significant_only=True)
    assert full == short  # every pair differs significantly here
    header = "| A | B | median A |"
    assert header in full
    same = records + [dict(r, configuration="A2") for r in records if r["configuration"] == "A"]
    assert "(no difference shown)" in campaign_statistics_markdown(same, ["A", "A2"])
    quiet = campaign_statistics_markdown(same, ["A", "A2"], significant_only=True)
    assert "0 significant" in quiet and header not in quiet and "(no difference shown)" not in quiet


def run_record(name: str, run: int, test_iae: float, **extra) -> dict:
    """A campaign record of one run, as the campaign writes it (5 MFs per input)."""
    return {
        "configuration": name,
        "run": run,
        "seed": run,
        "test_iae": test_iae,
        "mf_counts_x": [5, 5],
        "mf_counts_y": [5, 5],
        "training_cost_x": 1.0,
        "training_cost_y": 1.0,
        "evaluations": 10,
        "simulations": 30,
        "seconds": 0.1,
        **extra,
    }


def test_summary_columns():
    recs = [run_record("DyHSBA", i, v) for i, v in enumerate([1.0, 2.0, 3.0])]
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


NAV_SMALL = Protocol.navigation(iterations=8)
ENVS = ("environment_1", "environment_2")


def test_navigation_case_study_is_stored_per_run_and_resumes(tmp_path):
    f = tmp_path / "results.jsonl"
    design_only = Campaign("n", DYHS[:2], runs=2, protocol=NAV_SMALL)
    t: dict = {}
    base = run_campaign(design_only, f, workers=1, progress=False, timings=t)
    assert t["designed"] == 4 and t["navigated"] == 0 and all("environments" not in r for r in base)
    assert all(ControllerPair.from_json(r["pair"]).x.order == 1 for r in base)
    # the same campaign with the environments: only the navigation phase runs
    with_envs = Campaign("n", DYHS[:2], runs=2, protocol=NAV_SMALL, environments=ENVS)
    seen = []
    t = {}
    full = run_campaign(
        with_envs, f, resume=True, workers=2, progress=False, on_record=seen.append, timings=t
    )
    assert t["designed"] == 0 and t["navigated"] == 4 and len(seen) == 4
    for r in full:
        assert set(r["environments"]) == set(ENVS)
        for e in r["environments"].values():
            assert e["dt_s"] == NAV_SMALL.dt and e["v_ref_m_per_s"] == pytest.approx(0.15)
            assert (
                e["outcome"] in ("reached_goal", "collision", "no_path", "timeout")
                and e["iae"] >= 0 <= e["iae_path"]
            )
    assert strip([{k: v for k, v in r.items() if k != "environments"} for r in full]) == strip(base)
    # a crash while navigating: the torn last record is navigated again, nothing else
    lines = f.read_bytes().split(b"\n")
    f.write_bytes(b"\n".join(lines[:-2]) + b"\n" + lines[-2][:50])
    t = {}
    again = run_campaign(with_envs, f, resume=True, workers=1, progress=False, timings=t)
    assert t == {**t, "designed": 0, "navigated": 1}
    assert strip(again) == strip(full)
    # the same in one go gives the same numbers
    one_go = run_campaign(with_envs, tmp_path / "b.jsonl", workers=2, progress=False)
    assert strip(one_go) == strip(full)


def test_environment_tables_and_statistics():
    recs = []
    for run in range(6):
        for name, iae, ok in (
            ("DyHSBA", 0.5 + 0.01 * run, True),
            ("DyHS-HASBA-Con", 0.7 + 0.01 * run, run != 2),
        ):
            # the path IAE (the paper's measure) is what the tables report; the axes IAE beside it
            env = {
                "outcome": "reached_goal" if ok else "collision",
                "success": ok,
                "iae_path": iae,
                "iae": 3 * iae,
            }
            recs.append(run_record(name, run, iae, environments={"environment_1": env, "environment_2": env}))
    names = ["DyHSBA", "DyHS-HASBA-Con"]
    rows = summarize(recs, names, ENVS)
    con = rows[1]
    ok = [0.7 + 0.01 * r for r in range(6) if r != 2]
    assert con["environment_1_reached"] == 5 and con["environment_1_navigated"] == 6
    assert con["environment_1_best_iae"] == pytest.approx(0.70)
    assert con["environment_1_average_iae"] == pytest.approx(np.mean(ok))
    assert con["environment_1_std_iae"] == pytest.approx(np.std(ok, ddof=1))
    assert con["environment_1_best_axes_iae"] == pytest.approx(3 * 0.70)
    assert con["environment_1_average_axes_iae"] == pytest.approx(3 * np.mean(ok))
    t1 = table_markdown(rows, 1, ENVS)
    assert (
        "**Navigation case study: Environment-I**" in t1 and "**Navigation case study: Environment-II**" in t1
    )
    # the path IAE's best / average / std. dev., the count, the axes IAE's best / average, the paper's
    assert (
        "| DyHS-HASBA-Con | 5 | 5 | 0.7000 | 0.7260 | 0.0207 | 5/6 | 2.1000 | 2.1780 | 0.5761 | 1.0522 | 0.3984 |"
        in t1
    )
    t2 = table_markdown(rows, 2, ENVS)
    assert "Best Env.-I (path / axes) | reached | Best Env.-II (path / axes) | reached |" in t2
    assert "| 0.5000 / 1.5000 | 6/6 | 0.5000 / 1.5000 | 6/6 | 5 | 5 | 1.0176 | 0.6356 | 0.5551 |" in t2
    header = table_csv(rows, 1).splitlines()[0].split(",")
    assert {"environment_2_best_iae", "paper_environment_2_std_iae", "environment_1_outcomes"} <= set(header)
    st = campaign_statistics_markdown(recs, names, ENVS)
    assert st.count("Friedman test") == 3 and "Environment-II (environment_2" in st
    # a failed run counts as worse than any run that reached the goal
    pw = pairwise_wilcoxon(recs, names, "env:environment_1")
    assert pw[0]["better"] == "DyHSBA" and pw[0]["runs"] == 6
    every_fail = [dict(r, environments={"environment_1": {"success": False, "iae": 1.0}}) for r in recs]
    f = friedman_test(every_fail, names + names[:0], "env:environment_1")
    assert f["runs"] == 6 and np.isnan(f["p"])  # two configurations: no Friedman test, no crash
    three = every_fail + [dict(r, configuration="X") for r in every_fail if r["configuration"] == "DyHSBA"]
    f3 = friedman_test(three, names + ["X"], "env:environment_1")
    assert np.isnan(f3["p"]) and f3["mean_ranks"]["X"] == pytest.approx(2.0)  # all tied, nothing to test


def test_reduced_navigation_table2_end_to_end(tmp_path):
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "harmonav.cli.main",
        "reproduce",
        "table2",
        "--protocol",
        "navigation",
        "--configurations",
        "DyHS-HASBA-Pref",
        "PSOBA-V",
        "--runs",
        "2",
        "--iterations",
        "6",
        "--out",
        str(out),
        "--no-plots",
        "--ship",
        str(tmp_path / "ship"),
    ]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert "navigation protocol" in res.stdout and "dt = 0.1 s, references at 0.15 m/s" in res.stdout
    assert "navigation evaluation" in res.stdout and "4 runs navigated" in res.stdout
    md = (out / "table2.md").read_text()
    assert "Best Env.-I" in md and "| PSOBA-V |" in md
    assert "Environment-I (environment_1" in (out / "statistics.md").read_text()
    shipped = ControllerPair.load(str(tmp_path / "ship" / "dyhs-pref-fixed.json"))
    assert json.loads(shipped.metadata_json)["sampling_time"] == 0.1
    res = subprocess.run(cmd + ["--resume"], capture_output=True, text=True, check=True)
    assert "0 runs designed" in res.stdout and "0 runs navigated" in res.stdout


def claims_records(pref=0.5, psoba_v_best=False):
    """Ten runs of every configuration: DyHS at 1.0, PSO at 2.0, GA at 3.0 (+ a little per run),
    DyHS-HASBA-Pref at `pref` (None: 1.6 and 0.6 by turns), variable designs with 3 x 3 MFs (9 rules); with `psoba_v_best`,
    PSOBA-V best (0.5) and DyHS-HASBA-Con-V second (0.6) among the variable designs."""
    base = {"DyHS": 1.0, "PSO": 2.0, "GA": 3.0}
    recs = []
    for c in CONFIGURATIONS:
        for run in range(10):
            iae = base[c.optimizer] + 0.01 * run * (1 + 0.1 * len(c.name))
            if c.name == "DyHS-HASBA-Pref":  # pref None: half the runs better than the rest, half worse
                iae = 1.1 + 0.5 * (-1) ** run if pref is None else pref + 0.001 * run
            if psoba_v_best and c.name in ("PSOBA-V", "DyHS-HASBA-Con-V"):
                iae = (0.5 if c.name == "PSOBA-V" else 0.6) + 0.001 * run
            mfs = [3, 3] if c.structure == "variable" else [5, 5]
            recs.append(run_record(c.name, run, iae, mf_counts_x=mfs, mf_counts_y=mfs))
    return recs


def test_claims_verdicts_effects_and_holm():
    claims = {c["claim"]: c for c in evaluate_claims(claims_records())}
    assert [c[0] for c in CLAIMS] == list(claims)
    fixed = claims["fixed_pref_best"]
    assert fixed["verdict"] == "supported" and len(fixed["comparisons"]) == 8
    row = fixed["comparisons"][0]
    # ten runs all one way: the exact two-sided Wilcoxon p is 2 / 2^10, Holm over 8 comparisons
    assert row["p"] == pytest.approx(2 / 1024) and row["r"] == -1.0 and row["effect"] < 0
    assert max(r["p_holm"] for r in fixed["comparisons"]) == pytest.approx(8 * 2 / 1024)
    assert claims["dyhs_beats_pso_ga"]["verdict"] == "supported"
    assert len(claims["dyhs_beats_pso_ga"]["comparisons"]) == 12
    assert claims["variable_fewer_rules"]["verdict"] == "supported"
    assert claims["variable_fewer_rules"]["comparisons"][0]["median_a"] == 9.0
    # PSOBA-V significantly worse than the DyHS variable designs: against the claim
    assert claims["variable_psoba_best_con_second"]["verdict"] == "contradicted"
    variable = {c["claim"]: c for c in evaluate_claims(claims_records(psoba_v_best=True))}
    assert variable["variable_psoba_best_con_second"]["verdict"] == "supported"
    assert len(variable["variable_psoba_best_con_second"]["comparisons"]) == 8 + 7
    # a Pref no better than the rest is not reproduced; one significantly worse contradicts the claim
    assert evaluate_claims(claims_records(pref=None))[0]["verdict"] == "not reproduced"
    assert evaluate_claims(claims_records(pref=9.0))[0]["verdict"] == "contradicted"
    # the report: a verdict per budget and where it changes, and one CSV row per comparison
    md = claims_markdown(
        {
            "equal iterations": evaluate_claims(claims_records()),
            "equal evaluations": evaluate_claims(claims_records(pref=9.0)),
        }
    )
    assert "| fixed structure: HASBA-Pref best | sect. 4.4, Table 2 | supported | contradicted | yes |" in md
    rows = list(csv.DictReader(io.StringIO(claims_csv({"equal iterations": list(claims.values())}))))
    assert len(rows) == sum(len(c["comparisons"]) for c in claims.values())
    assert {r["budget"] for r in rows} == {"equal iterations"}
