"""The generated scenario file reference: current, complete, and every field declared."""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from campus_core import param
from campus_core.fields import FieldSpec
from campus_scenario import config_reference as ref
from campus_scenario.config import ScenarioConfig
from campus_scenario.policies import POLICIES


def _section(key: str) -> str:
    if key.startswith("perception.fusion."):
        return "perception.fusion"
    return key.split(".", 1)[0] if "." in key else "scenario"


SECTIONS = sorted({_section(r.key) for _, r, _ in ref.reference_rows()})


def test_the_sections_are_the_scenario_files_tables():
    assert SECTIONS == ["demand", "observer", "output", "perception", "perception.fusion",
                        "scenario", "shuttle", "sumo", "walkers"]


@pytest.mark.parametrize("section", SECTIONS)
def test_every_field_declares_a_spec_with_a_source(section):
    missing = [k for k in ref.undeclared() if _section(k) == section]
    assert missing == [], f"fields without a declared spec and source: {missing}"


@dataclass(frozen=True)
class Inner:
    ok_m: float = param(1.0, unit="m", source="assumption: x")
    plain_m: float = 2.0
    sourceless: float = field(default=0.0, metadata={"spec": FieldSpec("s", "")})


@dataclass(frozen=True)
class Outer:
    speed_mps: float = param(1.0, unit="m/s", source="measured: x")
    inner: Inner = field(default_factory=Inner)
    rows: tuple[Inner, ...] = param((), unit="", source="setting: none")


def test_the_checker_names_an_undeclared_field_and_a_sourceless_one():
    assert ref.undeclared(Outer) == ["inner.plain_m", "inner.sourceless", "rows.plain_m",
                                     "rows.sourceless"]
    text = ref.render_reference(Outer)
    assert "| `plain_m` | number | `2.0` |  |  |  | **undeclared** |" in text
    assert "## `[[rows]]`" in text


def test_the_reference_is_current():
    """docs/config-reference.md is what the declarations give (regenerate it with
    ``python -m campus_scenario.config_reference`` after changing a field)."""
    assert ref.REFERENCE_PATH.read_text(encoding="utf-8") == ref.render_reference()


def test_the_reference_lists_every_key_with_its_declaration():
    text = ref.render_reference()
    keys = [r.key for _, r, _ in ref.reference_rows()]
    assert len(keys) == len(set(keys)) > 100
    for table in ("[scenario]", "[demand]", "[[demand.routes]]", "[[demand.profile]]",
                  "[walkers]", "[shuttle]", "[observer]", "[perception]",
                  "[perception.fusion]", "[perception.fusion.lidar]",
                  "[perception.fusion.camera]", "[output]"):
        assert f"## `{table}`" in text
    assert ("| `duration_s` | number | `3600.0` | s | (0, 604800] | Measured (simulated) "
            "time, at most a week. | paper: Sec. V-B, simulation experiments: 1 hour of "
            "driving |") in text
    assert "| `rate_per_min` | number | *required* | 1/min | > 0 |" in text
    assert "`least_visited`, `width_gain` *(registry)*" in text
    assert text.index("## `[perception]`") < text.index("## `[perception.fusion]`") \
        < text.index("## `[perception.fusion.lidar]`")
    # every key of the scenario appears once, in its own table
    assert text.count("| `policy` |") == 1
    assert ref.render_reference() == text  # deterministic


def test_a_registered_policy_is_listed_in_the_choices():
    POLICIES.register("toy_listed", object, summary="a toy")
    try:
        assert "`least_visited`, `width_gain`, `toy_listed` *(registry)*" in \
            ref.render_reference()
    finally:
        POLICIES.unregister("toy_listed")


def test_check_flag(tmp_path, capsys):
    out = tmp_path / "ref.md"
    assert ref.main(["--check", "-o", str(out)]) == 1  # missing
    assert ref.main(["-o", str(out)]) == 0 and out.read_text() == ref.render_reference()
    assert ref.main(["--check", "-o", str(out)]) == 0
    out.write_text(out.read_text().replace("3600.0", "3601.0", 1))
    assert ref.main(["--check", "-o", str(out)]) == 1
    assert "is stale; regenerate it with python -m campus_scenario.config_reference" in \
        capsys.readouterr().err
    assert ScenarioConfig().duration_s == 3600.0
