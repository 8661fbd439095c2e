"""Adds the Hydra config folders of installed depthbench plug-in packages to the search path.

A plug-in package declares its config package in the entry-point group
``depthbench.conf``, for example in its ``pyproject.toml``::

    [project.entry-points."depthbench.conf"]
    my_controller = "my_controller.conf"

The value is an importable package holding ``guidance/``, ``controller/`` or
``estimator/`` folders of yaml files, laid out as depthbench's own ``conf/``.
:class:`DepthbenchSearchPathPlugin` appends ``pkg://<value>`` for every such
entry point, after depthbench's own config folder (a built-in config of the
same name wins; the registries report clashing names).  Hydra runs it for the
``depthbench`` command and for ``initialize_config_module`` (``bench.run``).
An entry point naming a package that cannot be imported is reported by
``bench.registry.load_all``.

This module imports only Hydra and the standard library: Hydra imports every
plug-in module whenever it starts.
"""

from __future__ import annotations

from importlib.metadata import entry_points

from hydra.core.config_search_path import ConfigSearchPath
from hydra.plugins.search_path_plugin import SearchPathPlugin

CONF_GROUP = "depthbench.conf"
"""The entry-point group (the same as ``bench.registry.CONF_GROUP``)."""


def config_packages() -> list[tuple[str, str]]:
    """``(distribution name, config package)`` of every ``depthbench.conf`` entry point, sorted."""
    found = []
    for ep in entry_points(group=CONF_GROUP):
        dist = ep.dist.name if ep.dist is not None else ep.name
        found.append((dist, ep.value.strip()))
    return sorted(found)


class DepthbenchSearchPathPlugin(SearchPathPlugin):
    """Appends ``pkg://<package>`` for every installed ``depthbench.conf`` entry point."""

    def manipulate_search_path(self, search_path: ConfigSearchPath) -> None:
        for dist, package in config_packages():
            search_path.append(provider=f"depthbench-plugin:{dist}", path=f"pkg://{package}")
