"""Property: whatever scenario file a user writes, ``campus-mod run --check`` ends with exit 0
or exit 2 and one line on stderr, never a traceback (hypothesis generates valid and broken
TOML, and files that are not TOML or not text at all)."""

from __future__ import annotations

import math
from pathlib import Path

from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from campus_scenario.config import (
    DemandConfig,
    OutputConfig,
    PerceptionConfig,
    ScenarioConfig,
    ShuttleConfig,
    WalkerConfig,
)
from observer.config import ObserverConfig

MINI = Path(__file__).resolve().parents[1] / "data" / "mini" / "mini.net.xml"
SECTIONS = {"scenario": ScenarioConfig, "demand": DemandConfig, "walkers": WalkerConfig,
            "shuttle": ShuttleConfig, "observer": ObserverConfig,
            "perception": PerceptionConfig, "output": OutputConfig}
SKIP = {"demand", "walkers", "shuttle", "observer", "perception", "output"}  # sub-tables


def _fields(cls) -> list[str]:
    return [f for f in cls.__dataclass_fields__ if f not in SKIP]


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(type(v))


scalars = st.one_of(
    st.booleans(), st.integers(-10**20, 10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, 1.0, 1.62, 0.5, 3.5, 20.0, 160.0, 0.9, 600.0, -1.0, 1e9]),
    st.text(max_size=12),
    st.sampled_from(["campus", "oracle", "fusion", "least_visited", "width_gain",
                     "auckland-weekday", "1->2", "2->3", "pooled", str(MINI)]))
values = st.one_of(scalars, st.lists(scalars, max_size=4))


@st.composite
def scenario_text(draw) -> str:
    lines = []
    for section in draw(st.lists(st.sampled_from(sorted(SECTIONS)), unique=True,
                                 max_size=len(SECTIONS))):
        lines.append(f"[{section}]")
        keys = [*_fields(SECTIONS[section]), "not_a_field"]
        for key in draw(st.lists(st.sampled_from(keys), unique=True, max_size=4)):
            lines.append(f"{key} = {_toml_value(draw(values))}")
    if draw(st.booleans()):  # mostly on the small map, so each example is quick
        lines.insert(0, f'[scenario]\nmap = "{MINI}"' if "[scenario]" not in lines else "")
    return "\n".join(lines) + "\n"


files = st.one_of(scenario_text().map(str.encode), st.binary(max_size=200),
                  st.text(max_size=200).map(str.encode))


@settings(max_examples=200, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(content=files)
def test_run_check_ends_in_0_or_one_line_and_2(tmp_path_factory, cli, content: bytes) -> None:
    tmp = tmp_path_factory.mktemp("fuzz")
    f = tmp / "s.toml"
    f.write_bytes(content)
    rc, text = cli(["run", str(f), "--check", "--out", str(tmp / "out")])
    event(f"exit {rc}")
    assert rc in (0, 2), (rc, text)
    assert "Traceback" not in text
    if rc == 2:
        assert text.count("\n") == 1 and text.startswith("campus-mod"), text
    assert not (tmp / "out").exists()
