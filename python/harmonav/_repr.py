"""A readable ``repr`` for the bound classes that have none of their own.

Parameter structs and value types define their ``__repr__`` in the bindings (every field,
evaluable back). The others (logs such as ``Traces`` and ``LookRecord``, stateful objects
such as ``Navigator`` or ``Renderer``) get ``ClassName(field=value, ...)`` over their
properties here: numbers and short values as they are, arrays by shape and dtype, long
lists by length, nested objects by their own repr cut to a line."""

from __future__ import annotations

import inspect

import numpy as np

__all__ = ["generic_repr", "install_reprs"]

_MAX_FIELD = 60
_SHORT = 6


def _field(value) -> str:
    if isinstance(value, np.ndarray):
        if value.size <= _SHORT and value.ndim <= 1:
            return repr(value.tolist())
        return f"array(shape={value.shape}, dtype={value.dtype})"
    if isinstance(value, (list, tuple)) and len(value) > _SHORT:
        return f"[{len(value)} items]"
    text = repr(value)
    if len(text) > _MAX_FIELD:
        text = text[: _MAX_FIELD - 3] + "..."
    return text


def _properties(cls) -> list[str]:
    names = []
    for klass in cls.__mro__:
        for name, attr in vars(klass).items():
            if isinstance(attr, property) and not name.startswith("_") and name not in names:
                names.append(name)
    return names


def generic_repr(self) -> str:
    """``ClassName(field=value, ...)`` over the object's public properties."""
    parts = []
    for name in _properties(type(self)):
        try:
            value = getattr(self, name)
        except Exception:  # a property that cannot be read in this state is left out
            continue
        if inspect.ismethod(value) or inspect.isbuiltin(value):
            continue
        parts.append(f"{name}={_field(value)}")
    return f"{type(self).__name__}({', '.join(parts)})"


def _own(klass) -> bool:
    """A class of the project (not object or pybind11's base)."""
    return klass.__module__ not in ("builtins", "pybind11_builtins")


def install_reprs(module) -> list[type]:
    """Gives every class bound in ``module`` (harmonav._core and its submodules) that has no
    ``__repr__`` of its own the generic one; returns those classes."""
    done = []
    seen = set()

    def visit(mod):
        if id(mod) in seen:
            return
        seen.add(id(mod))
        for name in dir(mod):
            obj = getattr(mod, name)
            if inspect.ismodule(obj) and obj.__name__.startswith(module.__name__):
                visit(obj)
            elif (
                inspect.isclass(obj)
                and obj.__module__.startswith(module.__name__)
                and not issubclass(obj, BaseException)
                and not hasattr(obj, "__members__")  # enums name themselves
                and not any("__repr__" in vars(k) for k in obj.__mro__ if _own(k))
            ):
                obj.__repr__ = generic_repr
                done.append(obj)

    visit(module)
    return done
