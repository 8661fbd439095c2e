"""Name-to-class registries for guidance laws, controllers and estimators.

Built-in plug-ins register themselves with a decorator::

    @GUIDANCE.register("proposed")
    class ProposedGuidance(Guidance): ...

Plug-ins from other packages declare an entry point in the group of their kind
(``depthbench.guidance``, ``depthbench.controllers``, ``depthbench.estimators``):
the entry point's name is the registered name, its value the class, e.g. in the
plug-in's ``pyproject.toml``::

    [project.entry-points."depthbench.controllers"]
    mine = "my_package.mine:MyController"

The Python API accepts either a registered name or a class (as SciPy's
``solve_ivp(method=...)``).  This module imports nothing from the plug-in
packages until a registry is first asked for its names: :func:`load_all` then
imports the built-ins and the entry points, once.  A name clash or a plug-in
that cannot be loaded raises :class:`PluginError` naming the package and the
entry point.
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Callable, Iterable, Iterator
from importlib.metadata import EntryPoint, entry_points

from bench.plugin import Controller, Estimator, Guidance

#: entry-point group naming a plug-in package's Hydra config package (see ``hydra_plugins``)
CONF_GROUP = "depthbench.conf"


class PluginError(Exception):
    """An installed plug-in cannot be used: a name clash, an import error or a wrong base class."""


def _origin(ep: EntryPoint) -> str:
    """``package 'x' (entry point 'name = value' in group 'g')`` for error messages."""
    dist = ep.dist.name if ep.dist is not None else "<unknown package>"
    return f"package {dist!r} (entry point '{ep.name} = {ep.value}' in group {ep.group!r})"


class Registry:
    """A mapping from names to plug-in classes of one kind.

    Parameters
    ----------
    kind : str
        The kind, as used in messages and config groups (``"controller"``).
    package : str
        The built-in package whose import registers the built-ins.
    group : str
        The entry-point group of plug-ins from other packages.
    base : type
        The base class every plug-in of this kind derives from.
    """

    def __init__(self, kind: str, package: str, group: str, base: type) -> None:
        self.kind = kind
        self.package = package
        self.group = group
        self.base = base
        self._classes: dict[str, type] = {}
        self._origins: dict[str, str] = {}

    def register(self, name: str) -> Callable[[type], type]:
        """Class decorator adding ``cls`` under ``name`` (the built-ins' way; also works in a notebook)."""

        def deco(cls: type) -> type:
            where = f"{cls.__module__}.{cls.__qualname__}"
            builtin = self._is_builtin_class(cls)
            self._add(name, cls, f"built-in {where}" if builtin else f"class {where} (registered in code)")
            return cls

        return deco

    def unregister(self, name: str) -> None:
        """Remove a name registered in code (a notebook's or a test's class); built-ins stay."""
        if self._origins.get(name, "").startswith("class "):
            del self._classes[name], self._origins[name]

    def _add(self, name: str, cls: type, origin: str) -> None:
        if name in self._classes and self._classes[name] is not cls:
            raise PluginError(f"{self.kind} {name!r} of {origin} clashes with the {self.kind} of the same "
                              f"name from {self._origins[name]}; rename one of them")
        self._classes[name] = cls
        self._origins[name] = origin
        cls.name = name

    def add_entry_points(self, eps: Iterable[EntryPoint]) -> None:
        """Load and register plug-ins from entry points, with a clear error for a broken one."""
        for ep in sorted(eps, key=lambda e: (e.name, e.value)):
            origin = _origin(ep)
            try:
                cls = ep.load()
            except Exception as exc:
                raise PluginError(f"{self.kind} plug-in {ep.name!r} of {origin} cannot be loaded: "
                                  f"{type(exc).__name__}: {exc}") from None
            if not (isinstance(cls, type) and issubclass(cls, self.base)):
                raise PluginError(f"{self.kind} plug-in {ep.name!r} of {origin} is {cls!r}, not a subclass "
                                  f"of {self.base.__module__}.{self.base.__name__}")
            self._add(ep.name, cls, origin)

    def names(self) -> list[str]:
        """Sorted registered names (built-ins and installed plug-ins)."""
        load_all()
        return sorted(self._classes)

    def matrix_names(self) -> list[str]:
        """Sorted names whose class joins ``+experiment=matrix`` (``in_matrix = True``)."""
        load_all()
        return sorted(n for n, cls in self._classes.items() if getattr(cls, "in_matrix", True))

    def targets(self) -> list[str]:
        """The ``_target_`` of every registered class (``module.QualName``), sorted (the allowlist)."""
        load_all()
        return sorted({f"{cls.__module__}.{cls.__qualname__}" for cls in self._classes.values()})

    def name_of_target(self, target: str) -> str:
        """The registered name of the class whose ``_target_`` is ``target`` (nothing is imported)."""
        load_all()
        for name, cls in self._classes.items():
            if f"{cls.__module__}.{cls.__qualname__}" == target:
                return name
        raise ValueError(f"{self.kind}._target_={target!r} is not a registered {self.kind}; "
                         f"valid ones are {self.targets()}")

    def is_builtin(self, name: str) -> bool:
        """Whether ``name`` is one of depthbench's own plug-ins (not an installed package's)."""
        return self._is_builtin_class(self.get(name))

    def _is_builtin_class(self, cls: type) -> bool:
        return cls.__module__.startswith(f"{self.package}.")

    def origin(self, name: str) -> str:
        """Where ``name`` comes from: a built-in module or an installed package's entry point."""
        self.get(name)
        return self._origins[name]

    def get(self, name_or_class: str | type) -> type:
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


GUIDANCE = Registry("guidance", "guidance", "depthbench.guidance", Guidance)
CONTROLLERS = Registry("controller", "controllers", "depthbench.controllers", Controller)
ESTIMATORS = Registry("estimator", "estimators", "depthbench.estimators", Estimator)
#: the registries by config group
REGISTRIES = {"guidance": GUIDANCE, "controller": CONTROLLERS, "estimator": ESTIMATORS}

_loaded = False
_error: PluginError | None = None


def load_all() -> None:
    """Register the built-ins and every installed plug-in (once; a failure is raised at every call)."""
    global _loaded, _error
    if _error is not None:
        raise _error
    if _loaded:
        return
    _loaded = True
    try:
        for reg in REGISTRIES.values():
            importlib.import_module(reg.package)
        for reg in REGISTRIES.values():
            reg.add_entry_points(entry_points(group=reg.group))
        check_config_packages(entry_points(group=CONF_GROUP))
    except PluginError as exc:
        _error = exc
        raise


def check_config_packages(eps: Iterable[EntryPoint]) -> None:
    """Each ``depthbench.conf`` entry point must name an importable package (Hydra's search path)."""
    for ep in eps:
        try:
            found = importlib.util.find_spec(ep.value) is not None
        except (ImportError, ValueError) as exc:
            raise PluginError(f"config package of {_origin(ep)} cannot be found: {exc}") from None
        if not found:
            raise PluginError(f"config package {ep.value!r} of {_origin(ep)} is not importable")


def matrix_list(kind: str) -> str:
    """Comma-separated :meth:`Registry.matrix_names` of ``kind`` (the ``depthbench.matrix`` resolver)."""
    if kind not in REGISTRIES:
        raise ValueError(f"depthbench.matrix: unknown kind {kind!r}; valid ones are {sorted(REGISTRIES)}")
    return ",".join(REGISTRIES[kind].matrix_names())
