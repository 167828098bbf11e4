"""harmonav.design from Python: encoding, strategies, references, designed and shipped pairs, the CLI."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

import harmonav
from harmonav import design, optim
from harmonav.control import ControllerPair


def small_protocol(**kw):
    return design.Protocol(iterations=15, training_seeds=(1, 2), test_seeds=(7,), **kw)


def test_configurations_are_the_papers_18():
    names = [c.name for c in design.CONFIGURATIONS]
    assert len(names) == 18 and len(set(names)) == 18
    assert names[:3] == ["DyHSBA", "DyHS-HASBA-Con", "DyHS-HASBA-Pref"]
    assert "GA-HASBA-Pref-V" in names
    assert design.configuration("dyhs-pref-variable").name == "DyHS-HASBA-Pref-V"
    with pytest.raises(harmonav.ConfigError):
        design.configuration("nope")


def test_variable_flags_and_inactive_singletons():
    base = design.axis_base_controller()
    enc = design.HarmonyEncoding(
        inputs=base.inputs, params=design.EncodingParams(structure=design.Structure.variable)
    )
    rng = np.random.default_rng(1)
    b = enc.bounds
    z = rng.uniform(b.lower, b.upper)
    z[:8] = [1, 1, 0, 0, 0, 0, 0, 1]
    system = enc.decode(z)
    assert enc.mf_counts(z) == [4, 3]
    assert system.active_rule_count == 12
    z2 = z.copy()
    for rule in range(enc.rule_count):
        if not system.rule_active(rule):
            z2[enc.theta_offset + rule] = 0.77
    x = rng.uniform(-0.3, 0.3, size=(200, 2))
    np.testing.assert_array_equal(system.evaluate_many(x), enc.decode(z2).evaluate_many(x))


def test_strategies_from_python():
    p = small_protocol(nu_x=0.3)
    paths = p.training_paths()
    problems = {
        s: design.protocol.design_problem(design.Configuration("DyHS", s, "fixed"), "x", p, paths)
        for s in ("ba", "con", "pref")
    }
    enc = problems["ba"].encoding
    rng = np.random.default_rng(3)
    X = rng.uniform(enc.bounds.lower, enc.bounds.upper, size=(12, enc.dimension))
    cb, Xb, nb = problems["ba"].evaluate(X)
    cc, Xc, nc = problems["con"].evaluate(X)
    cp, Xp, npref = problems["pref"].evaluate(X)
    assert (nb, nc, npref) == (12, 12, 24)
    np.testing.assert_array_equal(Xb, X)  # BA never adapts
    assert np.all(
        np.any(Xc[:, enc.theta_offset :] != X[:, enc.theta_offset :], axis=1)
    )  # Con writes theta back
    np.testing.assert_array_equal(cp, np.minimum(cb, cc))  # Pref: the better of the two
    for i in range(12):
        np.testing.assert_array_equal(Xp[i], Xc[i] if cc[i] < cb[i] else X[i])


def test_equal_evaluation_budget_halves_the_improvisations_of_pref_only():
    p = dataclasses.replace(small_protocol(), iterations=8)
    paths = p.training_paths()[:1]
    ev = dataclasses.replace(p, budget="evaluations")
    used = {}
    for proto, label in ((p, "iterations"), (ev, "evaluations")):
        for strategy in ("ba", "pref"):
            r = design.design_axis(design.Configuration("DyHS", strategy, "fixed"), "x", proto, paths=paths)
            used[label, strategy] = r.optimization.evaluations
    # HASBA-Pref simulates every candidate twice: at equal iterations it spends about twice BA's budget,
    # at equal evaluations the same but for the initial memory's second evaluation (HMS)
    assert used["iterations", "ba"] == p.size * (8 + 1) and used["iterations", "pref"] == 2 * p.size * (8 + 1)
    assert used["evaluations", "ba"] == used["iterations", "ba"]
    assert used["evaluations", "pref"] == 2 * p.size * (4 + 1) == used["evaluations", "ba"] + p.size
    with pytest.raises(harmonav.ConfigError, match="budget"):
        dataclasses.replace(p, budget="seconds")


def test_design_pair_is_deterministic_and_saves(tmp_path):
    p = small_protocol()
    a = design.design_pair("PSO-HASBA-Con-V", p, seed=4)
    b = design.design_pair("PSO-HASBA-Con-V", p, seed=4)
    assert a.pair.x.to_json() == b.pair.x.to_json()
    meta = json.loads(a.pair.metadata_json)
    assert meta["configuration"] == "PSO-HASBA-Con-V" and meta["seed"] == 4
    assert meta["protocol"]["iterations"] == 15
    assert (
        a.pair.x.adaptation.enabled and a.pair.x.adaptation.gain == 0.01 and a.pair.y.adaptation.gain == 0.1
    )
    f = tmp_path / "pair.json"
    a.pair.save(str(f))
    again = ControllerPair.load(str(f))
    assert again.x == a.pair.x
    ev = design.evaluate_pair(again, p.test_paths())
    assert np.isfinite(ev["iae"]) and ev["iae"] > 0
    # the design beats an untrained controller by far
    untrained = ControllerPair(x=design.axis_base_controller(), y=design.axis_base_controller())
    assert ev["iae"] < 0.5 * design.evaluate_pair(untrained, p.test_paths())["iae"]


def test_state_feedback_reading_is_available():
    p = small_protocol(inputs="state")
    d = design.design_pair("DyHSBA", p, seed=1)
    assert [s.signal.name for s in d.pair.x.inputs] == ["state"]
    assert np.isfinite(d.x.cost)


def test_reference_pair_csv_round_trip_and_errors(tmp_path):
    path = design.generate_training_path(design.TrainingPathParams(segments=4), seed=3)
    f = tmp_path / "ref.csv"
    design.save_reference_pair_csv(f, path)
    back = design.load_reference_pair_csv(f)
    np.testing.assert_array_equal(back.x, path.x)
    np.testing.assert_array_equal(back.vy, path.vy)
    assert back.x0 == path.x0
    g = tmp_path / "plain.csv"
    t = np.arange(30.0)
    g.write_text("\n".join(f"{ti},{0.1 * ti},{np.sin(0.1 * ti)}" for ti in t))
    plain = design.load_reference_pair_csv(g)
    assert plain.x0 == 0.0
    np.testing.assert_allclose(plain.vx[5:-5], 0.1, rtol=1e-6)
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x,y\n0,0,0\n0,1,1\n")
    with pytest.raises(harmonav.ConfigError, match="strictly increasing"):
        design.load_reference_pair_csv(bad)
    bad.write_text("t,x\n0,0\n1,1\n")
    with pytest.raises(harmonav.ConfigError, match="column 'y'"):
        design.load_reference_pair_csv(bad)
    bad.write_text("0,0,0\n1,nan,1\n")
    with pytest.raises(harmonav.ConfigError, match="row 2"):
        design.load_reference_pair_csv(bad)


def test_shipped_controllers_for_every_configuration():
    shipped = design.shipped_configurations()
    assert [c.name for c in shipped] == [c.name for c in design.CONFIGURATIONS]
    for c in shipped:
        pair = design.shipped_controllers(c)
        meta = json.loads(pair.metadata_json)
        assert meta["configuration"] == c.name
        assert meta["protocol"]["iterations"] == 200
        assert pair.x.adaptation.gain == 0.01 and pair.y.adaptation.gain == 0.1
        assert meta["sampling_time"] == meta["protocol"]["dt"]
    best = design.shipped_controllers()
    own = design.Protocol.from_dict(json.loads(best.metadata_json)["protocol"])
    assert own == design.Protocol.navigation()  # the shipped pairs are designed for navigation
    iae = design.evaluate_pair(best, own.test_paths(), own.dt)["iae"]
    assert iae < 0.5
    # at the paper's sampling time and speed the same pair tracks far worse: dt must match the design's
    paper = design.Protocol()
    assert design.evaluate_pair(best, paper.test_paths(), paper.dt)["iae"] > 10 * iae
    with pytest.raises(harmonav.ConfigError):
        design.shipped_controllers("nope")


def test_cli_design_writes_a_pair(tmp_path):
    out = tmp_path / "c.json"
    ref = tmp_path / "train.csv"
    design.save_reference_pair_csv(ref, design.generate_training_path(seed=9))
    cmd = [
        sys.executable,
        "-m",
        "harmonav.cli.main",
        "design",
        "--configuration",
        "GA-HASBA-Pref",
        "--iterations",
        "10",
        "--training-csv",
        str(ref),
        "--test-seeds",
        "5",
        "--out",
        str(out),
        "--seed",
        "2",
    ]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert "test IAE" in res.stdout
    pair = ControllerPair.load(str(out))
    meta = json.loads(pair.metadata_json)
    assert meta["configuration"] == "GA-HASBA-Pref" and meta["seed"] == 2 and np.isfinite(meta["test_iae"])
    bad = subprocess.run(cmd[:4] + ["--configuration", "XX"], capture_output=True, text=True)
    assert bad.returncode == 2 and "configuration" in bad.stderr


def test_optim_and_design_work_together_from_python():
    # any optimiser on the C++ design problem, with threads
    p = small_protocol()
    prob = design.protocol.design_problem(
        design.Configuration("DyHS", "pref", "fixed"), "y", p, p.training_paths()
    )
    r1 = optim.IHS(iterations=100).minimize(prob, seed=1, threads=2)
    r2 = optim.IHS(iterations=100).minimize(prob, seed=1, threads=1)
    np.testing.assert_array_equal(r1.best_x, r2.best_x)
    assert r1.evaluations == 2 * r1.candidates  # Pref: two evaluations per candidate


def test_the_protocols_defaults_are_the_cpp_structs():
    """Protocol restates no default C++ holds: each comes from the struct that owns it."""
    from harmonav import nav
    from harmonav._core.design import AxisControllerParams

    p = design.Protocol()
    paper = optim.DyHSParams.paper()
    x, y = design.paper_axis_params("x"), design.paper_axis_params("y")
    assert (p.size, p.iterations) == (paper.memory_size, paper.iterations) == (10, 200)
    assert (p.nu_x, p.nu_y) == (x.adaptation_gain, y.adaptation_gain) == (0.01, 0.1)  # sect. 4.4
    axis = AxisControllerParams()
    assert (p.inputs, p.pole, p.supervisory, p.v_bar) == (
        axis.inputs.name,
        axis.pole,
        axis.supervisory,
        axis.v_bar,
    )
    assert p.max_inner_mfs == design.EncodingParams().max_inner_mfs
    assert p.dt == design.TrainingPathParams().dt
    # the axis settings differ from a default-built struct in the name and the gain alone
    for params, name in ((x, "x"), (y, "y")):
        assert params.replace(name="axis", adaptation_gain=axis.adaptation_gain) == axis
        assert params.name == name
    # and the navigation's preset pair is built from them
    pair = nav.default_controllers()
    assert (pair.x.adaptation.gain, pair.y.adaptation.gain) == (p.nu_x, p.nu_y)
    with pytest.raises(harmonav.ConfigError, match="axis: expected x or y, got 'z'"):
        design.paper_axis_params("z")
