"""MATLAB .fis files in: TSSystem.from_fis, round trips with to_fis, controller files
that take their fuzzy system from a .fis."""

from __future__ import annotations

import json

import jsonschema
import numpy as np
import pytest
from conftest import ROOT

from harmonav import ConfigError
from harmonav.control import AdaptiveFuzzyController, ControllerPair
from harmonav.design import shipped_path
from harmonav.fuzzy import MembershipFunction, Partition, TSSystem

TIPPER = """% a MATLAB-style zero-order Sugeno file
[System]
Name='tipper'
Type='sugeno'
Version=2.0
NumInputs=1
NumOutputs=1
NumRules=3
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='service'
Range=[-10 10]
NumMFs=3
MF1='poor':'trimf',[-10 -10 0]
MF2='good':'trimf',[-10 0 10]
MF3='excellent':'trimf',[0 10 10]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=3
MF1='cheap':'constant',[5]
MF2='average':'constant',[15]
MF3='generous':'linear',[0 25]

[Rules]
1, 1 (1) : 1
2, 2 (1) : 1
3, 3 (1) : 1
"""


def _systems():
    yield TSSystem(
        inputs=[
            Partition.triangular(inner_peaks=[-0.6, 0.1, 0.5], inner_flags=[1, 0, 1]),
            Partition.triangular(inner_peaks=[-0.3, 0.0, 0.7], inner_flags=[0.9, 0.6, 0.1]),
        ],
        singletons=np.sin(np.arange(25.0)),
        input_gains=np.array([0.8, 2.0]),
        output_gain=1.5,
    )
    yield TSSystem(
        inputs=[
            Partition.from_functions(
                functions=[
                    MembershipFunction.gaussian(center=-0.4, sigma=0.3),
                    MembershipFunction.sigmoid(slope=4.0, center=0.2),
                    MembershipFunction.triangle(a=-1.0, b=0.0, c=1.0),
                ]
            )
        ],
        singletons=np.array([-1.0, 0.5, 2.0]),
        input_gains=np.array([1.3]),
        output_gain=0.7,
    )
    yield ControllerPair.load(str(shipped_path("DyHS-HASBA-Pref"))).x.fuzzy


def test_round_trip_evaluates_the_same_inside_and_beyond_the_range():
    rng = np.random.default_rng(11)
    for system in _systems():
        back = TSSystem.from_fis(system.to_fis(name="rt"))
        assert back.input_count == system.input_count
        assert back.active_rule_count == system.active_rule_count
        x = rng.uniform(-3, 3, size=(400, system.input_count))
        np.testing.assert_allclose(back.evaluate_many(x), system.evaluate_many(x), rtol=0, atol=1e-12)


def test_from_fis_takes_a_path_a_pathlike_or_text(tmp_path):
    path = tmp_path / "tipper.fis"
    path.write_text(TIPPER)
    for source in (str(path), path, TIPPER):
        s = TSSystem.from_fis(source)
        assert s.inputs[0].is_triangular and s.input_gains[0] == pytest.approx(0.1)
        assert s.evaluate(np.array([-10.0])) == pytest.approx(5.0)
        assert s.evaluate(np.array([-5.0])) == pytest.approx(10.0)
        assert s.evaluate(np.array([10.0])) == pytest.approx(25.0)
        assert s.evaluate(np.array([40.0])) == pytest.approx(25.0)  # saturates beyond the range
    with pytest.raises(ConfigError, match="no_such.fis"):
        TSSystem.from_fis(str(tmp_path / "no_such.fis"))


@pytest.mark.parametrize(
    ("old", "new", "needle"),
    [
        ("Type='sugeno'", "Type='mamdani'", r"\[System\]\.Type: 'mamdani' cannot be represented"),
        ("'linear',[0 25]", "'linear',[2 25]", r"\[Output1\]\.MF3: 'generous' is a first-order"),
        (
            "MF2='good':'trimf',[-10 0 10]",
            "MF2='good':'gbellmf',[2 4 0]",
            r"\[Input1\]\.MF2: 'good'.*gbellmf",
        ),
        ("3, 3 (1) : 1", "3, 3 (0.5) : 1", r"\[Rules\]: '3, 3 \(0.5\) : 1': weight 0.5.*\(line 34\)"),
        ("3, 3 (1) : 1\n", "", r"no rule for service is 'excellent'"),
    ],
)
def test_errors_name_what_cannot_be_represented(old, new, needle, tmp_path):
    assert old in TIPPER
    path = tmp_path / "bad.fis"
    path.write_text(TIPPER.replace(old, new))
    with pytest.raises(ConfigError, match=needle) as info:
        TSSystem.from_fis(path)
    assert info.value.source == str(path)


