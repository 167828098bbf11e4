"""Fuzz target: every loader harmonav has, fed arbitrary bytes. The first byte picks the
loader; a loader may refuse its input only with ConfigError (a ValueError naming the
field), never with a crash, a hang, another exception or unbounded memory.

Run by tests/python/test_fuzz.py within a time budget; by hand:
    python tests/fuzz/fuzz_loaders.py -max_total_time=60 /tmp/corpus tests/fuzz/corpus/loaders
"""

from __future__ import annotations

import os
import sys
import tempfile

import atheris

with atheris.instrument_imports(include=["harmonav"]):
    from harmonav import ConfigError, _json, control, nav, specs, vision
    from harmonav.experiments.campaign import ResultsFile
    from harmonav.references import load_reference_pair_csv

_TMP = tempfile.mkdtemp(prefix="harmonav-fuzz-")


def _file(data: bytes, name: str) -> str:
    path = os.path.join(_TMP, name)
    with open(path, "wb") as fh:
        fh.write(data)
    return path


def _text(data: bytes) -> str:
    return data.decode("utf-8", "replace")


LOADERS = [
    lambda d: control.AdaptiveFuzzyController.from_json(_text(d), source="c.json"),
    lambda d: control.ControllerPair.from_json(_text(d)),
    lambda d: control.AdaptiveFuzzyController.load(_file(d, "c.json")),
    lambda d: control.ControllerPair.load(_file(d, "pair.json")),
    lambda d: nav.world_from_json(_text(d), "w.json"),
    lambda d: nav.load_world(_file(d, "w.json")),
    lambda d: vision.camera_from_json(_text(d), "cam.json"),
    lambda d: vision.load_camera(_file(d, "cam.json")),
    lambda d: _json.loads(d, source="x.json", allow_nan=bool(d[:1] == b"N")),
    lambda d: ResultsFile(_file(d, "results.jsonl")).load(),
    lambda d: load_reference_pair_csv(_file(d, "ref.csv")),
    lambda d: specs.parse_plant(_text(d)),
    lambda d: specs.parse_reference(_text(d)),
]


def test_one_input(data: bytes) -> None:
    if not data:
        return
    loader = LOADERS[data[0] % len(LOADERS)]
    try:
        loader(data[1:])
    except ConfigError:
        pass  # a clear refusal is the expected answer to most inputs


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
