"""Every parameter of the extension's public API is documented: help() shows each one.

Walks every public function, method, static method and constructor of harmonav._core's
modules and checks that each parameter of each signature pybind11 shows is named in the
docstring's text (an Args: entry or the sentence describing the call); for the parameter
structs, whose keyword-only constructors show every field, each field."""

from __future__ import annotations

import inspect
import re
import types

import pytest

import harmonav._core as core

MODULES = sorted(n for n, m in vars(core).items() if isinstance(m, types.ModuleType))
_SIGNATURE = re.compile(r"^\s*(?:\d+\.\s*)?(\w+)\((.*)\)\s*->")


def _parameters(arguments: str) -> list[str]:
    """The parameter names of a pybind11 signature's argument list."""
    names, depth, current = [], 0, ""
    for ch in arguments:
        depth += ch in "([{"
        depth -= ch in ")]}"
        if ch == "," and depth == 0:
            names.append(current)
            current = ""
        else:
            current += ch
    names.append(current)
    out = []
    for n in names:
        n = n.split(":")[0].split("=")[0].strip()
        if n and n not in ("*", "/", "self") and not n.startswith("*"):
            out.append(n)
    return out


def undocumented(fn) -> list[str]:
    """The parameters of `fn` that its docstring's text (outside the signature lines) does not name."""
    lines = (fn.__doc__ or "").splitlines()
    signatures = [m for m in map(_SIGNATURE.match, lines) if m]
    text = "\n".join(line for line in lines if not _SIGNATURE.match(line))
    missing = set()
    for sig in signatures:
        for p in _parameters(sig.group(2)):
            if not re.search(rf"\b{re.escape(p)}\b", text):
                missing.add(p)
    return sorted(missing)


def _is_enum(cls) -> bool:
    return hasattr(cls, "__members__")


def public_callables(module):
    """(qualified name, callable) of every public function, method and constructor."""
    for name, obj in sorted(vars(module).items()):
        if name.startswith("_"):
            continue
        if inspect.isclass(obj):
            if _is_enum(obj):
                continue  # pybind11 enums: __init__(value), documented by their values
            for attr, value in vars(obj).items():
                if attr.startswith("_") and attr != "__init__":
                    continue
                if isinstance(value, staticmethod):
                    value = value.__func__
                if type(value).__name__ in ("instancemethod", "builtin_function_or_method"):
                    yield f"{module.__name__}.{name}.{attr}", value
        elif callable(obj) and type(obj).__name__ == "builtin_function_or_method":
            yield f"{module.__name__}.{name}", obj


@pytest.mark.parametrize("module", MODULES)
def test_every_parameter_of_the_bound_api_is_documented(module):
    mod = getattr(core, module)
    missing = {q: m for q, fn in public_callables(mod) if (m := undocumented(fn))}
    assert not missing, f"parameters without a word in their docstring: {missing}"


def test_the_check_finds_an_undocumented_parameter():
    def documented(x, y):
        """documented(x: int, y: int) -> int

        Adds x to y."""

    def half(x, y):
        """half(x: int, y: int) -> int

        Adds x to something."""

    assert undocumented(documented) == []
    assert undocumented(half) == ["y"]
