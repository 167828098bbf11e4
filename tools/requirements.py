#!/usr/bin/env python3
"""The Python packages of the development environment, from pyproject.toml, the one list.

Prints one requirement per line: the build system's requirements, the runtime dependencies and
the ``test`` extra (which also pins the build tools for builds without isolation: cmake, ninja,
pybind11 at the version the stubs are generated with). ``--build`` prints only the build tools.
Used by tools/bootstrap (``pip install -r <(tools/requirements.py)``) and the editable test.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10: tools/bootstrap installs tomli
    import tomli as tomllib

BUILD_TOOLS = ("scikit-build-core", "pybind11", "cmake", "ninja")


def _name(requirement: str) -> str:
    return re.split(r"[\s\[<>=!~;]", requirement, maxsplit=1)[0].lower()


def requirements(build_only: bool = False) -> list[str]:
    project = tomllib.loads((Path(__file__).resolve().parent.parent / "pyproject.toml").read_text())
    test = project["project"]["optional-dependencies"]["test"]
    if build_only:
        pinned = {_name(r): r for r in test if _name(r) in BUILD_TOOLS}
        return [pinned.pop(_name(r), r) for r in project["build-system"]["requires"]] + list(pinned.values())
    out: list[str] = []
    for r in [*project["build-system"]["requires"], *project["project"]["dependencies"], *test]:
        if _name(r) not in {_name(o) for o in out}:
            out.append(r)
    # the test extra's pin wins over a looser requirement of the same package
    pins = {_name(r): r for r in test}
    return [pins.get(_name(r), r) for r in out]


if __name__ == "__main__":
    print("\n".join(requirements(build_only="--build" in sys.argv[1:])))
