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
    final = obs.result()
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
    pd.testing.assert_frame_equal(obs.estimates(), batch.estimates, check_exact=True)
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
    pd.testing.assert_frame_equal(obs.estimates(cfg),
                                  estimate_from_logs(mini_net, tracks, poses, cfg).estimates)
    with pytest.raises(ValueError, match="shape the candidate windows"):
        obs.estimates(ObserverConfig(range_m=10.0))
