"""Every file the project reads goes through one JSON reader (harmonav/json.hpp): depth
limited, duplicate keys refused, integers range-checked, unknown keys refused, errors
naming the file, the field and a short value. Metadata is checked when it is set, and the
adapted theta travels with the controller through save, pickle, copy and ==."""

from __future__ import annotations

import copy
import json
import math
import pickle

import numpy as np
import pytest

from harmonav import ConfigError, nav, vision
from harmonav.control import AdaptiveFuzzyController, ControllerPair


@pytest.fixture
def golden(data_dir) -> str:
    return (data_dir / "golden_controller.json").read_text()


def _deep(levels: int) -> str:
    return '{"a":' * levels + "1" + "}" * levels


def _with(text: str, **fields) -> str:
    obj = json.loads(text)
    obj.update(fields)
    return json.dumps(obj)


def test_a_deeply_nested_metadata_is_refused_with_a_short_message(golden, tmp_path):
    text = golden.replace('"metadata": {', '"metadata": {"deep": ' + _deep(100_000) + ",", 1)
    path = tmp_path / "deep.json"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        AdaptiveFuzzyController.load(str(path))
    assert "nested deeper than 64 levels" in str(err.value)
    assert err.value.source == str(path)
    assert len(str(err.value)) < 300


def test_a_deeply_nested_world_is_refused(tmp_path):
    text = '{"format": "harmonav.world", "version": 1, "start": [0, 0], "goal": [1, 1], "obstacles": '
    text += "[" * 100_000 + "]" * 100_000 + "}"
    with pytest.raises(ConfigError, match="nested deeper"):
        nav.world_from_json(text, "w.json")


def test_duplicate_keys_are_refused(golden):
    text = golden.replace('"format"', '"name": "first", "name": "second", "format"', 1)
    with pytest.raises(ConfigError, match='duplicate key "name"'):
        AdaptiveFuzzyController.from_json(text)


@pytest.mark.parametrize("value", [4294967297, 2**63, 2**64 + 1, -(2**63) - 1, 1e300])
def test_a_version_does_not_wrap_at_2_32(golden, value):
    with pytest.raises(ConfigError) as err:
        AdaptiveFuzzyController.from_json(_with(golden, version=value), source="c.json")
    assert err.value.field == "version"
    assert err.value.source == "c.json"


def test_order_and_derivative_do_not_wrap(golden):
    obj = json.loads(golden)
    with pytest.raises(ConfigError) as err:
        AdaptiveFuzzyController.from_json(_with(golden, order=4294967297))
    assert err.value.field == "order"
    obj["inputs"][0]["derivative"] = 4294967296
    with pytest.raises(ConfigError) as err:
        AdaptiveFuzzyController.from_json(json.dumps(obj))
    assert err.value.field == "inputs[0].derivative"


def test_a_camera_width_does_not_wrap():
    cam = json.loads(nav.default_camera().to_json())
    cam["width"] = 2**32 + 320
    with pytest.raises(ConfigError) as err:
        vision.camera_from_json(json.dumps(cam), "cam.json")
    assert err.value.field == "width"
    assert "4294967616" in str(err.value)


def test_unknown_keys_are_refused_in_every_reader(golden):
    with pytest.raises(ConfigError, match="unknown key"):
        AdaptiveFuzzyController.from_json(_with(golden, singeltons=[1]))
    cam = json.loads(nav.default_camera().to_json())
    cam["tlit"] = 0.1
    with pytest.raises(ConfigError, match="unknown key"):
        vision.camera_from_json(json.dumps(cam))
    world = json.loads(nav.world_to_json(nav.example_world("environment_1")))
    world["gaol"] = [1, 1]
    with pytest.raises(ConfigError, match="unknown key") as err:
        nav.world_from_json(json.dumps(world))
    assert err.value.field == "gaol"


def test_a_huge_value_is_not_dumped_into_the_message():
    cam = json.loads(nav.default_camera().to_json())
    cam["height"] = "x" * 1_000_000
    with pytest.raises(ConfigError) as err:
        vision.camera_from_json(json.dumps(cam))
    assert len(str(err.value)) < 200


def test_a_negative_reference_path_length_is_refused():
    world = json.loads(nav.world_to_json(nav.example_world("environment_1")))
    world["reference_path_length"] = -3.0
    with pytest.raises(ConfigError) as err:
        nav.world_from_json(json.dumps(world))
    assert err.value.field == "reference_path_length"


def test_metadata_is_checked_when_set(golden):
    c = AdaptiveFuzzyController.from_json(golden)
    for bad in ["{bad", "[1, 2]", '{"a": 1, "a": 2}', "", _deep(100)]:
        with pytest.raises(ConfigError) as err:
            c.metadata_json = bad
        assert err.value.field == "metadata"
    with pytest.raises(ConfigError) as err:
        ControllerPair(x=c, y=c, metadata_json="{bad")
    assert err.value.field == "metadata_json"
    c.metadata_json = '{"b": 1, "a": [2]}'
    assert json.loads(c.metadata_json) == {"a": [2], "b": 1}
    pickle.loads(pickle.dumps(c))  # what was accepted can be saved and pickled


