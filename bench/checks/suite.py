"""The list of conformance checks and how to add one (:func:`check`).

:data:`CHECKS` holds every named check in the order :func:`bench.checks.check_plugin`
runs them; :mod:`bench.checks.contract` and :mod:`bench.checks.behaviour`
fill it when :mod:`bench.checks` is imported.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable
from typing import Any

from bench.plugin import Controller, Estimator, Guidance

PLUGIN_BASES = {"guidance": Guidance, "controller": Controller, "estimator": Estimator}
"""The base class of each plug-in kind."""


class PluginCheckError(AssertionError):
    """A plug-in failed a conformance check; the message names the check and the reason."""

    def __init__(self, check: str, plugin: str, reason: str) -> None:
        super().__init__(f"{plugin} failed check {check!r}: {reason}")
        self.check = check
        self.plugin = plugin
        self.reason = reason


class CheckSkipped(Exception):
    """Raised by a check that does not apply to the plug-in (e.g. sign convention of an open-loop law)."""


@dataclasses.dataclass(frozen=True)
class Check:
    """One named conformance check.

    Attributes
    ----------
    name : str
        Short name, quoted in :class:`PluginCheckError` messages.
    kinds : tuple of str
        The kinds it applies to (``"guidance"``, ``"controller"``, ``"estimator"``).
    func : callable
        ``func(ctx)``: fails with ``AssertionError`` (or :func:`Context.fail`), skips with
        :class:`CheckSkipped`.
    """

    name: str
    kinds: tuple[str, ...]
    func: Callable[[Any], None]


#: every check, run in this order by :func:`check_plugin`
CHECKS: list[Check] = []


def check(name: str, kinds: Iterable[str] = tuple(PLUGIN_BASES)) -> Callable[[Callable], Callable]:
    """Decorator appending ``func(ctx)`` to :data:`CHECKS` under ``name``.

    Example (a check another module adds)::

        @check("my_property", kinds=("controller",))
        def check_my_property(ctx: Context) -> None:
            out, _ = ctx.run(ctx.make(), ctx.inputs(4))
            assert ..., "why it failed"
    """
    kinds = tuple(kinds)
    unknown = set(kinds) - set(PLUGIN_BASES)
    if unknown:
        raise ValueError(f"unknown plug-in kinds {sorted(unknown)}; valid ones are {sorted(PLUGIN_BASES)}")

    def deco(func: Callable[[Any], None]) -> Callable[[Any], None]:
        if any(c.name == name for c in CHECKS):
            raise ValueError(f"a conformance check named {name!r} already exists")
        CHECKS.append(Check(name, kinds, func))
        return func

    return deco
