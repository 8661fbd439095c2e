"""Depth guidance laws: depth error to pitch reference (one file each)."""

from guidance.alos import ALOS
from guidance.ilos import ILOS
from guidance.los import LOS
from guidance.proposed import ProposedGuidance

__all__ = ["ALOS", "ILOS", "LOS", "ProposedGuidance"]
