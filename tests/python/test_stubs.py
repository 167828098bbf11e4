"""The committed type stubs of harmonav._core match the installed module."""

import filecmp
import math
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


def _params_classes():
    import harmonav._core as core

    for mod_name in dir(core):
        mod = getattr(core, mod_name)
        if not isinstance(mod, type(core)):
            continue
        for name in dir(mod):
            cls = getattr(mod, name)
            if isinstance(cls, type) and isinstance(getattr(cls, "fields", None), list):
                yield f"{mod_name}.{name}", cls


def test_parameter_structs_show_their_keyword_defaults():
    """STYLE.md item 1: help() and the stubs show each field's default, taken from a default-built struct."""
    import re

    classes = list(_params_classes())
    assert len(classes) >= 20, [n for n, _ in classes]
    for label, cls in classes:
        signature = cls.__init__.__doc__.splitlines()[0]
        assert "**kwargs" not in signature, label
        default = cls()
        for field in cls.fields:
            value = getattr(default, field)
            m = re.search(rf"[(,] {field}: [\w.]+ = ([^,)]+)", signature)
            assert m, (label, field, signature)
            shown = m.group(1)
            if isinstance(value, bool | int | str) or (isinstance(value, float) and math.isfinite(value)):
                assert shown == repr(value), (label, field, shown, value)
            elif hasattr(type(value), "__members__"):
                assert shown.endswith(f"{type(value).__name__}.{value.name}"), (label, field, shown)
            else:
                assert shown == "...", (label, field, shown)
