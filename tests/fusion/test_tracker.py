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


def _decayed_peaks(events, tau):
    """Brute force: per cluster, the peak of sum h exp(-(t - t_i) / tau) at each hit time."""
    out = {}
    for cid in {c for c, _, _ in events}:
        ev = sorted((t, h) for c, t, h in events if c == cid)
        peak = 0.0
        for t, _ in ev:
            peak = max(peak, sum(h * np.exp(-(t - ti) / tau) for ti, h in ev if ti <= t))
        out[cid] = peak
    return out


@pytest.mark.parametrize("compiled", [False, True])
def test_decayed_hits_are_the_running_peak_of_the_decayed_sum(compiled):
    tau = 1.5
    tr = HitTracker(["raw", "dec"], "dec", 1.2, compiled=compiled, decay_s={"dec": tau},
                    sources={"dec": "raw"})
    rng = np.random.default_rng(3)
    events = []
    t0 = 0.0
    for _ in range(4):
        times = t0 + np.arange(1, 6) * 0.5
        n = 12
        cid = rng.integers(0, 3, n)
        step = np.sort(rng.integers(0, 5, n))
        h = rng.uniform(0.1, 1.0, n)
        events += [(int(c), float(times[s]), float(x)) for c, s, x in zip(cid, step, h,
                                                                         strict=True)]
        steps, ids, xy, vxy, npts = _obs(np.repeat(np.arange(5), 3), np.tile(np.arange(3), 5))
        out = tr.update(times, steps, ids, xy, vxy, npts, 3,
                        {"raw": HitEvents(cid, step, h)})
        t0 = times[-1]
    want = _decayed_peaks(events, tau)
    for c in range(3):
        assert tr.final_hits("dec")[c] == pytest.approx(want.get(c, 0.0))
        assert tr.final_hits("raw")[c] == pytest.approx(sum(h for i, _, h in events if i == c))
    # The decayed score never exceeds the raw sum and is monotone in the history.
    assert (tr.final_hits("dec") <= tr.final_hits("raw") + 1e-12).all()
    hist = tr.history()
    for _, g in hist.groupby("track_id"):
        assert (np.diff(g["hits_dec"].to_numpy()) >= -1e-12).all()
    # Online tracks: those whose running peak has reached the threshold by then.
    assert all((hist.set_index(["time_s", "track_id"]).loc[(o.t_s, i), "hits_dec"] >= 1.2)
               for o in out for i in o.track_id)


def test_infinite_decay_is_the_raw_sum_and_history_methods_trim_columns():
    a = HitTracker(["df"], "df", 1.0)
    b = HitTracker(["df", "d2"], "df", 1.0, decay_s={"d2": float("inf")}, sources={"d2": "df"},
                   history_methods=["df"])
    steps, ids, xy, vxy, n = _obs([0, 1, 1], [0, 0, 1])
    ev = {"df": HitEvents(np.array([0, 1, 0]), np.array([0, 1, 1]), np.array([0.5, 1.0, 0.7]))}
    for t in (a, b):
        t.update(np.array([1.0, 2.0]), steps, ids, xy, vxy, n, 2, ev)
    np.testing.assert_array_equal(b.final_hits("d2"), a.final_hits("df"))
    assert "hits_d2" not in b.history().columns
    with pytest.raises(FusionConfigError, match="hit_decay_s"):
        HitTracker(["df"], "df", 1.0, decay_s=0.0)
