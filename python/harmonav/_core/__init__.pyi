"""
harmonav's C++ core: fuzzy systems, adaptive fuzzy control, plants and simulation
"""
from __future__ import annotations
from . import fuzzy
from . import control
from . import sim
from . import optim
from . import design
from . import protocol
from . import vision
from . import robot
from . import nav
from . import mcap
__all__: list[str] = ['ConfigError', 'control', 'design', 'fuzzy', 'mcap', 'nav', 'optim', 'protocol', 'robot', 'sim', 'vision']
class ConfigError(ValueError):
    pass
__version__: str = '0.1.0'
