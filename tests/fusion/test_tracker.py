"""The hit tracker alone: accumulation, confirmation step, online vs retroactive tracks."""

import numpy as np
import pytest

from fusion.errors import FusionConfigError
from fusion.tracker import TRACK_COLUMNS, HitEvents, HitTracker


def _obs(steps, ids):
    steps, ids = np.asarray(steps), np.asarray(ids)
    xy = np.c_[np.arange(len(ids), dtype=float), np.zeros(len(ids))]  # x = row index
    return steps, ids, xy, np.ones((len(ids), 2)), np.full(len(ids), 4.0)


def test_hits_accumulate_and_confirm_at_the_step_they_reach_the_threshold():
    tr = HitTracker(["df", "mlf"], "df", hit_threshold=2.0)
    # Batch 1: steps at t = 1, 2, 3; cluster 0 seen in every step (twice in step 0: the last
    # observation of a step is kept), cluster 1 in steps 1 and 2.
    steps, ids, xy, vxy, n = _obs([0, 0, 1, 1, 2, 2], [0, 0, 0, 1, 0, 1])
    ev = {"df": HitEvents(np.array([0, 0, 1]), np.array([0, 1, 2]), np.array([0.5, 1.0, 0.25])),
          "mlf": HitEvents(np.array([1]), np.array([1]), np.array([1.0]))}
    out = tr.update(np.array([1.0, 2.0, 3.0]), steps, ids, xy, vxy, n, 2, ev)
    assert [o.t_s for o in out] == [1.0, 2.0, 3.0]
    assert [o.track_id.tolist() for o in out] == [[], [], []]  # df of 0: 0.5, 1.5, 1.5
    # Batch 2: cluster 0 gets 0.5 more in its first step and is confirmed there; cluster 2
    # is born (ids grow to 3).
    steps, ids, xy, vxy, n = _obs([0, 1, 1], [0, 0, 2])
    ev = {"df": HitEvents(np.array([0, 2]), np.array([0, 1]), np.array([0.5, 3.0]))}
    out = tr.update(np.array([4.0, 5.0]), steps, ids, xy, vxy, n, 3, ev)
    assert [o.track_id.tolist() for o in out] == [[0], [0, 2]]
    np.testing.assert_array_equal(tr.final_hits("df"), [2.0, 0.25, 3.0])
    np.testing.assert_array_equal(tr.final_hits("mlf"), [0.0, 1.0, 0.0])
    h = tr.history()
    assert list(h.columns) == [*TRACK_COLUMNS, "n_points", "hits_df", "hits_mlf"]
    assert h.time_s.tolist() == [1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 5.0, 5.0]
    assert h.track_id.tolist() == [0, 0, 1, 0, 1, 0, 0, 2]
    assert h.hits_df.tolist() == [0.5, 1.5, 0.0, 1.5, 0.25, 2.0, 2.0, 3.0]
    assert h.hits_mlf.tolist() == [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    # Retroactive: cluster 0 over its whole life; online: only from its confirmation.
    retro = tr.tracks_table()
    assert list(retro.columns) == list(TRACK_COLUMNS)
    assert list(zip(retro.time_s, retro.track_id, strict=True)) == [
        (1.0, 0), (2.0, 0), (3.0, 0), (4.0, 0), (5.0, 0), (5.0, 2)]
    online = tr.tracks_table(retroactive=False)
    assert list(zip(online.time_s, online.track_id, strict=True)) == [(4.0, 0), (5.0, 0), (5.0, 2)]
    # Another method and threshold from the same history.
    mlf = tr.tracks_table(threshold=1.0, method="mlf")
    assert mlf.track_id.tolist() == [1, 1]
    # The kept observation of a (step, cluster) is its last one: row 1, not row 0.
    assert h.x_m.tolist() == [1.0, 2.0, 3.0, 4.0, 5.0, 0.0, 1.0, 2.0]


def test_confirming_method_must_be_accumulated():
    with pytest.raises(FusionConfigError, match=r"fusion\.method 'mlf'"):
        HitTracker(["df"], "mlf", 1.0)
