"""Every ConfigError the Python package raises names its field, as those from C++ do: it
is raised as ConfigError(field, message, source=...) or, in one string, as "field: ...",
which ConfigError splits (checked on the source code, for every raise)."""

from __future__ import annotations

import ast
import re

from harmonav import ConfigError

FIELD = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*(\[[^\]]*\])*(\.[A-Za-z_][A-Za-z0-9_]*(\[[^\]]*\])*)*|\x00): ")


def _leading_text(node: ast.expr) -> str | None:
    """The text of a string or f-string, each placeholder as NUL; None for anything else."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.JoinedStr):
        parts = []
        for v in node.values:
            parts.append(v.value if isinstance(v, ast.Constant) else "\x00")
        return "".join(parts)
    return None


def test_every_python_config_error_names_a_field(root_dir):
    bare = []
    for path in sorted((root_dir / "python" / "harmonav").rglob("*.py")):
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Call) and getattr(node.func, "id", None) == "ConfigError"):
                continue
            if len(node.args) != 1:
                continue  # (field, message) as in C++
            text = _leading_text(node.args[0])
            if text is None or not FIELD.match(text.replace("\x00[\x00]", "\x00")):
                bare.append(f"{path.relative_to(root_dir)}:{node.lineno}")
    assert not bare, "ConfigError without a field: " + ", ".join(bare)


def test_the_one_string_form_gives_the_field():
    assert ConfigError("optimizer: unknown optimiser 'x'").field == "optimizer"
    assert ConfigError("images[3]: size differs").field == "images[3]"
    assert ConfigError("a.b[2].c: bad").message == "bad"
