"""harmonav: vision-based mobile robot navigation with stable adaptive fuzzy
tracking controllers designed by harmony search (DyHS) hybridised with
Lyapunov adaptation.

Subpackages mirror the C++ namespaces: :mod:`harmonav.fuzzy`,
:mod:`harmonav.control`, :mod:`harmonav.sim`, :mod:`harmonav.optim`,
:mod:`harmonav.design`, ...
"""

# The extension first: the subpackages import ConfigError from here.
from ._core import ConfigError, __version__  # noqa: I001

from . import _core, control, design, fuzzy, nav, optim, robot, sim, vision  # noqa: E402
from ._repr import install_reprs  # noqa: E402

install_reprs(_core)  # a readable repr for the bound classes without one of their own

__all__ = [
    "ConfigError",
    "__version__",
    "control",
    "design",
    "fuzzy",
    "nav",
    "optim",
    "robot",
    "sim",
    "vision",
]
