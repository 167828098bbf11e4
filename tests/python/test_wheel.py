"""A repaired wheel installs into a fresh virtual environment and its extension resolves
OpenCV from the wheel's own bundled libraries (tools/build-wheels --reuse-build: the
suite's build directory, one Python; the release wheels: tools/build-wheels)."""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import zipfile

from conftest import ROOT

BUILD_DIR = pathlib.Path(os.environ.get("HARMONAV_BUILD_DIR", ROOT / "build" / "py"))


def test_repaired_wheel_bundles_opencv_and_runs_in_a_fresh_venv(tmp_path):
    assert (BUILD_DIR / "CMakeCache.txt").exists(), f"no build in {BUILD_DIR}: run tools/bootstrap --tests"
    r = subprocess.run(
        [
            str(ROOT / "tools" / "build-wheels"),
            "--reuse-build",
            str(BUILD_DIR),
            "--python",
            sys.executable,
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-5000:]
    wheels = list(tmp_path.glob("harmonav-*manylinux*.whl"))
    assert len(wheels) == 1, list(tmp_path.iterdir())
    names = zipfile.ZipFile(wheels[0]).namelist()
    assert any(n.startswith("harmonav/_core") and n.endswith(".so") for n in names)
    bundled = [n for n in names if n.startswith("harmonav.libs/")]
    assert any("libopencv_core" in n for n in bundled) and any("libopencv_imgproc" in n for n in bundled)
    # the script's own check ran ldd in the fresh environment and imported and ran harmonav
    assert "imported and ran" in r.stderr, r.stderr[-2000:]

    # ldd once more here, on a fresh install, to show it
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run(
        [str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--no-deps", str(wheels[0])], check=True
    )
    site = next((venv / "lib").glob("python3*/site-packages"))
    so = next((site / "harmonav").glob("_core*.so"))
    ldd = subprocess.run(["ldd", str(so)], capture_output=True, text=True, check=True).stdout
    opencv = [ln for ln in ldd.splitlines() if "opencv" in ln]
    assert {ln.split()[0].split(".so")[0].split("-")[0] for ln in opencv} == {
        "libopencv_core",
        "libopencv_imgproc",
    }, ldd
    for line in opencv:
        resolved = pathlib.Path(line.split("=>")[1].split("(")[0].strip()).resolve()
        assert resolved.parent == (site / "harmonav.libs").resolve(), ldd
    assert "not found" not in ldd, ldd
