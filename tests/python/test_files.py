"""Result files are written whole or not at all."""

from __future__ import annotations

import json
import math
import os

import pytest

from harmonav._files import finite_or_none, write_json_atomic, write_text_atomic


def test_a_failed_write_leaves_the_old_file_and_no_debris(tmp_path, monkeypatch):
    path = tmp_path / "summary.json"
    write_json_atomic(path, {"iae": 0.5})
    with pytest.raises(TypeError):
        write_json_atomic(path, {"iae": object()})  # not JSON
    assert json.loads(path.read_text()) == {"iae": 0.5}

    def failing_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", failing_replace)  # fails after the new text was written
    with pytest.raises(OSError, match="disk full"):
        write_json_atomic(path, {"iae": 0.7})
    assert json.loads(path.read_text()) == {"iae": 0.5}
    assert [p.name for p in tmp_path.iterdir()] == ["summary.json"]


def test_non_finite_numbers_become_null_at_any_depth(tmp_path):
    data = {"a": math.nan, "b": [1.0, math.inf, {"c": -math.inf}], "d": "x", "e": 2}
    assert finite_or_none(data) == {"a": None, "b": [1.0, None, {"c": None}], "d": "x", "e": 2}
    write_json_atomic(tmp_path / "s.json", data)
    assert json.loads((tmp_path / "s.json").read_text())["b"][1] is None


def test_text_replaces_the_file_in_one_step(tmp_path):
    path = tmp_path / "table.md"
    path.write_text("old")
    write_text_atomic(path, "new\n")
    assert path.read_text() == "new\n"
    plain = tmp_path / "plain.md"
    plain.write_text("x")  # the permissions of a file written the usual way
    assert os.stat(path).st_mode & 0o777 == os.stat(plain).st_mode & 0o777
    with pytest.raises(FileNotFoundError):
        write_text_atomic(tmp_path / "missing-folder" / "t.md", "x")
