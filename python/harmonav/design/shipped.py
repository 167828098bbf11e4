"""The designed controller pairs that ship with harmonav, one per configuration."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from .. import ConfigError
from ..control import ControllerPair
from .protocol import CONFIGURATIONS, Configuration, configuration

__all__ = ["shipped_configurations", "shipped_controllers", "shipped_path"]


def _folder() -> Path:
    return Path(str(resources.files("harmonav") / "data" / "controllers"))


def shipped_path(config: Configuration | str = "DyHS-HASBA-Pref") -> Path:
    """The file of the shipped pair of a configuration (paper name or slug)."""
    c = configuration(config) if isinstance(config, str) else config
    return _folder() / f"{c.slug}.json"


def shipped_configurations() -> list[Configuration]:
    """The configurations with a shipped pair, in the order of Table 2."""
    return [c for c in CONFIGURATIONS if shipped_path(c).is_file()]


def shipped_controllers(config: Configuration | str = "DyHS-HASBA-Pref") -> ControllerPair:
    """The shipped x/y controller pair of a configuration, ready for navigation.

    The default is the paper's best strategy, DyHS-HASBA-Pref (fixed structure).
    """
    path = shipped_path(config)
    if not path.is_file():
        names = ", ".join(c.name for c in shipped_configurations()) or "none"
        raise ConfigError(f"configuration: no shipped controllers for '{config}' (shipped: {names})")
    return ControllerPair.load(str(path))
