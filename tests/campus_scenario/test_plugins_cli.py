"""A user's component reaches the real console script through ``$CAMPUS_MOD_PLUGINS``."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

PLUGIN = '''
from campus_scenario.policies import POLICIES
from campus_scenario.policy import LeastVisited


@POLICIES.register("counted_least_visited")
class Counted(LeastVisited):
    """The paper's policy, counting its choices in a file beside the plugin."""

    def __init__(self, cfg, net):
        super().__init__(net)
        self.choices = 0

    def choose(self, vehicle, link, options, rng):
        self.choices += 1
        with open(__file__ + ".log", "a") as f:
            f.write(f"{link}\\n")
        return super().choose(vehicle, link, options, rng)
'''


def _cli(args: list[str], plugins: str, path: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, CAMPUS_MOD_PLUGINS=plugins,
               PYTHONPATH=os.pathsep.join([str(path), str(ROOT)]))
    return subprocess.run([sys.executable, "-m", "campus_scenario.cli", *args], env=env,
                          capture_output=True, text=True, timeout=300, check=False)


@pytest.mark.sumo
def test_a_policy_plugin_runs_through_the_console_script(tmp_path):
    (tmp_path / "my_policy.py").write_text(PLUGIN)
    help_ = _cli(["run", "--help"], "my_policy", tmp_path)
    assert help_.returncode == 0 and "counted_least_visited" in help_.stdout
    out = tmp_path / "out"
    r = _cli(["run", "--policy", "counted_least_visited", "--duration", "60", "--quiet",
              "--out", str(out)], "my_policy", tmp_path)
    assert r.returncode == 0, r.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"]["shuttle"]["policy"] == "counted_least_visited"
    # the plugin's own log: one line per choice it made, in the run's process
    assert len((tmp_path / "my_policy.py.log").read_text().splitlines()) >= 1


def test_a_missing_plugin_is_one_line_and_exit_2(tmp_path):
    r = _cli(["run", "--help"], "no_such_plugin_here", tmp_path)
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        "campus-mod: error: CAMPUS_MOD_PLUGINS: cannot import 'no_such_plugin_here' "
        "(ModuleNotFoundError: No module named 'no_such_plugin_here')"]
