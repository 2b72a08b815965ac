"""MovingObserver.update: fed a log in time-ordered chunks, it equals the batch estimate."""

import itertools

import numpy as np
import pandas as pd
import pytest

from observer.config import ObserverConfig
from observer.errors import ObserverInputError
from observer.estimate import MovingObserver, estimate_from_logs
from observer.synthetic import network_logs


@pytest.fixture(scope="module")
def logs(mini_net):
    lg = network_logs(np.random.default_rng(8), mini_net, duration_s=420.0, vehicles=2,
                      rate_per_s=4.0 / 60.0, group_size_probs=[0.6, 0.3, 0.1], stop_prob=0.3)
    # the second shuttle sorts first by id and only starts at 90 s: vehicle ranks change
    poses = lg.poses.assign(vehicle_id=lg.poses["vehicle_id"].replace({"v1": "a1"}))
    poses = poses.loc[(poses["vehicle_id"] != "a1") | (poses["time_s"] >= 90.0)]
    return lg.tracks, poses.reset_index(drop=True)


def _chunks(tracks, poses, edges):
    for a, b in itertools.pairwise(edges):
        yield (tracks.loc[(tracks["time_s"] >= a) & (tracks["time_s"] < b)],
               poses.loc[(poses["time_s"] >= a) & (poses["time_s"] < b)], b)


@pytest.mark.parametrize("cfg", [
    ObserverConfig(),
    ObserverConfig(speed_average="paper", interval="midp"),
    ObserverConfig(speed_average="pooled", interval="garwood", group_distance_m=0.0),
], ids=["default", "paper", "pooled"])
@pytest.mark.parametrize("velocities", [True, False])
def test_chunks_equal_batch_after_every_chunk(mini_net, logs, cfg, velocities):
    tracks, poses = logs
    if not velocities:
        tracks = tracks.drop(columns=["vx_mps", "vy_mps"])
    rng = np.random.default_rng(1)
    # random edges, some of them exactly on sample times and observation instants
    edges = np.sort(np.concatenate([rng.uniform(0, 420, 9), [30.0, 30.5, 200.1, 300.0]]))
    edges = np.concatenate([[-1.0], edges, [1e9]])
    obs = MovingObserver(mini_net, cfg)
    for ct, cp, end in _chunks(tracks, poses, edges):
        current = obs.update(ct, cp)
        batch = estimate_from_logs(mini_net, tracks.loc[tracks["time_s"] < end],
                                   poses.loc[poses["time_s"] < end], cfg)
        pd.testing.assert_frame_equal(current, batch.estimates, check_exact=True)
        pd.testing.assert_frame_equal(obs.observations(), batch.observations,
                                      check_exact=True)
    final = obs.result_so_far()
    pd.testing.assert_frame_equal(final.profile, batch.profile, check_exact=True)
    assert (final.estimates["count"] > 0).sum() >= 8


def test_many_small_chunks(mini_net, logs):
    tracks, poses = logs
    edges = np.concatenate([np.arange(0.0, 200.0, 0.35), [1e9]])
    tr, po = tracks.loc[tracks["time_s"] < 200], poses.loc[poses["time_s"] < 200]
    obs = MovingObserver(mini_net)
    for ct, cp, _ in _chunks(tr, po, edges):
        obs.update(ct, cp)
    batch = estimate_from_logs(mini_net, tr, po)
    pd.testing.assert_frame_equal(obs.estimate_table(), batch.estimates, check_exact=True)
    pd.testing.assert_frame_equal(obs.observations(), batch.observations, check_exact=True)


def test_chunk_earlier_than_the_last_is_refused(mini_net, logs):
    tracks, poses = logs
    obs = MovingObserver(mini_net)
    obs.update(tracks.loc[tracks["time_s"] < 100], poses.loc[poses["time_s"] < 100])
    with pytest.raises(ObserverInputError, match=r"earlier than .*expected chunks in time order"):
        obs.update(tracks.loc[tracks["time_s"] < 50], poses.loc[poses["time_s"] < 50])


def test_reestimating_the_same_windows_under_another_rule(mini_net, logs):
    tracks, poses = logs
    obs = MovingObserver(mini_net)
    obs.update(tracks, poses)
    cfg = ObserverConfig(speed_average="paper", interval="garwood")
    pd.testing.assert_frame_equal(obs.estimate_table(cfg),
                                  estimate_from_logs(mini_net, tracks, poses, cfg).estimates)
    with pytest.raises(ValueError, match="shape the candidate windows"):
        obs.estimate_table(ObserverConfig(range_m=10.0))


def _assert_same_result(a, b):
    for name in ("estimates", "observations", "profile"):
        pd.testing.assert_frame_equal(getattr(a, name), getattr(b, name), check_exact=True)
    assert a.notes == b.notes
    assert a.pooled_speed_mps == b.pooled_speed_mps
    assert a.candidates == b.candidates
    np.testing.assert_array_equal(a.link_speed_mps, b.link_speed_mps)
    np.testing.assert_array_equal(a.dispersion, b.dispersion)


def test_estimate_many_equals_one_estimate_per_config(mini_net, logs):
    """Configs that differ only after the candidate windows share one feed; one that shapes
    the windows (a shorter range) gets its own; every result is the single estimate's."""
    from observer.detection import Detection
    from observer.estimate import estimate_many

    tracks, poses = logs
    det = Detection.by_length((0.0, 2.5, 5.0), [3, 8, 40], [9, 10, 44])
    configs = {
        "link": ObserverConfig(detection=det),
        "pooled": ObserverConfig(speed_average="pooled", detection=det),
        "paper": ObserverConfig(speed_average="paper", interval="garwood", detection=det),
        "one p": ObserverConfig(detection=Detection(51, 63)),
        "observation time": ObserverConfig(detection=det, profile_time="observation"),
        "short range": ObserverConfig(range_m=12.0, detection=det),
        "paper, short range": ObserverConfig(range_m=12.0, speed_average="paper"),
    }
    many = estimate_many(mini_net, tracks, poses, configs)
    assert list(many) == list(configs)
    for key, cfg in configs.items():
        _assert_same_result(many[key], estimate_from_logs(mini_net, tracks, poses, cfg))
    assert not many["link"].estimates.equals(many["paper"].estimates)  # the rules do differ
