"""What ``depthbench --help`` lists: each config group's options (``conf/hydra/help/depthbench.yaml``).

The help page is Hydra's help template; its option lists come from the
resolver ``${depthbench.options:<group>}`` registered here, which reads the
option files of depthbench's ``conf/<group>/`` and of every installed plug-in's
config package, so a new option or plug-in shows up without editing the page.
"""

from __future__ import annotations

from importlib import resources

from omegaconf import OmegaConf

OPTIONS_RESOLVER = "depthbench.options"


def options(group: str) -> str:
    """The options of config group ``group`` (``a | b | c``, sorted), from depthbench and its plug-ins."""
    from hydra_plugins.depthbench_searchpath.depthbench_searchpath import config_packages

    names: set[str] = set()
    for package in ["conf", *(p for _, p in config_packages())]:
        try:
            folder = resources.files(package).joinpath(group)
        except (ModuleNotFoundError, TypeError):
            continue
        if folder.is_dir():
            names |= {f.name.removesuffix(".yaml") for f in folder.iterdir()
                      if f.is_file() and f.name.endswith(".yaml")}
    return " | ".join(sorted(names)) or "(none)"


def register_resolver() -> None:
    """Register ``${depthbench.options:<group>}`` (once)."""
    if not OmegaConf.has_resolver(OPTIONS_RESOLVER):
        OmegaConf.register_new_resolver(OPTIONS_RESOLVER, options)
