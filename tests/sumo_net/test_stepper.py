"""The compiled stepper: built on first use, and the same runs as libsumo's Python reads."""

from __future__ import annotations

import dataclasses
import os
import shlex
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from campus_scenario.config import load_scenario, replace
from campus_scenario.scenario_pipeline import run_pipeline
from sumo_net import stepper
from sumo_net.session import SumoError, SumoSession

pytestmark = pytest.mark.sumo


def _compiler() -> str | None:
    return shutil.which(shlex.split(os.environ.get("CXX") or "g++")[0])


needs_compiler = pytest.mark.skipif(_compiler() is None, reason="no C++ compiler here: the "
                                    "runs step through libsumo's Python API")


@needs_compiler
def test_it_builds_once_and_loads():
    # with a compiler (and SUMO's headers, which eclipse-sumo ships) it must build and load
    mod = stepper.load()
    assert mod is not None, stepper.why_not
    assert stepper.why_not == ""
    path = stepper.build()
    mtime = path.stat().st_mtime_ns
    assert stepper.build() == path and path.stat().st_mtime_ns == mtime  # cached, not rebuilt


def test_it_can_be_turned_off(monkeypatch):
    loaded = stepper.load() is not None
    monkeypatch.setenv(stepper.SWITCH, "off")
    assert stepper.load() is None
    assert stepper.SWITCH in stepper.why_not
    if loaded:  # on again: in use, and no reason left saying otherwise
        monkeypatch.setenv(stepper.SWITCH, "on")
        assert stepper.load() is not None and stepper.why_not == ""


def test_without_a_compiler_it_says_why(monkeypatch, tmp_path):
    monkeypatch.setenv("CXX", str(tmp_path / "no-such-compiler"))
    with pytest.raises(RuntimeError, match=r"no C\+\+ compiler"):
        stepper.build(tmp_path / "cache")
    assert not (tmp_path / "cache").exists()


def test_a_failed_compilation_leaves_no_file(monkeypatch, tmp_path):
    fake = tmp_path / "cxx"
    fake.write_text("#!/bin/sh\necho 'error: planted' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("CXX", str(fake))
    with pytest.raises(RuntimeError, match="compiler failed: error: planted"):
        stepper.build(tmp_path / "cache")
    assert list((tmp_path / "cache").iterdir()) == []


def test_a_failed_step_is_a_sumo_error(mini_net_path):
    with SumoSession(mini_net_path) as s:
        err = s.failure(RuntimeError("  planted\n  failure "))
    assert isinstance(err, SumoError)
    assert str(err) == f"{mini_net_path}: SUMO failed at t=0.0 s: planted failure"


def _world(case: str):
    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=240.0, warmup_s=60.0, seed=11)
    if case == "fleet":  # three shuttles share the ids and the counts
        cfg = replace(cfg, shuttle=replace(cfg.shuttle, count=3))
    elif case == "realistic":  # groups, paces and stops: the truth sets walking speeds
        cfg, base = load_scenario(base / "realistic.toml")
        cfg = replace(cfg, duration_s=240.0, warmup_s=60.0, seed=12)
    elif case == "tracker":  # per-shuttle ids, cyclists the oracle skips
        cfg, base = load_scenario(base / "realistic_fusion_cyclists.toml")
        cfg = replace(cfg, duration_s=240.0, warmup_s=60.0, seed=13,
                      perception=replace(cfg.perception, mode="oracle",
                                         oracle_identity="tracker"),
                      shuttle=replace(cfg.shuttle, count=2))
    elif case == "fusion":  # LIDAR + cameras, cyclists, two shuttles: every frame counts
        cfg, base = load_scenario(base / "realistic_fusion_cyclists.toml")
        cfg = replace(cfg, duration_s=120.0, warmup_s=60.0, seed=14,
                      shuttle=replace(cfg.shuttle, count=2))
    return cfg, base


