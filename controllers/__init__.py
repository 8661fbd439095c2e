"""Pitch controllers: pitch error to elevator command (one file each)."""

from controllers.proposed import ProposedController
from controllers.replay import Replay

__all__ = ["ProposedController", "Replay"]
