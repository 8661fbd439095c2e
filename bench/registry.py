"""Name-to-class registries for guidance laws, controllers and estimators.

Plug-ins register themselves with a decorator::

    @GUIDANCE.register("proposed")
    class ProposedGuidance(Guidance): ...

and the Python API accepts either a registered name or a class (as SciPy's
``solve_ivp(method=...)``).  This module imports nothing from the plug-in
packages; :func:`load_all` imports them so that every built-in is registered.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator


class Registry:
    """A mapping from names to plug-in classes of one kind."""

    def __init__(self, kind: str, package: str) -> None:
        self.kind = kind
        self.package = package
        self._classes: dict[str, type] = {}

    def register(self, name: str):
        """Class decorator adding ``cls`` under ``name``."""

        def deco(cls: type) -> type:
            if name in self._classes and self._classes[name] is not cls:
                raise ValueError(f"{self.kind} {name!r} is already registered")
            self._classes[name] = cls
            cls.name = name
            return cls

        return deco

    def names(self) -> list[str]:
        """Sorted registered names."""
        load_all()
        return sorted(self._classes)

    def get(self, name_or_class) -> type:
        """Resolve a name or a class to a class, listing valid names on failure."""
        if isinstance(name_or_class, type):
            return name_or_class
        load_all()
        try:
            return self._classes[name_or_class]
        except (KeyError, TypeError):
            raise ValueError(
                f"unknown {self.kind} {name_or_class!r}; valid ones are {self.names()}"
            ) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __contains__(self, name: object) -> bool:
        load_all()
        return name in self._classes


GUIDANCE = Registry("guidance", "guidance")
CONTROLLERS = Registry("controller", "controllers")
ESTIMATORS = Registry("estimator", "estimators")

_loaded = False


def load_all() -> None:
    """Import the built-in plug-in packages so that they register themselves."""
    global _loaded
    if _loaded:
        return
    _loaded = True
    for reg in (GUIDANCE, CONTROLLERS, ESTIMATORS):
        importlib.import_module(reg.package)
