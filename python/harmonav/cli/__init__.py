"""The ``harmonav`` command line."""

from .main import main

__all__ = ["main"]
