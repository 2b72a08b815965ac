"""SUMO's pedestrian model: the ``[sumo]`` section, the counters by the counting rule under the
non-interacting model, SUMO's inputs under each model, and the loop's batched steps."""

from __future__ import annotations

import json
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario import cli, cosim
from campus_scenario.config import PEDESTRIAN_MODELS, load_scenario, replace
from campus_scenario.counters import COUNTER_SOURCES
from campus_scenario.groundtruth import TruthCounter
from campus_scenario.scenario_pipeline import run_pipeline
from campus_scenario.sumo_files import COUNTERS_FILE, write_sumo_files
from sumo_net.errors import InputError

REALISTIC = Path(__file__).resolve().parents[2] / "campus_scenario/scenarios/realistic.toml"


def _cfg(model: str = "striping", **changes):
    cfg = load_scenario()[0]
    return replace(cfg, sumo=replace(cfg.sumo, pedestrian_model=model), **changes)


# -- configuration ------------------------------------------------------------------------
def test_default_is_striping_and_a_toml_table_selects_the_model(tmp_path):
    assert load_scenario()[0].sumo.pedestrian_model == "striping"
    p = tmp_path / "s.toml"
    p.write_text('[sumo]\npedestrian_model = "nonInteracting"\n')
    cfg = load_scenario(p)[0]
    assert cfg.sumo.pedestrian_model == "nonInteracting" and not cfg.sumo.interacting


