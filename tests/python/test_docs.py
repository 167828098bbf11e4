"""The documentation site builds with warnings as errors, its API reference generated from
the docstrings (the package's sources and the extension's stubs)."""

from __future__ import annotations

import os
import re
import subprocess
import sys

from conftest import ROOT


def _text(html: str) -> str:
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", " ", html))


def test_site_builds_strict_with_the_api_reference(tmp_path):
    site = tmp_path / "site"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "mkdocs",
            "build",
            "--strict",
            "-f",
            str(ROOT / "mkdocs.yml"),
            "-d",
            str(site),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={**os.environ, "NO_MKDOCS_2_WARNING": "1"},
        timeout=600,
    )
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "WARNING" not in r.stderr, r.stderr[-3000:]
    for page, needles in {
        "api/fuzzy": ["TSSystem", "from_fis", "The zero-order Sugeno system of a MATLAB .fis file", "to_fis"],
        "api/sim": ["simulate", "SimulationOptions", "Traces"],
        "api/nav": ["Navigator", "NavResult", "default_config"],
        "api/mcap": ["write_run", "Writer"],
        "api/optim": ["DyHS", "minimize"],
        "controller-format": ["fuzzy system from a .fis"],
    }.items():
        text = _text((site / page / "index.html").read_text())
        for needle in needles:
            assert needle in text, (page, needle)
    assert (site / "controller.schema.json").exists()
