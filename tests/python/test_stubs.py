"""The committed type stubs of harmonav._core match the installed module."""

import filecmp
import subprocess

import harmonav._core


def test_stubs_are_current(tmp_path, root_dir):
    subprocess.run([str(root_dir / "tools" / "gen-stubs"), str(tmp_path)], check=True)
    fresh = tmp_path / "harmonav" / "_core"
    committed = root_dir / "python" / "harmonav" / "_core"
    names = sorted(p.name for p in fresh.glob("*.pyi"))
    assert names == sorted(p.name for p in committed.glob("*.pyi"))
    _, mismatch, errors = filecmp.cmpfiles(fresh, committed, names, shallow=False)
    assert not mismatch and not errors, f"stale stubs {mismatch}: run tools/gen-stubs"


def test_extension_module_is_the_compiled_one():
    # the stub folder next to the extension must not shadow it
    assert harmonav._core.__file__.endswith(".so")
    assert hasattr(harmonav._core, "fuzzy")
