"""State estimators feeding the guidance and control layers (one file each)."""

from estimators.differentiator import Differentiator
from estimators.plain import Plain
from estimators.truth import Truth

__all__ = ["Differentiator", "Plain", "Truth"]
