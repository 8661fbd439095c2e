"""Hydra plug-in of depthbench: the basic sweeper, composing each job's configuration once.

Hydra only instantiates sweepers from the ``hydra_plugins`` namespace package,
so this small package lives there; it ships with depthbench (``pyproject.toml``).
Its configuration is ``conf/hydra/sweeper/depthbench.yaml``.
"""