def _adapted(golden: str) -> AdaptiveFuzzyController:
    c = AdaptiveFuzzyController.from_json(golden)
    for _ in range(5):
        c.step(np.zeros(c.order), np.ones(c.order + 1), 0.1)
    return c


def test_the_adapted_theta_is_saved_pickled_copied_and_compared(golden, tmp_path):
    fresh = AdaptiveFuzzyController.from_json(golden)
    c = _adapted(golden)
    assert not np.array_equal(c.theta, fresh.theta)
    assert c != fresh  # == sees theta
    path = tmp_path / "adapted.json"
    c.save(str(path))
    for other in (AdaptiveFuzzyController.load(str(path)), pickle.loads(pickle.dumps(c)), copy.deepcopy(c)):
        np.testing.assert_array_equal(other.theta, c.theta)
        np.testing.assert_array_equal(other.fuzzy.singletons, fresh.fuzzy.singletons)
        assert other == c
    assert "theta" in json.loads(path.read_text())
    c.reset()
    assert c == fresh
    assert "theta" not in json.loads(c.to_json())


def test_config_errors_raised_from_python_carry_a_field():
    err = ConfigError("runs", "must be >= 1, got 0", source="campaign.jsonl")
    assert (err.field, err.message, err.source) == ("runs", "must be >= 1, got 0", "campaign.jsonl")
    assert str(err) == "campaign.jsonl: runs: must be >= 1, got 0"
    assert ConfigError("inputs[0].gain: must be > 0").field == "inputs[0].gain"
    assert ConfigError("no field here, just text").field == ""
    back = pickle.loads(pickle.dumps(err))  # across processes (campaign workers)
    assert (back.field, back.source, str(back)) == (err.field, err.source, str(err))
    assert isinstance(err, ValueError)


def test_the_python_reader_has_the_same_rules(tmp_path):
    from harmonav import _json

    assert _json.JSON_MAX_DEPTH == 64
    assert _json.loads('{"a": [1, {"b": "[[[["}]}') == {"a": [1, {"b": "[[[["}]}
    with pytest.raises(ConfigError, match="nested deeper"):
        _json.loads("[" * 100_000 + "]" * 100_000, source="x.json")
    _json.loads("[" * 64 + "]" * 64)
    with pytest.raises(ConfigError, match='duplicate key "a"') as err:
        _json.loads('{"a": 1, "b": {"a": 2, "a": 3}}', source="r.json")
    assert err.value.source == "r.json"
    with pytest.raises(ConfigError, match="NaN is not a JSON number"):
        _json.loads('{"a": NaN}')
    assert math.isnan(_json.loads('{"a": NaN}', allow_nan=True)["a"])
    with pytest.raises(ConfigError, match="malformed JSON") as err:
        path = tmp_path / "torn.json"
        path.write_text('{"a": ')
        _json.load(path)
    assert err.value.source == str(path)
    with pytest.raises(ConfigError, match="cannot read"):
        _json.load(tmp_path / "missing.json")
    assert _json.require_int(3.0, "n", 0, 5) == 3
    for bad in (True, 2.5, 2**64, "3", None):
        with pytest.raises(ConfigError) as err:
            _json.require_int(bad, "n", 0, 2**63 - 1)
        assert err.value.field == "n"


def test_the_reference_manifest_goes_through_the_reader(tmp_path):
    from harmonav.references import load_reference_set

    (tmp_path / "references.json").write_text('{"format": "harmonav.reference_set", "format": "x"}')
    with pytest.raises(ConfigError, match="duplicate key") as err:
        load_reference_set(str(tmp_path))
    assert err.value.source == str(tmp_path / "references.json")


def test_messages_stay_valid_text_when_a_value_is_cut(tmp_path):
    # found by the fuzzer: a preview cut inside a UTF-8 character made the error itself fail
    with pytest.raises(ConfigError) as err:
        vision.camera_from_json('{"format": "harmonav.camera", "version": 1, "model": "' + "é" * 50 + '"}')
    assert "éé" in str(err.value)
    with pytest.raises(ConfigError) as err:
        nav.world_from_json('{"start": [0, 0], "goal": [1, 1], "' + "ü" * 40 + '": 1}')
    assert "ü" in err.value.field


def test_a_reference_csv_that_is_not_text_is_a_clear_error(tmp_path):
    from harmonav.references import load_reference_pair_csv

    bad = tmp_path / "ref.csv"
    bad.write_bytes(b"t,x,y\n0,0,\xaa1\n")
    with pytest.raises(ConfigError, match="not UTF-8") as err:
        load_reference_pair_csv(bad)
    assert err.value.source == str(bad)
