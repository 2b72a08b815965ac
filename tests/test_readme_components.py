"""The "Adding a component" examples (docs/extending.md, linked from the README), as printed
there: each registers under its name, and the policy, sensor and writer run in
`campus-mod run`."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from campus_scenario.cli import main
from campus_scenario.perceptions import PERCEPTIONS
from campus_scenario.policies import POLICIES
from campus_scenario.writers import DEFAULT_WRITERS, WRITERS
from fusion.sensors import SENSORS
from observer.interval_rules import INTERVAL_RULES
from sumo_net.map_sources import MAP_SOURCES

README = Path(__file__).resolve().parents[1] / "docs" / "extending.md"
#: name each example registers -> its registry
NAMES = {"random_turn": POLICIES, "near_oracle": PERCEPTIONS, "within5m": SENSORS,
         "link_count": WRITERS, "wald": INTERVAL_RULES, "toy": MAP_SOURCES}


def examples() -> list[str]:
    """The python blocks of the "Adding a component" page."""
    text = README.read_text()
    section = text[text.index("# Adding a component"):]
    return re.findall(r"```python\n(.*?)```", section, flags=re.S)


@pytest.fixture
def registered():
    blocks = examples()
    assert len(blocks) == len(NAMES)
    for block in blocks:
        exec(compile(block, str(README), "exec"), {"__name__": "readme_example"})
    yield
    for name, registry in NAMES.items():
        registry.unregister(name)


def test_every_example_registers_its_component(registered):
    for name, registry in NAMES.items():
        assert name in registry, f"the README's {registry.kind} example did not register"


@pytest.mark.sumo
@pytest.mark.slow
def test_the_policy_sensor_and_writer_examples_run(registered, tmp_path, capsys):
    scenario = tmp_path / "readme.toml"
    writers = ", ".join(f'"{w}"' for w in (*DEFAULT_WRITERS, "link_count"))
    scenario.write_text(
        '[perception]\nmode = "fusion"\n'
        '[perception.fusion]\nsensors = ["lidar", "camera", "within5m"]\n'
        f'[output]\nwriters = [{writers}]\nfigures = false\n')
    out = tmp_path / "out"
    code = main(["run", str(scenario), "--policy", "random_turn", "--duration", "60",
                 "--quiet", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"]["shuttle"]["policy"] == "random_turn"
    assert summary["scenario"]["perception"]["fusion"]["sensors"] == [
        "lidar", "camera", "within5m"]
    assert re.fullmatch(r"\d+ observed\n", (out / "links.txt").read_text())
