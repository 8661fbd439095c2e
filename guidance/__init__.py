"""Depth guidance laws: depth error to pitch reference (one file each)."""

from guidance.proposed import ProposedGuidance

__all__ = ["ProposedGuidance"]
