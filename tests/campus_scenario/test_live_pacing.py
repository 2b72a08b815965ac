"""The live view's pacing (``--realtime``) and the trails its snapshots carry, without SUMO."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from campus_scenario.live_publisher import Pacer, trail_points
from campus_scenario.live_server import build_snapshot


class _Clock:
    """A wall clock that only moves when slept on, or by hand (a slow loop)."""

    def __init__(self) -> None:
        self.now = 100.0
        self.slept: list[float] = []

    def __call__(self) -> float:
        return self.now

    def sleep(self, s: float) -> None:
        self.slept.append(s)
        self.now += s


def test_pacer_holds_the_loop_to_factor_simulated_seconds_per_wall_second():
    clock = _Clock()
    p = Pacer(60.0, clock=clock, sleep=clock.sleep)
    assert p.pace(300.0) == 0.0  # the origin
    for k in range(1, 13):  # a tick every 5 simulated s: 1/12 wall s apart
        p.pace(300.0 + 5.0 * k)
        assert clock.now == pytest.approx(100.0 + 5.0 * k / 60.0)
    assert sum(clock.slept) == pytest.approx(1.0)  # 60 simulated s took one wall second


def test_pacer_never_waits_for_a_loop_that_is_already_late():
    clock = _Clock()
    p = Pacer(1.0, clock=clock, sleep=clock.sleep)
    p.pace(0.0)
    clock.now += 10.0  # the loop took 10 wall s for what follows
    assert p.pace(5.0) == 0.0 and clock.slept == []
    assert p.pace(12.0) == pytest.approx(2.0)  # back on the clock's schedule


def test_pacer_refuses_a_non_positive_factor():
    with pytest.raises(ValueError, match="factor must be > 0"):
        Pacer(0.0)


def test_trail_points_follow_the_poses_one_per_second_and_end_at_the_last():
    t = np.arange(0.0, 10.05, 0.1)
    poses = pd.DataFrame({"time_s": np.r_[t, t], "vehicle_id": ["a"] * len(t) + ["b"] * len(t),
                          "x_m": np.r_[3.5 * t, -t], "y_m": np.r_[0 * t, 2 * t],
                          "yaw_rad": 0.0})
    tr = trail_points(poses)
    assert set(tr) == {"a", "b"}
    a = tr["a"]
    np.testing.assert_allclose(a[:, 0], np.r_[3.5 * np.arange(0.0, 10.5, 1.0)], atol=1e-9)
    assert np.hypot(*np.diff(a, axis=0).T).max() <= 3.5 + 1e-9
    np.testing.assert_allclose(tr["b"][-1], [-10.0, 20.0])
    assert trail_points(poses.iloc[:0]) == {}


def test_snapshot_carries_the_trail_as_flat_pairs():
    snap = build_snapshot(10.0, 0.5, {}, shuttles=[("gem0", 1.0, 2.0, 0.5,
                                                    np.array([[0.0, 0.0], [0.5, 1.0]])),
                                                   ("gem1", 3.0, 4.0, 0.0)])
    assert snap["shuttles"][0]["trail"] == [0.0, 0.0, 0.5, 1.0]
    assert "trail" not in snap["shuttles"][1]
