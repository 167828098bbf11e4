import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("HARMONAV_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA = ROOT / "tests" / "data"


@pytest.fixture
def data_dir() -> pathlib.Path:
    return DATA


@pytest.fixture
def root_dir() -> pathlib.Path:
    return ROOT