@needs_compiler
@pytest.mark.slow
@pytest.mark.parametrize("case", ["fleet", "realistic", "tracker", "fusion"])
def test_the_compiled_stepper_gives_the_same_run(case, tmp_path, monkeypatch):
    cfg, base = _world(case)
    runs = {}
    for mode in ("off", "on"):
        monkeypatch.setenv(stepper.SWITCH, mode)
        runs[mode] = run_pipeline(cfg, tmp_path / mode, base=base)
    off, on = runs["off"].sim, runs["on"].sim
    assert (off.compiled_stepper, on.compiled_stepper) == (False, True)
    assert len(on.tracks) > 0 and len(on.truth) > 0
    for name in ("truth", "tracks", "poses"):
        pd.testing.assert_frame_equal(getattr(off, name), getattr(on, name), check_exact=True,
                                      obj=name)
    assert np.array_equal(off.truth_passed_counter, on.truth_passed_counter)
    assert np.array_equal(off.counter_per_period, on.counter_per_period)
    assert np.array_equal(off.walk_speeds_mps, on.walk_speeds_mps)
    assert off.visits == on.visits and off.person_of_track == on.person_of_track
    assert off.truth_polls == on.truth_polls and off.sim_time_s == on.sim_time_s
    pd.testing.assert_frame_equal(runs["off"].estimates(), runs["on"].estimates(),
                                  check_exact=True)
    assert on.sumo_step_wall_s > 0.0


@needs_compiler
def test_a_stopped_run_keeps_what_the_stepper_held(tmp_path, monkeypatch):
    # stopped mid-run, the poses and tracks the stepper held are in the result
    from campus_scenario.signals import StopRequest

    cfg, base = load_scenario()
    cfg = replace(cfg, duration_s=120.0, warmup_s=60.0, seed=3)
    results = {}
    for mode in ("off", "on"):
        monkeypatch.setenv(stepper.SWITCH, mode)
        stop = StopRequest()

        def progress(t_s: float, _end: float, stop=stop) -> None:
            if t_s >= 110.0:
                stop.signum = 2

        results[mode] = run_pipeline(cfg, tmp_path / mode, base=base, stop=stop,
                                     progress=progress).sim
    off, on = results["off"], results["on"]
    assert not on.completed and on.sim_time_s == off.sim_time_s == pytest.approx(110.0)
    assert len(on.poses) == len(off.poses) > 0
    pd.testing.assert_frame_equal(off.tracks, on.tracks, check_exact=True)
    pd.testing.assert_frame_equal(off.poses, on.poses, check_exact=True)


def test_a_live_view_or_a_per_step_perception_uses_the_python_reads():
    from campus_scenario.cosim import CoSimulation

    class Bulk:
        candidate_radius_m = 1.0

        def observe_many(self, *a):
            pass

    class Session:
        def stepper(self):
            return "compiled"

    loop = CoSimulation.__new__(CoSimulation)
    loop.perception = Bulk()
    assert loop._stepper(Session(), tick=None) == "compiled"
    assert loop._stepper(Session(), tick=dataclasses.make_dataclass("T", ["every_s"])(1.0)) \
        is None
    loop.perception = object()  # a perception that takes steps one by one
    assert loop._stepper(Session(), tick=None) is None


def test_a_run_without_the_stepper_says_so_and_is_the_same(tmp_path):
    env = dict(os.environ, CXX=str(tmp_path / "no-such-compiler"),
               CAMPUS_MOD_CACHE=str(tmp_path / "cache"))
    env.pop(stepper.SWITCH, None)
    cmd = [sys.executable, "-m", "campus_scenario.cli", "run", "--duration", "60", "--seed",
           "2", "--quiet", "--out"]
    slow = subprocess.run([*cmd, str(tmp_path / "slow")], env=env, capture_output=True,
                          text=True, timeout=300)
    assert slow.returncode == 0, slow.stderr
    assert "not the compiled stepper (no C++ compiler" in slow.stderr
    assert slow.stderr.count("\n") == 1  # one line
    if _compiler() is not None:
        fast = subprocess.run([*cmd, str(tmp_path / "fast")], capture_output=True, text=True,
                              timeout=300)
        assert fast.returncode == 0 and "stepper" not in fast.stderr, fast.stderr
        for name in ("tracks.csv", "poses.csv", "truth.csv", "estimates.csv"):
            assert (tmp_path / "slow" / name).read_bytes() == \
                (tmp_path / "fast" / name).read_bytes(), name
