"""Matching rule, exact ROC, CLEAR-MOT; the synthetic scene; the ROC experiment (slow)."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from fusion.evaluation import (
    MatchRule,
    clear_mot,
    evaluate_perception,
    ground_truth_set,
    match_tracks,
    plot_roc,
    roc_curve,
)
from fusion.scene import SceneConfig, make_scene


def _tables():
    t = np.round(np.arange(0, 10.01, 0.1), 6)
    truth = pd.DataFrame({
        "time_s": np.r_[t, t, t],
        "person_id": ["a"] * len(t) + ["b"] * len(t) + ["far"] * len(t),
        "x_m": np.r_[t, 5 + 0 * t, 30 + 0 * t],
        "y_m": np.r_[0 * t, 3 + 0 * t, 0 * t],
        "lidar_returns": np.r_[np.full(len(t), 10), np.full(len(t), 10), np.full(len(t), 10)],
        "range_m": np.r_[np.full(len(t), 5.0), np.full(len(t), 5.0), np.full(len(t), 30.0)],
    })
    # Track 0 follows a, track 1 follows a for only 30 % of its life, track 2 is a tree,
    # track 3 follows the far (non-GT) person.
    hist = pd.DataFrame({
        "time_s": np.r_[t, t, t, t],
        "track_id": np.repeat([0, 1, 2, 3], len(t)),
        "x_m": np.r_[t + 0.2, np.where(t < 3, t, 50.0), 0 * t + 8, 30 + 0 * t],
        "y_m": np.r_[0 * t, 0 * t, 0 * t - 5, 0 * t + 0.1],
    })
    return hist, truth


def test_match_rule_and_ground_truth_set():
    hist, truth = _tables()
    gt = ground_truth_set(truth)
    assert set(gt) == {"a", "b"}
    m = match_tracks(hist, truth)
    assert m.loc[0] == "a" and m.loc[1] is None and m.loc[2] is None and m.loc[3] == "far"
    assert match_tracks(hist, truth, MatchRule(min_fraction=0.25)).loc[1] == "a"


def test_roc_counts_are_exact():
    hist, truth = _tables()
    m = match_tracks(hist, truth)
    hits = np.array([50.0, 5.0, 20.0, 80.0])
    c = roc_curve(hits, m, ground_truth_set(truth), duration_s=60.0)
    # thresholds 5, 20, 50: false tracks are 1 and 2 (track 3 follows a non-GT person).
    row = {float(th): (int(d), int(f)) for th, d, f in zip(c.threshold, c.n_detected, c.n_false,
                                                           strict=True)}
    assert row[5.0] == (1, 2) and row[20.0] == (1, 1) and row[50.0] == (1, 0)
    assert c.at_false_rate(0.0)[:3] == (0.5, 1, 0)


def test_clear_mot_and_plot(tmp_path):
    hist, truth = _tables()
    gt = ground_truth_set(truth)
    r = clear_mot(hist[hist.track_id == 0], truth, gt)
    # a is tracked all along, b never: MOTA = 1 - misses / objects = 0.5.
    assert r["mota"] == pytest.approx(0.5, abs=0.02) and r["num_switches"] == 0
    c = roc_curve(np.array([50.0, 5, 20, 80]), match_tracks(hist, truth), gt, 60.0)
    plot_roc({"df": c, "mlf": c}, tmp_path / "roc.png")
    assert (tmp_path / "roc.png").stat().st_size > 1000


def test_scene_is_seeded_and_realistic():
    cfg = replace(SceneConfig(), duration_s=60.0)
    a = make_scene(cfg, np.random.default_rng(4))
    b = make_scene(cfg, np.random.default_rng(4))
    np.testing.assert_array_equal(a.poses, b.poses)
    assert all((x == y).all() for x, y in zip(a.person_xy, b.person_xy, strict=True))
    speed = np.hypot(*np.diff(a.poses[:, :2], axis=0).T) / cfg.step_s
    assert np.median(speed) == pytest.approx(cfg.shuttle_speed_mps, rel=0.01)
    v = np.concatenate([np.hypot(*x.T) for x in a.person_vxy])
    assert 1.2 < v.mean() < 1.9
    assert len(a.buildings) > 5 and len(a.clutter) > 5
    pairs = make_scene(replace(cfg, group_prob=1.0), np.random.default_rng(4))
    assert pairs.n_pedestrians == 2 * a.n_pedestrians


@pytest.mark.slow
def test_roc_scene_df_and_a_wide_gate_mlf_both_find_walkers_under_calibration_error():
    # The ROC scene (4 min) with every camera about 2 deg off. DF with its default width and
    # MLF with a gate wider than the error must each find >= 85 % of the walkers at 1.5 false
    # tracks per minute on the same clusters and boxes; the 0.06 rad gate (narrower than the
    # error) must lose walkers. Each method has to work for its assertion to hold.
    from fusion.association import DistributedFusion, MaximumLikelihoodFusion
    from fusion.perception import FusionPerception
    from fusion.synthetic_roc import ROC_PERCEPTION, ROC_SCENE

    root = np.random.default_rng(0)
    r_scene, r_perc = root.spawn(2)
    sc = make_scene(replace(ROC_SCENE, duration_s=240.0), r_scene)
    assoc = {"df": DistributedFusion(0.01, 0.5), "mlf": MaximumLikelihoodFusion(0.24),
             "mlf_tight": MaximumLikelihoodFusion(0.06)}
    # Raw hit sums, confirmed by DF (the readings this test is about).
    cfg = replace(ROC_PERCEPTION, association=replace(ROC_PERCEPTION.association, method="df",
                                                      hit_decay_s=float("inf")))
    p = FusionPerception.from_config(cfg, sc.buildings, sc.clutter, r_perc, associators=assoc)
    p.process(sc.times_s, sc.poses, sc.person_ids, sc.person_xy, sc.person_vxy)
    _, s = evaluate_perception(p, 240.0, with_mot=False, with_sector=False)
    assert s["n_truth"] > 30
    assert s["df"]["hit_rate"] >= 0.85 and s["mlf"]["hit_rate"] >= 0.85, s
    assert s["mlf_tight"]["hit_rate"] < s["mlf"]["hit_rate"] - 0.1, s


def test_one_to_one_pairing_keeps_two_tracks_on_two_walkers_side_by_side():
    from fusion.evaluation import assign_one_to_one

    # Per step: nearest pair first, each side used once.
    keep = assign_one_to_one(np.array([0, 0, 0, 0, 1]), np.array([1, 1, 2, 2, 1]),
                             np.array([7, 8, 7, 8, 7]), np.array([0.1, 0.6, 0.5, 0.2, 0.9]))
    np.testing.assert_array_equal(keep, [True, False, False, True, True])
    # Two walkers 0.7 m apart, a track on each (0.1 m off): both tracks are within 1 m of
    # both walkers; each must follow its own walker, so both walkers are detected.
    t = np.round(np.arange(0, 5.01, 0.1), 6)
    truth = pd.DataFrame({"time_s": np.r_[t, t], "person_id": ["a"] * len(t) + ["b"] * len(t),
                          "x_m": np.r_[t, t], "y_m": np.r_[0 * t, 0 * t + 0.7],
                          "lidar_returns": 10, "range_m": 5.0})
    hist = pd.DataFrame({"time_s": np.r_[t, t], "track_id": np.repeat([0, 1], len(t)),
                         "x_m": np.r_[t, t], "y_m": np.r_[0 * t + 0.6, 0 * t + 0.1]})
    m = match_tracks(hist, truth)
    assert m.loc[0] == "b" and m.loc[1] == "a"
    c = roc_curve(np.array([10.0, 10.0]), m, ground_truth_set(truth), 5.0)
    assert c.at_false_rate(0.0)[:3] == (1.0, 2, 0)
