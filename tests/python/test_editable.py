"""The editable install of the README: with the build tools in the environment,
`pip install --no-build-isolation -e . -Ceditable.rebuild=true -Cbuild-dir=...` installs
harmonav so that a Python edit takes effect at once and a C++ edit is rebuilt on the next
import. Run on a copy of the sources below the build folder, so that ccache (keyed on
paths relative to the tree, tools/bootstrap) reuses the suite's compiled objects."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import time

from conftest import ROOT


def _tracked_files():
    out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    return [f for f in out.decode().split("\0") if f and (ROOT / f).is_file()]


def test_editable_install_rebuilds_a_cpp_change_on_import():
    work = ROOT / "build" / "editable-test"
    shutil.rmtree(work, ignore_errors=True)
    src = work / "src"
    for f in _tracked_files():
        (src / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / f, src / f)
    # the environment inside the copy, as .venv inside the repository: same relative paths
    venv = src / ".venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = str(venv / "bin" / "python")
    build_tools = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "requirements.py"), "--build"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    env = {**os.environ, "CCACHE_BASEDIR": os.environ.get("CCACHE_BASEDIR", str(ROOT))}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env['PATH']}"
    subprocess.run([py, "-m", "pip", "install", "-q", *build_tools], check=True, env=env)
    # the runtime dependencies from the suite's environment (a .pth after the venv's own site)
    site = subprocess.run(
        [py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True,
        text=True,
    ).stdout.strip()
    with open(os.path.join(site, "borrowed.pth"), "w") as f:
        f.write(sysconfig.get_paths()["purelib"] + "\n")
    r = subprocess.run(
        [
            py, "-m", "pip", "install", "-q", "--no-build-isolation", "--no-deps", "-e", ".",
            "-Ceditable.rebuild=true", "-Cbuild-dir=build/py",
            "-Ccmake.define.HARMONAV_BUILD_APPS=OFF", "-Ccmake.define.HARMONAV_BUILD_TESTS=OFF",
        ],
        cwd=src, capture_output=True, text=True, env=env, timeout=1500,
    )  # fmt: skip
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-4000:]

    probe = (
        "import harmonav, harmonav._core as c; print('@@', c.__file__); print('@@', c.__doc__); "
        "print('@@', harmonav.__doc__.split(chr(10))[0])"
    )

    # the rebuild on import prints what it runs (shown when an assertion below fails)
    env["SKBUILD_EDITABLE_VERBOSE"] = "1"
    env.pop("SKBUILD_EDITABLE_SKIP", None)  # set by an enclosing editable rebuild, it turns ours off
    log = []

    def imported():
        out = subprocess.run(
            [py, "-c", probe], capture_output=True, text=True, env=env, cwd=work, timeout=1500
        )
        assert out.returncode == 0, out.stderr[-4000:]
        log.append(out.stderr[-3000:])
        return [ln[3:] for ln in out.stdout.splitlines() if ln.startswith("@@ ")]

    so, doc, pydoc = imported()
    assert not so.startswith(sysconfig.get_paths()["purelib"]), f"the suite's harmonav was imported: {so}"
    assert so.startswith(str(venv)) or so.startswith(str(src)), so
    assert doc.startswith("harmonav's C++ core")
    # a C++ edit: rebuilt on the next import. Ninja sees an edit by its time stamp being newer than
    # the outputs': on a file system with coarse time stamps (1-2 s) an edit made in the same
    # second as a fast (cached) build looks older, so the edit waits until the build's newest
    # output is at least 2 s old, as any edit by hand would be.
    build_dir = src / "build" / "py"
    newest = max(p.stat().st_mtime for p in build_dir.rglob("*") if p.is_file())
    while time.time() < newest + 2.5:
        time.sleep(0.2)
    module = src / "python" / "bindings" / "module.cpp"
    module.write_text(module.read_text().replace("\"harmonav's C++ core:", "\"harmonav's C++ core (edited):"))
    # and a Python edit: seen at once
    init = src / "python" / "harmonav" / "__init__.py"
    init.write_text(init.read_text().replace('"""harmonav:', '"""harmonav (edited):', 1))
    so, doc, pydoc = imported()
    assert doc.startswith("harmonav's C++ core (edited):"), doc + "\n" + log[-1]
    assert pydoc.startswith("harmonav (edited):"), pydoc
    shutil.rmtree(work, ignore_errors=True)
