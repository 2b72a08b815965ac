"""Named registries: one per kind of component a user can add.

A registry maps a name (what a scenario file, a CLI flag or a study names) to an entry (a
class or a factory). The package that owns the kind creates the registry and registers its
built-in entries beside it; config validation, the CLI's choices and the docs read the names
from it, so adding a component is one new class plus one registration line::

    from campus_scenario.policies import POLICIES

    @POLICIES.register("always_right")
    class AlwaysRight:
        ...

or ``POLICIES.register("always_right", AlwaysRight)``. The order of registration is the order
of :meth:`Registry.names` (built-ins first), so generated choices and docs are stable.

Components that live outside the project reach every process that consults a registry
(``campus-mod`` itself, and the spawned workers of a study) in two ways, both read on the
registry's first use in a process:

- an installed package declares Python entry points in the group ``campus_mod.<group>``
  (``[project.entry-points."campus_mod.policies"] always_right = "mypkg.turns:AlwaysRight"``);
- the environment variable ``CAMPUS_MOD_PLUGINS`` names modules (comma-separated) to import,
  each registering what it adds (``CAMPUS_MOD_PLUGINS=my_policies campus-mod run --policy
  always_right``).

A built-in may be registered by reference, ``"package.module:attribute"``, with its summary:
its module is imported the first time the entry is asked for (:meth:`Registry.get`). The
registry module then imports none of its entries, so a config module can read the names for
its choices without importing (or forming an import cycle with) the code behind them, and
``--help`` does not import the compiled perception kernels.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import os
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from typing import Generic, TypeVar, overload

T = TypeVar("T")


#: Environment variable naming modules to import (comma-separated) before any registry is read.
PLUGINS_ENV = "CAMPUS_MOD_PLUGINS"
_plugins_imported = False


class PluginError(ValueError):
    """A plugin module or entry point that cannot be loaded (one line: which and why)."""


def import_plugins() -> None:
    """Import the modules named in ``$CAMPUS_MOD_PLUGINS``, once per process.

    Raises
    ------
    PluginError
        Naming the module and the import's own error.
    """
    global _plugins_imported
    if _plugins_imported:
        return
    _plugins_imported = True
    for name in filter(None, (m.strip() for m in os.environ.get(PLUGINS_ENV, "").split(","))):
        try:
            importlib.import_module(name)
        except Exception as exc:  # any failure of the user's module is reported the same way
            raise PluginError(f"{PLUGINS_ENV}: cannot import {name!r} "
                              f"({type(exc).__name__}: {exc})") from None


class UnknownNameError(KeyError, ValueError):
    """A name that no entry of the registry has; the message lists the known names.

    Both a ``KeyError`` (a missing key) and a ``ValueError`` (a bad value a user gave), so
    callers that check a user's value catch it as the latter."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


@dataclass(frozen=True)
class Entry(Generic[T]):
    """One registered component.

    Attributes
    ----------
    name : str
        The name users give.
    obj : T or str
        The class or factory, or a ``"module:attribute"`` reference not yet imported.
    summary : str
        One line for ``--help`` and the docs (default: the first line of the entry's
        docstring).
    """

    name: str
    obj: T | str
    summary: str


class Registry(Generic[T]):
    """Names -> components of one kind.

    Parameters
    ----------
    kind : str
        What the entries are, for messages (``"shuttle policy"``).
    group : str, optional
        Entry-point group suffix: installed packages add entries under
        ``campus_mod.<group>``. None: no entry points.
    """

    def __init__(self, kind: str, group: str | None = None) -> None:
        self.kind = kind
        self.group = group
        self._entries: dict[str, Entry[T]] = {}
        self._discovered = False

    def _discover(self) -> None:
        """Add installed entry points and import ``$CAMPUS_MOD_PLUGINS``, once."""
        if self._discovered:
            return
        self._discovered = True
        if self.group is not None:
            for ep in importlib.metadata.entry_points(group=f"campus_mod.{self.group}"):
                if ep.name not in self._entries:
                    self.register(ep.name, ep.value, summary=f"from {ep.value}")
        import_plugins()

    @overload
    def register(self, name: str, obj: None = None, *, summary: str = "",
                 replace: bool = False) -> Callable[[T], T]: ...

    @overload
    def register(self, name: str, obj: T, *, summary: str = "",
                 replace: bool = False) -> T: ...

    @overload
    def register(self, name: str, obj: str, *, summary: str = "",
                 replace: bool = False) -> str: ...

    def register(self, name: str, obj: T | str | None = None, *, summary: str = "",
                 replace: bool = False) -> T | str | Callable[[T], T]:
        """Register ``obj`` under ``name`` (as a decorator when ``obj`` is omitted).

        Parameters
        ----------
        name : str
            A non-empty name without whitespace.
        obj : T or str, optional
            The entry, or a ``"module:attribute"`` reference (attribute may be dotted) that
            is imported on first use.
        summary : str
            One line for help texts; default the first line of ``obj``'s docstring.
        replace : bool
            Allow replacing an entry of the same name (otherwise that is an error, so two
            components cannot silently claim one name).

        Returns
        -------
        T or decorator
            ``obj`` itself, so the decorator leaves the class unchanged.
        """
        if not name or any(c.isspace() for c in name):
            raise ValueError(f"{self.kind} name must be non-empty without spaces, got {name!r}")

        if isinstance(obj, str) and ":" not in obj:
            raise ValueError(f"a reference must be 'module:attribute', got {obj!r}")

        def add(o: T | str) -> T | str:
            if name in self._entries and not replace and self._entries[name].obj is not o:
                raise ValueError(f"a {self.kind} named {name!r} is already registered "
                                 f"({self._entries[name].obj!r}); pass replace=True to "
                                 "replace it")
            doc = ("" if isinstance(o, str)
                   else (getattr(o, "__doc__", None) or "")).strip().splitlines()
            self._entries[name] = Entry(name, o, summary or (doc[0] if doc else ""))
            return o

        return add if obj is None else add(obj)

    def unregister(self, name: str) -> None:
        """Remove ``name`` (tests that register a toy entry remove it again)."""
        self._entries.pop(name, None)

    def get(self, name: str) -> T:
        """The entry called ``name``.

        Raises
        ------
        UnknownNameError
            Naming the unknown name and every known one.
        """
        self._discover()
        try:
            entry = self._entries[name]
        except KeyError:
            raise UnknownNameError(f"unknown {self.kind} {name!r}; known: "
                                   f"{', '.join(self._entries)}") from None
        if isinstance(entry.obj, str):
            module, attr = entry.obj.split(":", 1)
            obj: object = importlib.import_module(module)
            for part in attr.split("."):
                obj = getattr(obj, part)
            entry = replace(entry, obj=obj)
            self._entries[name] = entry
        return entry.obj  # type: ignore[return-value]

    def names(self) -> tuple[str, ...]:
        """Every registered name, in registration order."""
        self._discover()
        return tuple(self._entries)

    def entries(self) -> tuple[Entry[T], ...]:
        """Every entry (name, object or reference, summary), in registration order."""
        self._discover()
        return tuple(self._entries.values())

    def __contains__(self, name: object) -> bool:
        self._discover()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        self._discover()
        return iter(self._entries)

    def __len__(self) -> int:
        self._discover()
        return len(self._entries)

    def __repr__(self) -> str:
        return f"Registry({self.kind!r}: {', '.join(self._entries)})"
