"""The robot: its serial link to the base (pyserial, the wire protocol of docs/protocol.md)."""

from ._robot_link import BaseError, Encoders, LinkError, LinkTimeout, Robot, Status, Version

__all__ = ["BaseError", "Encoders", "LinkError", "LinkTimeout", "Robot", "Status", "Version"]
