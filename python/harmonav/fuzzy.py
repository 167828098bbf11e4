"""Membership functions, fuzzy partitions and zero-order Takagi-Sugeno systems (eq. 7)."""

from ._core.fuzzy import MembershipFunction, MFType, Partition, TSSystem

__all__ = ["MFType", "MembershipFunction", "Partition", "TSSystem"]
