"""The designed controller pairs that ship with harmonav: for each protocol (the paper's and
the navigation protocol) the pair of lowest training cost out of 10 runs of every configuration,
designed for the default robot (``harmonav.nav.RobotSetup()``)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from .. import ConfigError
from ..control import ControllerPair
from .protocol import CONFIGURATIONS, Configuration, configuration

__all__ = ["SHIPPED_PROTOCOLS", "shipped_configurations", "shipped_controllers", "shipped_path"]

#: The protocols with shipped pairs (``harmonav/data/controllers/<protocol>/<slug>.json``).
SHIPPED_PROTOCOLS = ("navigation", "paper")


def _folder(protocol: str) -> Path:
    if protocol not in SHIPPED_PROTOCOLS:
        raise ConfigError(f"protocol: expected one of {', '.join(SHIPPED_PROTOCOLS)}, got '{protocol}'")
    return Path(str(resources.files("harmonav") / "data" / "controllers" / protocol))


def shipped_path(config: Configuration | str = "DyHS-HASBA-Pref", protocol: str = "navigation") -> Path:
    """The file of the shipped pair of a configuration (paper name or slug) and protocol."""
    c = configuration(config) if isinstance(config, str) else config
    return _folder(protocol) / f"{c.slug}.json"


def shipped_configurations(protocol: str = "navigation") -> list[Configuration]:
    """The configurations with a shipped pair of the protocol, in the order of Table 2."""
    return [c for c in CONFIGURATIONS if shipped_path(c, protocol).is_file()]


def shipped_controllers(
    config: Configuration | str = "DyHS-HASBA-Pref", protocol: str = "navigation"
) -> ControllerPair:
    """The shipped x/y controller pair of a configuration, ready for navigation.

    The default is the paper's best strategy, DyHS-HASBA-Pref (fixed structure), designed with
    the navigation protocol; ``protocol="paper"`` gives the pair of the paper's protocol (dt 1 s).
    """
    path = shipped_path(config, protocol)
    if not path.is_file():
        names = ", ".join(c.name for c in shipped_configurations(protocol)) or "none"
        raise ConfigError(
            f"configuration: no shipped {protocol} controllers for '{config}' (shipped: {names})"
        )
    return ControllerPair.load(str(path))
