"""Install paths: the build names the Debian package of each missing dependency; the
installed distribution carries its licence, changelog and project URLs."""

from __future__ import annotations

import importlib.metadata
import os
import shutil
import subprocess
import sys

from conftest import ROOT

CMAKE = shutil.which("cmake", path=os.path.dirname(sys.executable)) or shutil.which("cmake")


def _configure(tmp_path, *args, source=ROOT, env=None):
    assert CMAKE, "cmake is a build requirement (the test extra of pyproject.toml)"
    return subprocess.run(
        [CMAKE, "-S", str(source), "-B", str(tmp_path / "b"), *args],
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
        timeout=300,
    )


def test_cmake_names_the_debian_package_of_every_missing_dependency(tmp_path):
    # Eigen's and nlohmann-json's config files and OpenCV's headers hidden, fuzzylite's .pc too:
    # one error lists the apt packages of all of them.
    hidden = [
        "/usr/share/eigen3/cmake",
        "/usr/share/cmake/nlohmann_json",
        "/usr/share/cmake/CLI11",
        "/usr/include/opencv4",
    ]
    r = _configure(
        tmp_path,
        "-DHARMONAV_BUILD_PYTHON=OFF",
        "-DHARMONAV_BUILD_TESTS=ON",
        "-DHARMONAV_BUILD_FIRMWARE_TESTS=OFF",
        f"-DCMAKE_IGNORE_PATH={';'.join(hidden)}",
        env={"PKG_CONFIG_LIBDIR": str(tmp_path / "no-pkgconfig")},
    )
    assert r.returncode != 0
    out = r.stdout + r.stderr
    line = next((ln for ln in out.splitlines() if "apt-get install" in ln), "")
    for package in (
        "libeigen3-dev",
        "nlohmann-json3-dev",
        "libcli11-dev",
        "libopencv-core-dev",
        "libopencv-imgproc-dev",
        "libopencv-imgcodecs-dev",
        "libopencv-videoio-dev",
        "libfuzzylite-dev",
    ):
        assert package in line, (package, out[-3000:])
    assert "Could not find a package configuration file" not in out


def test_cmake_library_only_build_asks_for_opencv_core_and_imgproc_only(tmp_path):
    r = _configure(
        tmp_path,
        "-DHARMONAV_BUILD_PYTHON=OFF",
        "-DHARMONAV_BUILD_TESTS=OFF",
        "-DHARMONAV_BUILD_APPS=OFF",
        "-DCMAKE_IGNORE_PATH=/usr/include/opencv4",
    )
    assert r.returncode != 0
    line = next(ln for ln in (r.stdout + r.stderr).splitlines() if "apt-get install" in ln)
    assert line.split("apt-get install", 1)[1].split() == ["libopencv-core-dev", "libopencv-imgproc-dev"]


def test_find_opencv_modules_failure_message_is_well_formed(tmp_path):
    # The module's own REQUIRED failure names each missing module and its package.
    src = tmp_path / "src"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.20)\nproject(probe C)\n"
        f'list(APPEND CMAKE_MODULE_PATH "{ROOT / "cmake"}")\n'
        "find_package(OpenCVModules REQUIRED COMPONENTS core nosuchmodule othermissing)\n"
    )
    r = _configure(tmp_path, source=src)
    out = r.stdout + r.stderr
    assert r.returncode != 0
    assert "Unknown keywords" not in out, out
    assert "missing OpenCV modules: nosuchmodule, othermissing" in out, out
    assert "apt-get install libopencv-nosuchmodule-dev libopencv-othermissing-dev" in out, out


def test_distribution_metadata_has_licence_and_project_urls():
    meta = importlib.metadata.metadata("harmonav")
    assert meta["License-Expression"] == "MIT"
    urls = dict(u.split(", ", 1) for u in meta.get_all("Project-URL"))
    assert {"Homepage", "Documentation", "Source", "Issues", "Changelog"} <= set(urls)
    files = {str(f) for f in importlib.metadata.files("harmonav")}
    assert any(f.endswith("licenses/LICENSE") for f in files), sorted(f for f in files if "dist-info" in f)
    licence = (ROOT / "LICENSE").read_text()
    assert licence.startswith("MIT License")
    changelog = (ROOT / "CHANGELOG.md").read_text()
    assert f"## [{importlib.metadata.version('harmonav')}]" in changelog


def test_readme_lists_the_debian_packages_bootstrap_installs():
    # One list: the README's apt line is the one tools/bootstrap installs for a plain build.
    boot = (ROOT / "tools" / "bootstrap").read_text()
    block = boot.split("APT_PACKAGES=(", 1)[1].split(")", 1)[0].split()
    readme = (ROOT / "README.md").read_text()
    apt = next(ln for ln in readme.splitlines() if ln.strip().startswith("sudo apt-get install"))
    assert set(block) <= set(apt.split()), (block, apt)
    assert "pip install ." in readme
    assert "editable.rebuild=true" in readme


def test_the_development_environment_is_the_one_list_of_pyproject():
    """tools/requirements.py reads pyproject.toml alone (build requirements, dependencies, the test
    extra, whose pins win); this environment, made by tools/bootstrap from it, satisfies each line."""
    from packaging.requirements import Requirement

    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import requirements as reqs
    finally:
        sys.path.pop(0)
    lines = reqs.requirements()
    names = [Requirement(r).name.lower() for r in lines]
    assert len(names) == len(set(names)), "one line per package"
    assert "pybind11==3.1.0" in lines and "pybind11>=2.12" not in lines  # the pin wins
    assert {"numpy", "pytest", "cmake", "scikit-build-core"} <= set(names)
    assert not (ROOT / "tools" / "requirements-dev.txt").exists()
    for line in lines:
        req = Requirement(line)
        version = importlib.metadata.version(req.name)
        assert req.specifier.contains(version, prereleases=True), (
            f"{req.name} {version} does not satisfy {line}"
        )
    build = reqs.requirements(build_only=True)
    assert [Requirement(r).name for r in build] == ["scikit-build-core", "pybind11", "cmake", "ninja"]
