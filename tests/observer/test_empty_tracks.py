"""A shuttle that saw nobody still measured: every count 0, exposure > 0 where it looked."""

from __future__ import annotations

import numpy as np
import pandas as pd

from observer.config import ObserverConfig
from observer.estimate import estimate_from_logs
from sumo_net.network import PedestrianNetwork


def test_no_tracks_gives_zero_counts_with_exposure():
    net = PedestrianNetwork.from_polylines({"a": (0, 0), "b": (200, 0)}, [("a", "b")])
    t = np.arange(0, 50, 0.1)
    poses = pd.DataFrame({"time_s": t, "vehicle_id": "v", "x_m": 10 + 3.5 * t, "y_m": 0.0,
                          "yaw_rad": 0.0})
    tracks = pd.DataFrame({"time_s": [], "track_id": [], "x_m": [], "y_m": []})
    res = estimate_from_logs(net, tracks, poses, ObserverConfig())
    e = res.estimates.set_index("link")
    assert (e["count"] == 0).all()
    assert (e["exposure_s"] > 0).all()
    assert (e["rate_per_min"] == 0).all() and (e["lower_per_min"] == 0).all()
    assert (e["upper_per_min"] > 0).all()
    assert any("no track rows" in n for n in res.notes)
