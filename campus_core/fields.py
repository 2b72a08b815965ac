"""Declarative config fields and the one function that checks them.

Each field of a config dataclass declares, beside its default, its unit, its range or choices
and where its value comes from (scikit-learn's ``_parameter_constraints`` idea, kept in the
field itself)::

    @dataclass(frozen=True)
    class LidarConfig:
        rate_hz: float = param(50.0, unit="Hz", range=POSITIVE,
                               source="cited: SICK LMS151 datasheet, 25/50 Hz",
                               doc="Scan rate.")

        def __post_init__(self) -> None:
            check_fields(self, "lidar", FusionConfigError)

:func:`check_fields` checks every declared field (type, range, choices; element by element
for tuples and dict values); cross-field rules stay as code after it. The TOML reference in
``docs/`` is generated from the same declarations (:func:`walk`), so the docs, the errors and
the checks cannot disagree.

A source is ``"<kind>: <text>"`` with kind one of :data:`SOURCE_KINDS`:

- ``paper``: the paper's own value (section or equation);
- ``cited``: a publication, datasheet or standard other than the paper;
- ``measured``: measured by this project (what, where);
- ``assumption``: a modelling assumption, named as such;
- ``setting``: not a model parameter but the user's choice for a run (its length, seed,
  which outputs to write); the default is a convenience.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import numbers
import types
import typing
from collections.abc import Callable, Iterator, Sequence
from dataclasses import MISSING, dataclass
from typing import Any, Literal, Protocol

#: The kinds of source a field may cite (the text before the colon).
SOURCE_KINDS = ("paper", "cited", "measured", "assumption", "setting")


class HasNames(Protocol):
    """Anything that lists allowed names (a :class:`campus_core.registry.Registry`)."""

    def names(self) -> tuple[str, ...]: ...


@dataclass(frozen=True)
class Interval:
    """A range of numbers; ``None`` bounds are unbounded.

    Parameters
    ----------
    lo, hi : float or None
    closed : {"both", "left", "right", "neither"}
        Which finite bounds belong to the interval.
    """

    lo: float | None = None
    hi: float | None = None
    closed: Literal["both", "left", "right", "neither"] = "both"

    def __contains__(self, x: float) -> bool:
        if self.lo is not None:
            if x < self.lo or (x == self.lo and self.closed in ("right", "neither")):
                return False
        if self.hi is not None:
            if x > self.hi or (x == self.hi and self.closed in ("left", "neither")):
                return False
        return True

    def __str__(self) -> str:
        lo_in = self.closed in ("both", "left")
        hi_in = self.closed in ("both", "right")
        if self.hi is None and self.lo is not None:
            return f"{'>=' if lo_in else '>'} {_num(self.lo)}"
        if self.lo is None and self.hi is not None:
            return f"{'<=' if hi_in else '<'} {_num(self.hi)}"
        if self.lo is None:
            return "any"
        return f"{'[' if lo_in else '('}{_num(self.lo)}, {_num(self.hi)}{']' if hi_in else ')'}"


def _num(x: float) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


#: x > 0
POSITIVE = Interval(0, None, "neither")
#: x >= 0
NON_NEGATIVE = Interval(0, None, "left")
#: 0 <= x <= 1
PROBABILITY = Interval(0, 1, "both")
#: 0 < x < 1
OPEN_UNIT = Interval(0, 1, "neither")


@dataclass(frozen=True)
class FieldSpec:
    """What a config field declares besides its type and default.

    Attributes
    ----------
    unit : str
        SI unit of the value (``"m"``, ``"s"``, ``"1/min"``, ``"deg"``); ``""`` when it has
        none (a count, a name, a flag).
    source : str
        ``"<kind>: <text>"``, kind in :data:`SOURCE_KINDS`.
    range : Interval or None
        Allowed numbers (each element, for a tuple or a dict's values).
    choices : tuple of str, registry or None
        Allowed names (each element, for a tuple); a registry is read when checked, so names
        registered later are allowed too.
    doc : str
        One line for the generated reference.
    finite : bool
        Numbers must be finite (default).
    """

    unit: str
    source: str
    range: Interval | None = None
    choices: tuple[str, ...] | HasNames | None = None
    doc: str = ""
    finite: bool = True

    def choice_names(self) -> tuple[str, ...] | None:
        """The allowed names now (None when the field has no choices)."""
        if self.choices is None:
            return None
        if isinstance(self.choices, tuple):
            return self.choices
        return tuple(self.choices.names())

    @property
    def source_kind(self) -> str:
        """The source's kind (the text before its colon)."""
        return self.source.split(":", 1)[0].strip()


def param(default: Any = MISSING, *, unit: str, source: str,
          range: Interval | None = None,
          choices: Sequence[str] | HasNames | None = None, doc: str = "",
          finite: bool = True, default_factory: Callable[[], Any] | Any = MISSING) -> Any:
    """A dataclass field that declares its unit, range or choices and source.

    Parameters
    ----------
    default : any
        The default value (or give ``default_factory``).
    unit, source, range, choices, doc, finite
        See :class:`FieldSpec`.
    default_factory : callable, optional

    Returns
    -------
    dataclasses.Field
    """
    kind = source.split(":", 1)[0].strip() if ":" in source else ""
    if kind not in SOURCE_KINDS or not source.split(":", 1)[1].strip():
        raise ValueError(f"a field's source must be '<kind>: <text>' with kind one of "
                         f"{', '.join(SOURCE_KINDS)}; got {source!r}")
    if choices is not None and not hasattr(choices, "names"):
        choices = tuple(choices)
    spec = FieldSpec(unit, source, range, choices, doc, finite)
    if default_factory is not MISSING:
        return dataclasses.field(default_factory=default_factory, metadata={"spec": spec})
    return dataclasses.field(default=default, metadata={"spec": spec})


def spec_of(cls: Any, name: str) -> FieldSpec | None:
    """The declared spec of field ``name`` of a config class (or instance); None if none."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            return f.metadata.get("spec")
    raise KeyError(f"{getattr(cls, '__name__', type(cls).__name__)} has no field {name!r}")


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _optional(tp: Any) -> tuple[Any, bool]:
    """(the type without None, whether None is allowed)."""
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        none = len(args) < len(typing.get_args(tp))
        return (args[0] if len(args) == 1 else tp), none
    return tp, False


def _expected(tp: Any, spec: FieldSpec) -> str:
    """What a value of this field must be, in words (for messages and the reference)."""
    names = spec.choice_names()
    if names is None and typing.get_origin(tp) is Literal:
        names = typing.get_args(tp)
    if names is not None:
        return f"one of {', '.join(repr(n) for n in names)}"
    base = {float: "a number", int: "an integer", bool: "true or false",
            str: "a string"}.get(tp, getattr(tp, "__name__", str(tp)))
    if spec.range is not None:
        r = str(spec.range)
        base += f" {r}" if r[0] in "<>" else f" in {r}"
    if spec.unit:
        base += f" ({spec.unit})"
    return base


def _scalar_ok(tp: Any, v: Any, spec: FieldSpec) -> bool:
    names = spec.choice_names()
    if names is not None:
        return isinstance(v, str) and v in names
    if typing.get_origin(tp) is Literal:
        return v in typing.get_args(tp)
    if tp is bool:
        return isinstance(v, bool)
    if tp in (int, float):
        # numbers.Integral / Real: numpy's number scalars (a sweep's np.int64 seed) count too;
        # numpy's bool is neither, like Python's bool is refused below
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            return False
        if tp is int and not isinstance(v, numbers.Integral):
            return False
        if spec.finite and not math.isfinite(v):
            return False
        return spec.range is None or v in spec.range
    if tp is str:
        return isinstance(v, str)
    return True


def _problem(tp: Any, v: Any, spec: FieldSpec) -> str | None:
    """None when ``v`` satisfies the field, else what was expected."""
    tp, none_ok = _optional(tp)
    if v is None:
        return None if none_ok else _expected(tp, spec)
    origin = typing.get_origin(tp)
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(v, tuple | list):
            return f"an array of {_expected(args[0], spec)}"
        if len(args) == 2 and args[1] is Ellipsis:
            elems = [args[0]] * len(v)
        elif len(v) != len(args):
            return f"{len(args)} values, each {_expected(args[0], spec)}"
        else:
            elems = list(args)
        for a, x in zip(elems, v, strict=True):
            if not _scalar_ok(a, x, spec):
                return f"an array of {_expected(a, spec)}"
        return None
    if origin is dict:
        _, vt = typing.get_args(tp)
        if not isinstance(v, dict):
            return "a table"
        bad = [x for x in v.values() if not _scalar_ok(vt, x, spec)]
        return f"a table of {_expected(vt, spec)}" if bad else None
    if dataclasses.is_dataclass(tp):
        return None  # a section validates itself
    return None if _scalar_ok(tp, v, spec) else _expected(tp, spec)


def check_fields(obj: Any, where: str,
                 error: Callable[[str], Exception] = ValueError) -> None:
    """Check every declared field of a config dataclass instance.

    Parameters
    ----------
    obj : dataclass instance
    where : str
        The section's name in messages (``"walkers"``, ``"perception.fusion.lidar"``).
    error : callable
        Builds the exception from the message (each package raises its own error type).

    Raises
    ------
    Exception
        ``error("<where>.<field>: expected <what>, got <value>")`` for the first field that
        breaks its declaration.
    """
    hints = _hints(type(obj))
    for f in dataclasses.fields(obj):
        spec = f.metadata.get("spec")
        if spec is None:
            continue
        v = getattr(obj, f.name)
        want = _problem(hints[f.name], v, spec)
        if want is not None:
            key = f"{where}.{f.name}" if where else f.name
            raise error(f"{key}: expected {want}, got {v!r}")


@dataclass(frozen=True)
class Row:
    """One field of the generated reference.

    Attributes
    ----------
    key : str
        Dotted TOML key (``"perception.fusion.lidar.rate_hz"``).
    type : str
    default : Any
    spec : FieldSpec or None
        None for a field that declares nothing (the reference test fails on it).
    """

    key: str
    type: str
    default: Any
    spec: FieldSpec | None

    @property
    def allowed(self) -> str:
        """The range or choices in words."""
        if self.spec is None:
            return ""
        names = self.spec.choice_names()
        if names is not None:
            return ", ".join(names)
        return str(self.spec.range) if self.spec.range is not None else "any"


def _type_name(tp: Any) -> str:
    tp, none_ok = _optional(tp)
    origin = typing.get_origin(tp)
    if origin is tuple:
        args = typing.get_args(tp)
        name = (f"array of {_type_name(args[0])}" if len(args) == 2 and args[1] is Ellipsis
                else f"[{', '.join(_type_name(a) for a in args)}]")
    elif origin is dict:
        name = f"table of {_type_name(typing.get_args(tp)[1])}"
    elif origin is Literal:
        name = "string"
    else:
        name = {float: "number", int: "integer", bool: "boolean", str: "string"}.get(
            tp, getattr(tp, "__name__", str(tp)))
    return f"{name} or none" if none_ok else name


def walk(cls: type, prefix: str = "") -> Iterator[Row]:
    """Every leaf field of a (nested) config dataclass, sections first-to-last in field
    order, as :class:`Row` with its dotted key."""
    hints = _hints(cls)
    for f in dataclasses.fields(cls):
        tp = hints[f.name]
        key = f"{prefix}.{f.name}" if prefix else f.name
        inner, _ = _optional(tp)
        if dataclasses.is_dataclass(inner) and isinstance(inner, type) \
                and f.metadata.get("spec") is None:
            yield from walk(inner, key)
            continue
        default = (f.default if f.default is not MISSING
                   else f.default_factory() if f.default_factory is not MISSING else None)
        yield Row(key, _type_name(tp), default, f.metadata.get("spec"))
