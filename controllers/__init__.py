"""Pitch controllers: pitch error to elevator command (one file each)."""

from controllers.adrc import ADRC
from controllers.pd import PD
from controllers.pid import PID
from controllers.proposed import ProposedController
from controllers.replay import Replay
from controllers.tsmc import TSMC

__all__ = ["ADRC", "PD", "PID", "ProposedController", "Replay", "TSMC"]
