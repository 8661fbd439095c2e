"""The public conformance check under its first name: ``from bench.testing import check_plugin``.

The checks live in :mod:`bench.checks` (as scikit-learn's ``check_estimator``
in ``sklearn.utils.estimator_checks``); this module is the import path that
plug-in packages' test suites use.
"""

from bench.checks import (
    CHECKS,
    DOCUMENTATION_CHECKS,
    PLUGIN_BASES,
    Check,
    CheckSkipped,
    Context,
    PluginCheckError,
    check,
    check_plugin,
    config_file,
    default_plant,
    drive,
    kind_of,
    synthetic_inputs,
)
from bench.checks.harness import BATCH, CHANNELS, N_STEPS, H, controller_on, guidance_on

__all__ = ["BATCH", "CHANNELS", "CHECKS", "DOCUMENTATION_CHECKS", "N_STEPS", "PLUGIN_BASES", "Check",
           "CheckSkipped", "Context", "H", "PluginCheckError", "check", "check_plugin", "config_file",
           "controller_on", "default_plant", "drive", "guidance_on", "kind_of", "synthetic_inputs"]