def test_unknown_model_is_one_line_naming_the_field(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[sumo]\npedestrian_model = "jupedsim"\n')
    with pytest.raises(InputError, match=r"sumo\.pedestrian_model.*striping.*nonInteracting"):
        load_scenario(p)


def test_cli_choices_are_the_configs():
    assert cli.PEDESTRIAN_MODELS == PEDESTRIAN_MODELS
    args = cli.build_parser().parse_args(["run", "--pedestrian-model", "nonInteracting"])
    assert args.pedestrian_model == "nonInteracting"
    args = cli.build_parser().parse_args(["experiment", "network", "--pedestrian-model",
                                          "nonInteracting"])
    assert args.pedestrian_model == "nonInteracting"


def test_fusion_of_walking_groups_is_refused_under_non_interacting():
    real = load_scenario(REALISTIC)[0]
    fusion = replace(real, perception=replace(real.perception, mode="fusion"))
    with pytest.raises(InputError, match=r"sumo\.pedestrian_model.*one walker per group"):
        replace(fusion, sumo=replace(fusion.sumo, pedestrian_model="nonInteracting"))
    # walkers alone: allowed (the pipeline warns once instead)
    plain = _cfg("nonInteracting")
    replace(plain, perception=replace(plain.perception, mode="fusion"))


def test_experiment_folder_names_the_model():
    from campus_scenario.experiments.core import default_out

    assert default_out("network", False) == Path("experiments/network")
    assert default_out("network", False, None, "striping") == Path("experiments/network")
    assert default_out("network", True, None, "nonInteracting") == Path(
        "experiments/network-nonInteracting-quick")


# -- SUMO's inputs ------------------------------------------------------------------------------
@pytest.mark.parametrize("model", PEDESTRIAN_MODELS)
def test_sumo_inputs_of_each_model(model, campus_net, tmp_path):
    cfg = _cfg(model, duration_s=60.0)
    cfg, routes = cosim.check_scenario(cfg, campus_net)
    write_sumo_files(cfg, campus_net, routes, tmp_path, 7)
    proc = {e.tag: e.get("value") for e in ET.parse(tmp_path / "scenario.sumocfg")
            .getroot().find("processing")}
    assert proc["pedestrian.model"] == model
    assert ("pedestrian.striping.dawdling" in proc) == (model == "striping")
    loops = ET.parse(tmp_path / COUNTERS_FILE).getroot().findall("inductionLoop")
    text = (tmp_path / COUNTERS_FILE).read_text()
    if model == "striping":
        assert len(loops) == text.count("<inductionLoop") > 70
    else:  # the same layout, as comments: SUMO's loops would count no one
        assert loops == [] and text.count("<!-- <inductionLoop") > 70


# -- the counting rule per period --------------------------------------------------------------
class _Recorder:
    """A stand-in for TruthRecorder: passed_by returns what the test scripted."""

    def __init__(self, script):
        self.script = iter(script)

    def passed_middle(self, s):
        return {}

    def passed_by(self, snapshot, t_s):
        return next(self.script)


def test_truth_counter_assigns_each_pair_to_the_first_period_it_had_passed_by():
    a, b, c, d = ("a", 0), ("b", 0), ("c", 1), ("d", 1)
    before = {a}  # passed before the window: never counted
    rec = _Recorder([{a, b}, {a, b, c}])  # snapshots at the end of periods 0 and 1
    tc = TruthCounter(rec, 60.0)
    tc.snapshot(None, 360.0)
    tc.snapshot(None, 420.0)
    total, per = tc.counts(before, {a, b, c, d}, 300.0, 480.0, n_links=2)
    assert per.tolist() == [[1, 0, 0], [0, 1, 1]]  # b in 0; c in 1; d only at the end: 2
    assert total.tolist() == [1, 2]
    assert total.sum() == len({a, b, c, d} - before)


# -- whole runs --------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def runs():
    """The same seed, 10 minutes, under each model."""
    out = {}
    for model in PEDESTRIAN_MODELS:
        with tempfile.TemporaryDirectory() as tmp:
            out[model] = run_pipeline(_cfg(model, duration_s=600.0, seed=3),
                                      Path(tmp) / "sumo")
    return out


@pytest.mark.sumo
def test_counting_rule_equals_sumo_loops_per_link_and_period_under_striping(runs):
    """The rule is what the loops count: under striping, where SUMO's loops count persons, the
    rule's count of every link in every minute equals theirs."""
    sim = runs["striping"].sim
    assert sim.counter_per_period.sum() > 1000
    np.testing.assert_array_equal(sim.rule_per_period, sim.counter_per_period)


@pytest.mark.sumo
def test_non_interacting_counters_are_the_rule_and_say_so(runs):
    run = runs["nonInteracting"]
    sim = run.sim
    np.testing.assert_array_equal(sim.counter_per_period, sim.rule_per_period)
    passed = pd.Series(sim.truth_passed_counter).groupby(sim.truth["link"].to_numpy()).sum()
    np.testing.assert_array_equal(sim.counter_count,
                                  passed.reindex(sim.net.link_ids, fill_value=0).to_numpy())
    est = run.estimates()
    notes = est.loc[est["method"] == "stationary_counter", "notes"]
    assert (notes == COUNTER_SOURCES["nonInteracting"]).all()
    assert "notes" not in runs["striping"].estimates()
    # the same walkers arrive under both models (SUMO's seed draws the same flows)
    assert len(sim.truth) == len(runs["striping"].sim.truth)


@pytest.mark.sumo
def test_run_summary_names_the_counter_source(tmp_path):
    out = tmp_path / "ni"
    assert cli.main(["run", "--duration", "120", "--pedestrian-model", "nonInteracting",
                     "--writers", "estimates,summary", "--quiet", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["scenario"]["sumo"]["pedestrian_model"] == "nonInteracting"
    assert s["counter_source"] == COUNTER_SOURCES["nonInteracting"]
    est = pd.read_csv(out / "estimates.csv")
    assert est.loc[est["method"] == "stationary_counter", "notes"].str.startswith(
        "truth rule").all()


@pytest.mark.sumo
@pytest.mark.parametrize("model", PEDESTRIAN_MODELS)
def test_batched_steps_give_the_same_run_as_one_call_per_step(model, monkeypatch):
    """Steps in which the loop has nothing to do, taken in one call of the compiled stepper,
    change nothing: tracks, poses, truth and counters are those of one call per step."""
    cfg = _cfg(model, duration_s=300.0, warmup_s=120.0, seed=11)
    calls = {}
    quiet = cosim.CoSimulation._quiet_steps

    def one(batched):
        n = {"calls": 0}

        def counted(self, *a):
            n["calls"] += 1
            return quiet(self, *a) if batched else 1

        monkeypatch.setattr(cosim.CoSimulation, "_quiet_steps", counted)
        with tempfile.TemporaryDirectory() as tmp:
            sim = run_pipeline(cfg, Path(tmp) / "sumo", observer_configs={}).sim
        calls[batched] = n["calls"]
        return sim

    a, b = one(False), one(True)
    if not a.compiled_stepper:
        pytest.skip("no compiled stepper here")
    steps = round((cfg.warmup_s + cfg.duration_s) / cfg.step_s)
    assert calls[False] == steps and calls[True] < 0.8 * steps  # it did batch
    for x, y in ((a.tracks, b.tracks), (a.poses, b.poses), (a.truth, b.truth)):
        pd.testing.assert_frame_equal(x, y, check_exact=True)
    np.testing.assert_array_equal(a.counter_per_period, b.counter_per_period)
    assert a.visits == b.visits


def test_fusion_of_lone_non_interacting_walkers_warns_once(capsys, monkeypatch):
    from campus_scenario import scenario_pipeline as sp

    monkeypatch.setattr(sp, "_WARNED", set())
    assert sp.warn_fusion_non_interacting() and not sp.warn_fusion_non_interacting()
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("campus-mod: warning: fusion perception")


def test_refused_fusion_is_exit_2_with_one_line(capsys, tmp_path):
    rc = cli.main(["run", str(REALISTIC), "--perception", "fusion", "--pedestrian-model",
                   "nonInteracting", "--duration", "60", "--quiet", "--out",
                   str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "sumo.pedestrian_model" in err[0]
    assert not (tmp_path / "o").exists()
