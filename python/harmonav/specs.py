"""Text specifications of plants and references for the command line.

A spec is ``name`` or ``name:key=value,key=value``; list values separate their
items with ``;``. Examples::

    integrator
    linear:a=-2;-3,b=1
    duffing:damping=0.1,amplitude=12
    cart_pole
    sine:amplitude=1,omega=0.5
    multisine:amplitudes=1;0.5,omegas=0.2;0.7
    polynomial:coefficients=0;0.1
    constant:value=1
    csv:path=ref.csv                 (columns t, r [, r', r'', ...]; header optional)
"""

from __future__ import annotations

import numpy as np

from . import ConfigError
from .sim import CartPole, Duffing, Interpolation, Plant, Reference

__all__ = ["parse_plant", "parse_reference", "parse_spec"]


def parse_spec(spec: str) -> tuple[str, dict[str, str]]:
    name, _, rest = spec.strip().partition(":")
    params: dict[str, str] = {}
    if rest:
        for item in rest.split(","):
            key, eq, value = item.partition("=")
            if not eq or not key.strip():
                raise ConfigError("spec", f"'{spec}': expected key=value, got '{item}'")
            params[key.strip()] = value.strip()
    return name.strip(), params


def _number(params: dict[str, str], key: str, default: float, spec: str) -> float:
    if key not in params:
        return default
    try:
        value = float(params[key])
    except ValueError:
        raise ConfigError(key, f"must be a number, got '{params[key]}' (in '{spec}')") from None
    if not np.isfinite(value):
        raise ConfigError(key, f"must be finite, got '{params[key]}' (in '{spec}')")
    return value


def _numbers(params: dict[str, str], key: str, spec: str) -> list[float]:
    if key not in params:
        raise ConfigError("spec", f"'{spec}': needs {key}=v1;v2;...")
    try:
        values = [float(v) for v in params[key].split(";") if v.strip()]
    except ValueError:
        raise ConfigError(
            key, f"must be numbers separated by ';', got '{params[key]}' (in '{spec}')"
        ) from None
    return values


def _check_keys(params: dict[str, str], allowed: set[str], spec: str) -> None:
    unknown = set(params) - allowed
    if unknown:
        raise ConfigError(
            "spec", f"'{spec}': unknown parameter(s) {sorted(unknown)}; allowed: {sorted(allowed)}"
        )


def parse_plant(spec: str) -> Plant:
    name, p = parse_spec(spec)
    if name == "integrator":
        _check_keys(p, set(), spec)
        return Plant.integrator()
    if name == "double_integrator":
        _check_keys(p, set(), spec)
        return Plant.double_integrator()
    if name == "linear":
        _check_keys(p, {"a", "b"}, spec)
        return Plant.linear(a=np.array(_numbers(p, "a", spec)), b=_number(p, "b", 1.0, spec))
    if name == "duffing":
        d = Duffing()
        _check_keys(p, {"damping", "linear", "cubic", "amplitude", "omega"}, spec)
        for key in ("damping", "linear", "cubic", "amplitude", "omega"):
            setattr(d, key, _number(p, key, getattr(d, key), spec))
        return Plant.duffing(d)
    if name == "cart_pole":
        c = CartPole()
        _check_keys(p, {"gravity", "cart_mass", "pole_mass", "half_length"}, spec)
        for key in ("gravity", "cart_mass", "pole_mass", "half_length"):
            setattr(c, key, _number(p, key, getattr(c, key), spec))
        return Plant.cart_pole(c)
    raise ConfigError(
        "plant",
        f"unknown plant '{name}' (expected integrator, double_integrator, linear, duffing or cart_pole)",
    )


def parse_reference(spec: str) -> Reference:
    name, p = parse_spec(spec)
    if name == "sine":
        _check_keys(p, {"amplitude", "omega", "phase", "offset"}, spec)
        return Reference.sine(
            amplitude=_number(p, "amplitude", 1.0, spec),
            omega=_number(p, "omega", 0.1, spec),
            phase=_number(p, "phase", 0.0, spec),
            offset=_number(p, "offset", 0.0, spec),
        )
    if name == "multisine":
        _check_keys(p, {"amplitudes", "omegas", "phases", "offset"}, spec)
        return Reference.multisine(
            amplitudes=_numbers(p, "amplitudes", spec),
            omegas=_numbers(p, "omegas", spec),
            phases=_numbers(p, "phases", spec) if "phases" in p else [],
            offset=_number(p, "offset", 0.0, spec),
        )
    if name == "polynomial":
        _check_keys(p, {"coefficients"}, spec)
        return Reference.polynomial(coefficients=_numbers(p, "coefficients", spec))
    if name == "constant":
        _check_keys(p, {"value"}, spec)
        return Reference.constant(value=_number(p, "value", 1.0, spec))
    if name == "csv":
        _check_keys(p, {"path", "interpolation"}, spec)
        if "path" not in p:
            raise ConfigError("spec", f"'{spec}': needs path=FILE.csv")
        return reference_from_csv(p["path"], p.get("interpolation", "cubic"))
    raise ConfigError(
        "reference", f"unknown reference '{name}' (expected sine, multisine, polynomial, constant or csv)"
    )


def reference_from_csv(path: str, interpolation: str = "cubic") -> Reference:
    """Columns t, r [, r', r'', ...]; a header line is skipped."""
    try:
        data = np.genfromtxt(path, delimiter=",", skip_header=0, dtype=float)
    except OSError as exc:
        raise ConfigError("", f"cannot read: {exc}", source=path) from None
    if data.ndim == 2 and np.isnan(data[0]).all():
        data = data[1:]
    if data.ndim != 2 or data.shape[1] < 2 or data.shape[0] < 2:
        raise ConfigError("(file)", "needs at least 2 rows of columns t, r [, r', ...]", source=path)
    if not np.isfinite(data).all():
        row = int(np.argwhere(~np.isfinite(data))[0, 0])
        raise ConfigError("(file)", f"row {row + 1} holds a value that is not a finite number", source=path)
    t = np.ascontiguousarray(data[:, 0])
    if data.shape[1] == 2:
        try:
            interp = Interpolation.__members__[interpolation]
        except KeyError:
            raise ConfigError(
                f"{path}: interpolation must be linear or cubic, got '{interpolation}'"
            ) from None
        return Reference.samples(t=t, values=np.ascontiguousarray(data[:, 1]), interpolation=interp)
    return Reference.samples_with_derivatives(t=t, values=np.ascontiguousarray(data[:, 1:]))
