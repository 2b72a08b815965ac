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
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar, overload

T = TypeVar("T")


class UnknownNameError(KeyError):
    """A name that no entry of the registry has; the message lists the known names."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


@dataclass(frozen=True)
class Entry(Generic[T]):
    """One registered component.

    Attributes
    ----------
    name : str
        The name users give.
    obj : T
        The class or factory.
    summary : str
        One line for ``--help`` and the docs (default: the first line of the entry's
        docstring).
    """

    name: str
    obj: T
    summary: str


class Registry(Generic[T]):
    """Names -> components of one kind.

    Parameters
    ----------
    kind : str
        What the entries are, for messages (``"shuttle policy"``).
    """

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, Entry[T]] = {}

    @overload
    def register(self, name: str, obj: None = None, *, summary: str = "",
                 replace: bool = False) -> Callable[[T], T]: ...

    @overload
    def register(self, name: str, obj: T, *, summary: str = "",
                 replace: bool = False) -> T: ...

    def register(self, name: str, obj: T | None = None, *, summary: str = "",
                 replace: bool = False) -> T | Callable[[T], T]:
        """Register ``obj`` under ``name`` (as a decorator when ``obj`` is omitted).

        Parameters
        ----------
        name : str
            A non-empty name without whitespace.
        obj : T, optional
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

        def add(o: T) -> T:
            if name in self._entries and not replace and self._entries[name].obj is not o:
                raise ValueError(f"a {self.kind} named {name!r} is already registered "
                                 f"({self._entries[name].obj!r}); pass replace=True to "
                                 "replace it")
            doc = (getattr(o, "__doc__", None) or "").strip().splitlines()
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
        try:
            return self._entries[name].obj
        except KeyError:
            raise UnknownNameError(f"unknown {self.kind} {name!r}; known: "
                                   f"{', '.join(self._entries)}") from None

    def names(self) -> tuple[str, ...]:
        """Every registered name, in registration order."""
        return tuple(self._entries)

    def entries(self) -> tuple[Entry[T], ...]:
        """Every entry (name, object, summary), in registration order."""
        return tuple(self._entries.values())

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        return f"Registry({self.kind!r}: {', '.join(self._entries)})"
