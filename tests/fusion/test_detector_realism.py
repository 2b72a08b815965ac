"""The detector's memory (miss and firing streaks), cyclists and crowded scenes."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from fusion.camera import AGENT_NONPEDESTRIAN, DetectorStreaks, markov_states
from fusion.config import CameraConfig, FusionPerceptionConfig
from fusion.errors import FusionConfigError
from fusion.perception import FusionPerception
from fusion.scene import KIND_CYCLIST, SceneConfig, make_scene
from tests.fusion.test_perception import exact_config, straight_scene


def test_markov_chain_has_the_stated_stationary_fraction_and_streak_length():
    stay, enter = 0.9, 0.02
    rng = np.random.default_rng(0)
    n, f = 400, 500
    st = markov_states(np.zeros(n, bool), rng.random((n, f)), stay, enter)[:, 100:]
    pi = enter / (enter + 1 - stay)
    # Frames of a chain are correlated: compare the chains' own fractions (independent
    # across chains) with a normal interval, 4 standard errors wide.
    frac = st.mean(axis=1)
    assert abs(frac.mean() - pi) < 4 * frac.std(ddof=1) / np.sqrt(n)
    # Streak lengths are geometric with mean 1 / (1 - stay): count on->off transitions.
    ends = (st[:, :-1] & ~st[:, 1:]).sum()
    on = st[:, :-1].sum()
    p_leave = ends / on
    se = np.sqrt(p_leave * (1 - p_leave) / on)
    assert abs(p_leave - (1 - stay)) < 4 * se


def test_streaks_remember_agents_across_batches_and_start_stationary():
    cfg = replace(CameraConfig(), miss_enter_prob=0.05, miss_stay_prob=0.95)
    s = DetectorStreaks(cfg, np.random.default_rng(1))
    ids = np.array([f"p{i}" for i in range(2000)])
    first = s.miss(ids, 1)[:, 0]
    # Stationary start: miss fraction 0.05 / (0.05 + 0.05) = 0.5, binomial interval.
    lo, hi = stats.binom.ppf([0.0005, 0.9995], len(ids), 0.5)
    assert lo <= first.sum() <= hi
    # The next batch continues each chain: P(stay in miss) = 0.95, not the stationary 0.5.
    nxt = s.miss(ids, 1)[:, 0]
    kept = nxt[first].mean()
    assert kept > 0.9
    # No streaks configured: no misses and no draws.
    off = DetectorStreaks(CameraConfig(), np.random.default_rng(1))
    assert not off.miss(ids, 3).any() and off.fire_prob(np.arange(3), 3) is None
    assert off.rng.random() == np.random.default_rng(1).random()


def test_streak_config_errors_name_the_field():
    with pytest.raises(FusionConfigError, match=r"camera\.lookalike_streak_frames"):
        CameraConfig(lookalike_streak_frames=0.5)
    with pytest.raises(FusionConfigError, match=r"camera\.miss_stay_prob"):
        CameraConfig(miss_stay_prob=1.5)
    with pytest.raises(FusionConfigError, match="too short"):
        CameraConfig(lookalike_prob=0.9, lookalike_streak_frames=2.0)


def _run(cfg, kinds=None, seed=0):
    times, poses, ids, xy, vxy, bld, clu = straight_scene()
    p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(seed))
    p.process(times, poses, ids, xy, vxy, kinds)
    return p


def test_defaults_draw_nothing_new_and_kinds_default_to_pedestrians():
    cfg = FusionPerceptionConfig()
    a = _run(cfg).history()
    times = straight_scene()[0]
    zeros = [np.zeros(4, np.int8) for _ in times]
    pd.testing.assert_frame_equal(a, _run(cfg, zeros).history())
    # Streak settings that never enter a streak give the same bytes as none.
    same = replace(cfg, camera=replace(cfg.camera, miss_stay_prob=0.7))
    pd.testing.assert_frame_equal(a, _run(same).history())


def test_cyclists_are_sensed_occlude_and_are_rejected_but_never_ground_truth():
    # p1 and p3 ride (kind 1); with accept probability 0 the camera never boxes them, so
    # their clusters get no hits from their own boxes; they are not in the truth table.
    times = straight_scene()[0]
    kinds = [np.array([0, AGENT_NONPEDESTRIAN, 0, AGENT_NONPEDESTRIAN], np.int8) for _ in times]
    base = exact_config()
    cfg = replace(base, camera=replace(base.camera, nonpedestrian_accept_prob=0.0),
                  noise=True)
    cfg = replace(cfg, lidar=replace(cfg.lidar, dropout_prob=0.0),
                  localization=replace(cfg.localization))
    p = _run(cfg, kinds)
    truth = p.truth_table()
    assert set(truth["person_id"]) == {"p0", "p2"}
    full = _run(replace(cfg, camera=replace(cfg.camera, nonpedestrian_accept_prob=1.0)), kinds)
    assert p.final_hits().sum() < 0.75 * full.final_hits().sum()


def test_miss_streaks_cost_hits():
    cfg = replace(exact_config(), noise=True)
    free = _run(cfg).final_hits().sum()
    streaky = replace(cfg, camera=replace(cfg.camera, miss_enter_prob=0.05,
                                          miss_stay_prob=0.95))
    # Stationary miss fraction 0.5: about half the hits go.
    assert 0.25 * free < _run(streaky).final_hits().sum() < 0.75 * free


def test_group_scene_has_pairs_triples_and_cyclists():
    cfg = replace(SceneConfig(), duration_s=120.0, arrivals_per_min=9.0, group_prob=0.3,
                  triple_prob=0.1, group_spacing_m=(0.5, 1.0), cyclists_per_min=2.0)
    a = make_scene(cfg, np.random.default_rng(4))
    b = make_scene(cfg, np.random.default_rng(4))
    assert all((x == y).all() for x, y in zip(a.person_xy, b.person_xy, strict=True))
    assert a.n_cyclists > 0
    kinds = np.concatenate(a.person_kind)
    ids = np.concatenate(a.person_ids)
    assert set(ids[kinds == KIND_CYCLIST]) <= {f"cyc{i}" for i in range(a.n_cyclists)}
    v = np.concatenate([np.hypot(*x.T) for x in a.person_vxy])
    assert (v[kinds == KIND_CYCLIST] >= 4.0 - 1e-9).all() and (v[kinds == KIND_CYCLIST] <= 6.0
                                                                + 1e-9).all()
    # Walkers of a group have a partner 0.5-1.0 m away with the same velocity.
    partnered, walkers = 0, 0
    for k in range(0, len(a.times_s), 50):
        xy, vv, kd = a.person_xy[k], a.person_vxy[k], a.person_kind[k]
        ped = kd == 0
        d = np.hypot(*(xy[ped, None] - xy[None, ped]).transpose(2, 0, 1))
        same_v = np.all(np.isclose(vv[ped, None], vv[None, ped]), axis=2)
        np.fill_diagonal(d, np.inf)
        partnered += int(((d < 1.2) & same_v).any(axis=1).sum())
        walkers += int(ped.sum())
    # Expected share of walkers in groups: (2 * 0.3 + 3 * 0.1) / 1.5 = 0.6.
    assert 0.4 < partnered / walkers < 0.8
    # Persons per arrival: 1 + 0.3 + 2 * 0.1 = 1.5 in expectation.
    solo = make_scene(replace(cfg, group_prob=0.0, triple_prob=0.0, cyclists_per_min=0.0),
                      np.random.default_rng(4))
    assert a.n_pedestrians == pytest.approx(1.5 * solo.n_pedestrians, rel=0.2)
    assert "cyc" not in "".join(a.truth()["person_id"].tolist())


def test_camera_does_not_see_an_agent_behind_another_of_any_kind():
    # Camera at the origin looking along +x (vehicle at x = 1, camera mount 1 m behind).
    # A walker at 6 m hidden behind an agent at 3 m on the same ray; a third one in the clear.
    from fusion.camera import Calibration, CameraRig

    cfg = exact_config().camera
    rig = CameraRig(cfg, Calibration.exact(len(cfg.yaws_deg)))
    pose = np.array([[1.0, 0.0, 0.0]])
    xy = np.array([[3.0, 0.0], [6.0, 0.0], [6.0, 3.0]])
    boxes = rig.detect(pose, pose, np.zeros(3, np.int64), xy, np.zeros((0, 4)),
                       np.zeros((0, 2)), None, False)
    assert set(boxes.truth.tolist()) == {0, 2}
    # The hiding agent is a cyclist the detector rejects: the walker stays hidden.
    noisy = replace(cfg, pixel_sigma_px=0.0)
    rig = CameraRig(noisy, Calibration.exact(len(cfg.yaws_deg)), np.random.default_rng(0))
    boxes = rig.detect(pose, pose, np.zeros(3, np.int64), xy, np.zeros((0, 4)),
                       np.zeros((0, 2)), None, True, 0.22, np.array([0.0, 1.0, 1.0]))
    assert set(boxes.truth.tolist()) == {2}