def _fis_controller(tmp_path, pair_x):
    """A controller file taking its fuzzy system from a .fis beside it."""
    (tmp_path / "fuzzy").mkdir(exist_ok=True)
    (tmp_path / "fuzzy" / "x.fis").write_text(pair_x.fuzzy.to_fis(name="x", input_names=["e", "r_dot"]))
    body = json.loads(pair_x.to_json())
    for key in ("singletons", "output_gain"):
        del body[key]
    body["fis"] = "fuzzy/x.fis"
    body["inputs"] = [{"signal": i["signal"], "derivative": i["derivative"]} for i in body["inputs"]]
    path = tmp_path / "x_from_fis.json"
    path.write_text(json.dumps(body, indent=2))
    return path, body


def test_controller_file_takes_its_fuzzy_system_from_a_fis(tmp_path):
    pair = ControllerPair.load(str(shipped_path("DyHS-HASBA-Pref")))
    path, body = _fis_controller(tmp_path, pair.x)
    schema = json.loads((ROOT / "docs" / "controller.schema.json").read_text())
    jsonschema.validate(body, schema)
    c = AdaptiveFuzzyController.load(str(path))
    assert c.inputs == pair.x.inputs
    x = np.random.default_rng(2).uniform(-2, 2, size=(300, c.fuzzy.input_count))
    np.testing.assert_allclose(c.fuzzy.evaluate_many(x), pair.x.fuzzy.evaluate_many(x), atol=1e-12)
    # saved back, it is an ordinary controller file holding the system itself
    c.save(str(tmp_path / "saved.json"))
    saved = json.loads((tmp_path / "saved.json").read_text())
    assert "fis" not in saved and len(saved["singletons"]) == c.fuzzy.rule_count
    jsonschema.validate(saved, schema)
    # a pair file whose x takes its system from the same .fis
    pair_body = json.loads(pair.to_json())
    pair_body["x"] = {k: v for k, v in body.items() if k not in ("format", "version")}
    (tmp_path / "pair.json").write_text(json.dumps(pair_body))
    jsonschema.validate(pair_body, schema)
    loaded = ControllerPair.load(str(tmp_path / "pair.json"))
    np.testing.assert_allclose(loaded.x.fuzzy.evaluate_many(x), pair.x.fuzzy.evaluate_many(x), atol=1e-12)


def test_controller_file_with_fis_refuses_what_the_fis_defines(tmp_path):
    pair = ControllerPair.load(str(shipped_path("DyHS-HASBA-Pref")))
    path, body = _fis_controller(tmp_path, pair.x)
    schema = json.loads((ROOT / "docs" / "controller.schema.json").read_text())
    for change, needle, schema_refuses in (
        (lambda b: b.__setitem__("singletons", [0.0]), "singletons: comes from the .fis", True),
        (lambda b: b["inputs"][0].__setitem__("gain", 2.0), r"inputs\[0\]\.gain: unknown key", True),
        (lambda b: b["inputs"].pop(), "has 1 entries but the .fis file has 2 inputs", False),
        (lambda b: b.__setitem__("fis", "fuzzy/missing.fis"), r"fis '.*fuzzy/missing.fis'", False),
    ):
        bad = json.loads(json.dumps(body))
        change(bad)
        path.write_text(json.dumps(bad))
        with pytest.raises(ConfigError, match=needle):
            AdaptiveFuzzyController.load(str(path))
        if schema_refuses:
            with pytest.raises(jsonschema.ValidationError):
                jsonschema.validate(bad, schema)
    # a broken .fis names the controller file, the .fis and the .fis's own field
    (tmp_path / "fuzzy" / "x.fis").write_text(TIPPER.replace("Type='sugeno'", "Type='mamdani'"))
    path.write_text(json.dumps(body))
    with pytest.raises(ConfigError, match=r"fis '.*x.fis' \[System\]\.Type: 'mamdani'") as info:
        AdaptiveFuzzyController.load(str(path))
    assert info.value.source == str(path)
