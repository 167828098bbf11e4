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
__all__: list[str] = ['ConfigError', 'JSON_MAX_BYTES', 'JSON_MAX_DEPTH', 'control', 'design', 'fuzzy', 'mcap', 'nav', 'optim', 'protocol', 'robot', 'sim', 'vision']
class ConfigError(ValueError):
    """
    A bad setting, parameter or file: ``field`` names what was wrong (``"inputs[0].gain"``),
        ``message`` what is wrong with it, ``source`` the file it came from ("" if none).
    
        ``ConfigError(field, message, source=...)`` as in C++; ``ConfigError("field: message")``
        takes the field from the text when it starts with a field name. ``str()`` is
        ``"source: field: message"``.
        
    """
    def __init__(self, field, message = None, *, source = ''):
        ...
    def __reduce__(self):
        ...
def _rebuild_config_error(field, message, source):
    ...
JSON_MAX_BYTES: int = 67108864
JSON_MAX_DEPTH: int = 64
__version__: str = '0.1.0'
