"""campus_core.fields: Interval edges, param's declaration, check_fields on every kind of
field, walk over nested config dataclasses."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import pytest

from campus_core import Interval, Registry, check_fields, param, spec_of
from campus_core.fields import NON_NEGATIVE, OPEN_UNIT, POSITIVE, PROBABILITY, walk


@pytest.mark.parametrize("interval, inside, outside", [
    (Interval(0, 1, "both"), [0, 0.5, 1], [-1e-12, 1 + 1e-12]),
    (Interval(0, 1, "left"), [0, 0.999], [1, -0.1]),
    (Interval(0, 1, "right"), [1e-12, 1], [0, 1.1]),
    (Interval(0, 1, "neither"), [0.5], [0, 1]),
    (POSITIVE, [1e-300, 1e300, math.inf], [0, -1]),
    (NON_NEGATIVE, [0, 5], [-1e-300]),
    (PROBABILITY, [0, 1], [-0.01, 1.01]),
    (OPEN_UNIT, [0.01, 0.99], [0, 1]),
    (Interval(None, 3, "right"), [-1e9, 3], [3.01]),
    (Interval(), [-math.inf, 0, math.inf], []),
])
def test_interval_edges(interval, inside, outside):
    assert all(x in interval for x in inside)
    assert not any(x in interval for x in outside)


@pytest.mark.parametrize("interval, text", [
    (Interval(0, 1, "both"), "[0, 1]"), (Interval(0, 1, "left"), "[0, 1)"),
    (Interval(0, 1, "right"), "(0, 1]"), (Interval(0, 1, "neither"), "(0, 1)"),
    (POSITIVE, "> 0"), (NON_NEGATIVE, ">= 0"), (Interval(None, 2.5, "right"), "<= 2.5"),
    (Interval(None, 2, "neither"), "< 2"), (Interval(), "any"),
    (Interval(0.5, 1e6), "[0.5, 1e+06]"),
])
def test_interval_text(interval, text):
    assert str(interval) == text


@pytest.mark.parametrize("source", ["", "paper", "guess: a number", "paper:", "paper:   ",
                                    "Moussaid et al. 2010"])
def test_param_refuses_a_malformed_source(source):
    with pytest.raises(ValueError, match="'<kind>: <text>'"):
        param(1.0, unit="m", source=source)


def test_param_declares_and_keeps_the_default():
    @dataclass(frozen=True)
    class C:
        a_m: float = param(2.0, unit="m", range=POSITIVE, source="cited: a datasheet",
                           doc="A length.")
        names: tuple[str, ...] = param(default_factory=tuple, unit="",
                                       source="setting: none", choices=["x", "y"])

    c = C()
    assert (c.a_m, c.names) == (2.0, ())
    spec = spec_of(C, "a_m")
    assert (spec.unit, spec.range, spec.doc, spec.source_kind) == ("m", POSITIVE, "A length.",
                                                                   "cited")
    assert spec_of(C, "names").choices == ("x", "y")  # any sequence becomes a tuple
    with pytest.raises(KeyError, match="C has no field 'b'"):
        spec_of(C, "b")


REG: Registry[object] = Registry("thing")
REG.register("first", object)


@dataclass(frozen=True)
class Sample:
    """Every kind of field check_fields handles."""

    rate_hz: float = param(1.0, unit="Hz", range=POSITIVE, source="assumption: x")
    count: int = param(1, unit="", range=Interval(1, 8), source="setting: x")
    flag: bool = param(True, unit="", source="setting: x")
    name: str = param("a", unit="", source="setting: x")
    mode: str = param("df", unit="", choices=("df", "mlf"), source="setting: x")
    kind: Literal["p", "q"] = param("p", unit="", source="setting: x")
    thing: str = param("first", unit="", choices=REG, source="setting: x")
    probs: tuple[float, ...] = param((1.0,), unit="", range=PROBABILITY, source="setting: x")
    pair_m: tuple[float, float] = param((1.0, 2.0), unit="m", range=NON_NEGATIVE,
                                        source="setting: x")
    paces: dict[str, float] = param(default_factory=dict, unit="m/s", range=POSITIVE,
                                    source="setting: x")
    cap_m: float | None = param(None, unit="m", range=POSITIVE, source="setting: x")
    free: float = 0.0  # not declared: not checked
    tolerant: float = param(1.0, unit="", source="setting: x", finite=False)

    def __post_init__(self) -> None:
        check_fields(self, "sample", ValueError)


@pytest.mark.parametrize("changes, message", [
    ({"rate_hz": 0}, "sample.rate_hz: expected a number > 0 (Hz), got 0"),
    ({"rate_hz": math.inf}, "sample.rate_hz: expected a number > 0 (Hz), got inf"),
    ({"rate_hz": math.nan}, "sample.rate_hz: expected a number > 0 (Hz), got nan"),
    ({"rate_hz": True}, "sample.rate_hz: expected a number > 0 (Hz), got True"),
    ({"rate_hz": "1"}, "sample.rate_hz: expected a number > 0 (Hz), got '1'"),
    ({"count": 9}, "sample.count: expected an integer in [1, 8], got 9"),
    ({"count": 2.0}, "sample.count: expected an integer in [1, 8], got 2.0"),
    ({"flag": 1}, "sample.flag: expected true or false, got 1"),
    ({"name": 3}, "sample.name: expected a string, got 3"),
    ({"mode": "best"}, "sample.mode: expected one of 'df', 'mlf', got 'best'"),
    ({"kind": "r"}, "sample.kind: expected one of 'p', 'q', got 'r'"),
    ({"thing": "second"}, "sample.thing: expected one of 'first', got 'second'"),
    ({"probs": (0.5, 1.5)}, "sample.probs: expected an array of a number in [0, 1], got "
     "(0.5, 1.5)"),
    ({"probs": 0.5}, "sample.probs: expected an array of a number in [0, 1], got 0.5"),
    ({"pair_m": (1.0,)}, "sample.pair_m: expected 2 values, each a number >= 0 (m), got "
     "(1.0,)"),
    ({"pair_m": (1.0, -2.0)}, "sample.pair_m: expected an array of a number >= 0 (m)"),
    ({"paces": {"a": 1.0, "b": -1.0}}, "sample.paces: expected a table of a number > 0 "
     "(m/s), got {'a': 1.0, 'b': -1.0}"),
    ({"paces": [1.0]}, "sample.paces: expected a table, got [1.0]"),
    ({"cap_m": 0.0}, "sample.cap_m: expected a number > 0 (m), got 0.0"),
])
def test_check_fields_names_the_field_and_what_was_expected(changes, message):
    with pytest.raises(ValueError) as exc:
        Sample(**changes)
    assert str(exc.value).startswith(message), str(exc.value)
    assert "\n" not in str(exc.value)


def test_check_fields_accepts_every_valid_value():
    Sample()
    Sample(rate_hz=2, count=8, flag=False, mode="mlf", kind="q", probs=[0.0, 1.0],
           pair_m=[0, 0], paces={"a": 1}, cap_m=None, free=-math.inf, tolerant=math.inf)
    Sample(cap_m=3.0)


def test_registry_choices_are_read_when_checked():
    REG.register("second", dict)
    try:
        assert Sample(thing="second").thing == "second"
    finally:
        REG.unregister("second")
    with pytest.raises(ValueError, match="expected one of 'first'"):
        Sample(thing="second")


def test_check_fields_raises_the_callers_error_type():
    class MyError(ValueError):
        pass

    @dataclass(frozen=True)
    class D:
        x: float = param(1.0, unit="", range=POSITIVE, source="setting: x")

        def __post_init__(self) -> None:
            check_fields(self, "", MyError)

    with pytest.raises(MyError, match=r"^x: expected a number > 0, got -1$"):
        D(x=-1)


@dataclass(frozen=True)
class Leaf:
    depth_m: float = param(1.0, unit="m", source="assumption: x", doc="Depth.")


@dataclass(frozen=True)
class Middle:
    leaf: Leaf = field(default_factory=Leaf)
    labels: tuple[str, ...] = param(("a",), unit="", source="setting: x")


@dataclass(frozen=True)
class Top:
    n: int = param(2, unit="", source="setting: x")
    middle: Middle = field(default_factory=Middle)
    maybe: Leaf | None = None
    plain: str = "undeclared"
    table: dict[str, float] = param(default_factory=dict, unit="", source="setting: x")


def test_walk_yields_every_leaf_with_its_dotted_key():
    rows = list(walk(Top))
    assert [r.key for r in rows] == ["n", "middle.leaf.depth_m", "middle.labels",
                                     "maybe.depth_m", "plain", "table"]
    by = {r.key: r for r in rows}
    assert (by["n"].type, by["n"].default) == ("integer", 2)
    assert by["middle.leaf.depth_m"].spec.doc == "Depth."
    assert (by["middle.labels"].type, by["middle.labels"].default) == ("array of string",
                                                                       ("a",))
    assert by["plain"].spec is None and by["plain"].allowed == ""
    assert (by["table"].type, by["table"].default) == ("table of number", {})
    assert by["middle.leaf.depth_m"].allowed == "any"
    assert [r.key for r in walk(Middle, "perception.x")] == ["perception.x.leaf.depth_m",
                                                             "perception.x.labels"]


def test_row_allowed_names_choices_and_ranges():
    rows = {r.key: r for r in walk(Sample)}
    assert rows["mode"].allowed == "df, mlf"
    assert rows["thing"].allowed == ", ".join(REG.names())
    assert rows["count"].allowed == "[1, 8]"
    assert rows["cap_m"].type == "number or none"
    assert rows["pair_m"].type == "[number, number]"
    assert rows["kind"].type == "string"


def test_numpy_numbers_are_numbers_and_numpy_bools_are_not():
    import numpy as np

    s = Sample(rate_hz=np.float32(2.0), count=np.int64(3), paces={"a": np.float64(1.0)})
    assert s.count == 3
    with pytest.raises(ValueError, match=r"sample\.count: expected an integer"):
        Sample(count=np.float64(3.0))
    with pytest.raises(ValueError, match=r"sample\.rate_hz: expected a number"):
        Sample(rate_hz=np.True_)
