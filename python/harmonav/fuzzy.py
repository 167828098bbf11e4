"""Membership functions, fuzzy partitions and zero-order Takagi-Sugeno systems (eq. 7)."""

from ._core.fuzzy import MAX_MFS_PER_INPUT, MAX_RULES, MembershipFunction, MFType, Partition, TSSystem

__all__ = ["MAX_MFS_PER_INPUT", "MAX_RULES", "MFType", "MembershipFunction", "Partition", "TSSystem"]
