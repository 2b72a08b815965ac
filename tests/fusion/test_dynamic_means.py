"""Dynamic Means: persistent ids, births, deaths, revivals; agreement with the reference."""

import numpy as np
import pytest

from fusion.config import DynamicMeansConfig
from fusion.dynamic_means import (
    ClusterState,
    DynamicMeans,
    dynamic_means_reference,
    dynamic_means_step,
)

CFG = DynamicMeansConfig(lambda_m2=0.6, t_q_frames=10, k_tau=1.05)


def _blob(c, rng, n=8, s=0.08):
    return np.asarray(c) + rng.normal(0, s, (n, 2))


def _frame(dm, t, centres, rng):
    pts = np.vstack([_blob(c, rng) for c in centres]) if centres else np.zeros((0, 2))
    blob_id, ids, xy, vxy, _ = dm.step(t, pts, np.ones(len(pts)))
    return blob_id, ids, xy, vxy


def test_moving_clusters_keep_ids_and_velocity():
    rng = np.random.default_rng(0)
    dm = DynamicMeans(CFG)
    first = None
    for k in range(100):
        t = k * 0.02
        a, b = [0.0 + 1.5 * t, 0.0], [5.0, 3.0 - 1.0 * t]
        blob_id, ids, _, vxy = _frame(dm, t, [a, b], rng)
        got = (blob_id[0], blob_id[-1])
        first = first or got
        assert got == first
    assert len(set(first)) == 2
    v = dict(zip(ids.tolist(), vxy, strict=True))
    np.testing.assert_allclose(v[first[0]], [1.5, 0.0], atol=0.3)
    np.testing.assert_allclose(v[first[1]], [0.0, -1.0], atol=0.3)


def test_birth_death_and_revival():
    rng = np.random.default_rng(1)
    dm = DynamicMeans(CFG)
    b0, *_ = _frame(dm, 0.0, [[0, 0]], rng)
    a_id = b0[0]
    b1, *_ = _frame(dm, 0.02, [[0, 0], [4, 0]], rng)  # birth
    new_id = b1[-1]
    assert new_id != a_id and b1[0] == a_id
    # B occluded for 5 frames (< T_Q = 10): revived with the same id.
    for k in range(5):
        _frame(dm, 0.04 + 0.02 * k, [[0, 0]], rng)
    b2, *_ = _frame(dm, 0.2, [[0, 0], [4.05, 0]], rng)
    assert b2[-1] == new_id
    # B gone for 12 frames (> T_Q): it dies, and a return there is a new cluster.
    for k in range(12):
        _frame(dm, 0.22 + 0.02 * k, [[0, 0]], rng)
    assert new_id not in dm.state.ids
    b3, *_ = _frame(dm, 0.6, [[0, 0], [4, 0]], rng)
    assert b3[-1] not in (a_id, new_id) and b3[0] == a_id


def test_empty_frames_age_clusters():
    rng = np.random.default_rng(2)
    dm = DynamicMeans(CFG)
    _frame(dm, 0.0, [[0, 0]], rng)
    # Age is 1 right after an observation and grows by one per unseen frame; the cluster
    # dies once it exceeds T_Q, i.e. after T_Q unseen frames.
    for k in range(9):
        _frame(dm, 0.02 * (k + 1), [], rng)
    assert len(dm.state) == 1 and dm.state.age[0] == 10
    _frame(dm, 0.3, [], rng)
    assert len(dm.state) == 0


@pytest.mark.parametrize("seed", range(10))
def test_fast_step_matches_reference_partition(seed):
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-10, 10, (6, 2))
    state = ClusterState.empty()
    for k in range(4):
        pts = np.vstack([_blob(c + 0.03 * k, rng) for c in centres])
        lab_f, th_f, n_f = dynamic_means_step(pts, np.ones(len(pts)), np.zeros(len(pts)), state,
                                              CFG)
        lab_r, *_ = dynamic_means_reference(pts, state, CFG, rng, restarts=3)
        # Same partition (up to the numbering of new clusters).
        same = lab_f[:, None] == lab_f[None, :]
        np.testing.assert_array_equal(same, lab_r[:, None] == lab_r[None, :])
        from fusion.dynamic_means import end_of_step

        state, _, _ = end_of_step(state, th_f, n_f, np.arange(len(th_f) - len(state)) + 100 * k,
                                  CFG)
