"""The command line's global conventions: --version, defaults in every --help, a closed
stdout is a quiet exit, help texts true to the code."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import pytest

from campus_scenario.cli import SUMO_PACKAGES, build_parser, main
from campus_scenario.config import load_scenario

ROOT = Path(__file__).resolve().parents[2]


def _parsers(p: argparse.ArgumentParser, name: str = "campus-mod"):
    yield name, p
    for a in p._actions:
        if isinstance(a, argparse._SubParsersAction):
            for sub_name, sub in a.choices.items():
                yield from _parsers(sub, f"{name} {sub_name}")


def test_version_names_the_package_and_every_sumo_distribution(capsys):
    with pytest.raises(SystemExit) as ex:
        main(["--version"])
    assert ex.value.code == 0
    out = capsys.readouterr().out.strip()
    assert out.startswith(f"campus-mod {metadata.version('campus-mod')} ")
    for pkg in SUMO_PACKAGES:
        assert f"{pkg} {metadata.version(pkg)}" in out


def test_the_sumo_distributions_are_pinned_as_one_set():
    import tomllib

    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    pins = {d.split(">")[0].split("<")[0].split("=")[0]: d[len(d.split(">")[0].split("<")[0]
                                                               .split("=")[0]):]
            for d in deps}
    assert {pins[pkg] for pkg in SUMO_PACKAGES} == {">=1.28,<1.29"}, pins


def test_summary_versions_list_every_sumo_distribution():
    from campus_scenario.run_command import _versions

    v = _versions()
    assert all(v[pkg] == metadata.version(pkg) for pkg in SUMO_PACKAGES)


def test_every_option_of_every_command_states_its_default():
    missing = []
    for name, p in _parsers(build_parser()):
        fmt = p._get_formatter()
        for a in p._actions:
            if (not a.option_strings or a.nargs == 0 or a.required
                    or isinstance(a, argparse._SubParsersAction)):
                continue  # positionals, flags, required options
            text = fmt._expand_help(a) if a.help else ""
            if "default" not in fmt._get_help_string(a) or not text:
                missing.append(f"{name} {a.option_strings[0]}")
    assert missing == []


def test_help_shows_the_values_of_the_shipped_scenario_and_the_parser():
    cfg, _ = load_scenario(None)
    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run", "--help"],
                       capture_output=True, text=True, cwd=ROOT,
                       env={**os.environ, "COLUMNS": "400"})
    assert r.returncode == 0
    assert f"duration_s; shipped: {cfg.duration_s:g})" in r.stdout
    assert f"seed; shipped: {cfg.seed})" in r.stdout
    assert f"shuttle.count; shipped: {cfg.shuttle.count})" in r.stdout
    assert f"shuttle.policy; shipped: {cfg.shuttle.policy})" in r.stdout
    assert f"perception.mode; shipped: {cfg.perception.mode})" in r.stdout
    assert f"lookahead_links; shipped: {cfg.shuttle.lookahead_links})" in r.stdout
    assert "output directory (default: out)" in r.stdout
    assert "the localhost port (0: any free port) (default: 8765)" in r.stdout


def test_experiment_help_gives_each_studys_default_runs():
    from campus_scenario.experiments.core import get_experiment
    from campus_scenario.experiments.studies import STUDIES

    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "experiment", "--help"],
                       capture_output=True, text=True, cwd=ROOT,
                       env={**os.environ, "COLUMNS": "400"})
    assert r.returncode == 0
    for name in STUDIES:
        assert f"{name} {get_experiment(name).default_runs}" in r.stdout


def test_speed_average_help_says_the_default_does_not_shrink():
    from observer.config import ObserverConfig

    assert ObserverConfig().speed_credibility_k == 0.0
    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "estimate", "--help"],
                       capture_output=True, text=True, cwd=ROOT,
                       env={**os.environ, "COLUMNS": "400"})
    assert "by default 0, not shrunk" in r.stdout


@pytest.mark.parametrize("argv", [["net", "info", "sumo_net/maps/campus/campus.net.xml"],
                                  ["--help"], ["--version"]])
def test_a_closed_stdout_is_a_quiet_exit(argv):
    # the reader's end closed before the command writes: every write fails with EPIPE
    r, w = os.pipe()
    os.close(r)
    try:
        p = subprocess.run([sys.executable, "-m", "campus_scenario.cli", *argv], stdout=w,
                           stderr=subprocess.PIPE, text=True, cwd=ROOT)
    finally:
        os.close(w)
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""


def test_shuttle_line_names_each_subset_once():
    from campus_scenario.run_command import shuttle_line

    campus = {"vclass": "delivery", "drive_links": 74, "drive_links_driven": 13,
              "drivable_links": 74, "observed_drivable_links": 42, "links_in_reach": 74,
              "reach_m": 20.0, "observed_links_in_reach": 42, "links": 74, "observed_links": 42}
    assert shuttle_line(campus) == (
        "shuttle (SUMO vClass delivery): drove 13 of its 74 drive links; the moving observer "
        "saw 42 of the 74 walking links (the shuttle can drive along every one)")
    osm = {**campus, "drive_links": 300, "drivable_links": 0, "observed_drivable_links": 0,
           "links_in_reach": 86, "observed_links_in_reach": 86, "links": 252,
           "observed_links": 90}
    assert shuttle_line(osm) == (
        "shuttle (SUMO vClass delivery): drove 13 of its 300 drive links; the moving observer "
        "saw 90 of the 252 walking links; the shuttle drives along none of them; 86 of the 86 "
        "within 20 m of its roads")


def test_the_cli_reference_is_current():
    """docs/cli.md is what the parser gives (python -m campus_scenario.cli_reference)."""
    from campus_scenario.cli_reference import main as reference

    assert reference(["--check"]) == 0
