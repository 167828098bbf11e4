"""harmonav: vision-based mobile robot navigation with stable adaptive fuzzy
tracking controllers designed by harmony search (DyHS) hybridised with
Lyapunov adaptation.

Subpackages mirror the C++ namespaces: :mod:`harmonav.fuzzy`,
:mod:`harmonav.control`, :mod:`harmonav.sim`, ...
"""

from ._core import ConfigError, __version__  # noqa: I001 (the extension loads first)

from . import control, fuzzy, sim  # noqa: E402
from . import design, optim  # noqa: E402

__all__ = ["ConfigError", "__version__", "control", "fuzzy", "sim"]
__all__ += ["design", "optim"]
