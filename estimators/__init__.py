"""State estimators feeding the guidance and control layers (one file each)."""

from estimators.differentiator import Differentiator
from estimators.truth import Truth

__all__ = ["Differentiator", "Truth"]
