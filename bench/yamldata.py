"""Reading YAML files as plain data: libyaml's safe loader where PyYAML has it.

Stored results (a job's ``config_resolved.yaml`` and Hydra's files) and the
tuned fronts are read back as data only: mappings, lists, strings, numbers,
never objects.  libyaml's ``CSafeLoader`` does that 8-10x faster than PyYAML's
pure-Python ``SafeLoader`` (a sweep's end reads three files per job) and
builds the same data, through the same resolver and constructor; PyYAML
without libyaml falls back to ``SafeLoader``.
"""

from __future__ import annotations

from typing import Any

import yaml

SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""libyaml's safe loader where PyYAML was built with it, else PyYAML's (``yaml.safe_load`` semantics)."""


def load_data(text: str) -> Any:
    """``yaml.safe_load(text)``, with :data:`SAFE_LOADER`: plain data, never an object."""
    return yaml.load(text, Loader=SAFE_LOADER)
