"""Hydra plug-in of depthbench: the config folders of installed depthbench plug-in packages.

Hydra discovers search-path plug-ins only in the ``hydra_plugins`` namespace
package, so this small package lives there; it ships with depthbench.
"""
