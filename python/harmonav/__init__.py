"""harmonav: vision-based mobile robot navigation with stable adaptive fuzzy
tracking controllers designed by harmony search (DyHS) hybridised with
Lyapunov adaptation.

Subpackages mirror the C++ namespaces: :mod:`harmonav.fuzzy`,
:mod:`harmonav.control`, :mod:`harmonav.sim`, ...
"""

from ._core import ConfigError, __version__  # noqa: I001 (first: the subpackages import it)

from . import control, fuzzy, nav, robot, sim, vision  # noqa: E402

__all__ = ["ConfigError", "__version__", "control", "fuzzy", "nav", "robot", "sim", "vision"]
