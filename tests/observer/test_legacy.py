"""The estimator's old rules stay reproducible byte for byte (ObserverConfig.legacy())."""

from pathlib import Path

import numpy as np
import pytest

from observer.config import ObserverConfig
from observer.estimate import MovingObserver, estimate_from_logs
from observer.io import write_csv
from observer.synthetic import network_logs

LEGACY = Path(__file__).resolve().parents[1] / "data" / "legacy"


@pytest.fixture(scope="module")
def logs(mini_net):
    return network_logs(np.random.default_rng(3), mini_net, duration_s=600.0,
                        rate_per_s=3.0 / 60.0)


@pytest.mark.parametrize(("rule", "files"), [
    ("pooled", ("estimates", "observations")),
    ("paper", ("estimates",)),
])
def test_legacy_config_reproduces_old_outputs(tmp_path, mini_net, logs, rule, files):
    res = estimate_from_logs(mini_net, logs.tracks, logs.poses,
                             ObserverConfig.legacy(speed_average=rule))
    for name in files:
        # the reference files predate estimates.csv's `reliable` flag (derived from
        # exposure_s, which they hold): the old columns must match byte for byte
        table = getattr(res, name).drop(columns=["reliable"], errors="ignore")
        out = write_csv(table, tmp_path / f"{name}.csv")
        assert out.read_bytes() == (LEGACY / f"mini-{rule}-{name}.csv").read_bytes(), name


def test_footpath_keeps_its_own_band(mini_net, logs):
    # the mini map has a 1.5 m footpath among 5.2 m roads; with its own band (not the
    # network's largest) more of it counts as observed
    li = list(mini_net.links).index("2->5")
    seen = {}
    for name, cfg in (("link", ObserverConfig()), ("network", ObserverConfig.legacy())):
        obs = MovingObserver(mini_net, cfg)
        obs.update(logs.tracks, logs.poses)
        w = obs.candidates().windows
        seen[name] = float((w.x1_m - w.x2_m)[w.link == li].sum())
    assert seen["link"] > 1.5 * seen["network"] > 0
