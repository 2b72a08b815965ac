"""Bad logs and config: the observer's own error type, one line; observer's imports."""

import ast
from pathlib import Path

import numpy as np
import pytest

from campus_scenario.cli import main
from observer.config import ObserverConfig
from observer.errors import ObserverInputError
from observer.estimate import estimate_from_logs
from observer.synthetic import network_logs

OBSERVER = Path(__file__).resolve().parents[2] / "observer"


@pytest.fixture(scope="module")
def logs(mini_net):
    return network_logs(np.random.default_rng(3), mini_net, duration_s=120.0,
                        rate_per_s=3.0 / 60.0)


def test_error_type_is_a_value_error():
    assert issubclass(ObserverInputError, ValueError)
    with pytest.raises(ObserverInputError,
                       match=r"^observer\.interval: expected one of 'garwood'.*got 'wald'$"):
        ObserverConfig(interval="wald")
    with pytest.raises(ObserverInputError,
                       match=r"^observer\.group_distance_m: expected a number >= 0 \(m\), "
                       r"got -1\.0$"):
        ObserverConfig(group_distance_m=-1.0)


@pytest.mark.parametrize(("table", "column"), [("tracks", "x_m"), ("tracks", "vy_mps"),
                                               ("poses", "y_m"), ("poses", "time_s")])
def test_infinite_value_is_one_line_exit_2(tmp_path, mini_net_path, logs, capsys, table,
                                           column):
    frames = {"tracks": logs.tracks.copy(), "poses": logs.poses.copy()}
    frames[table].loc[frames[table].index[5], column] = np.inf
    paths = {}
    for name, df in frames.items():
        paths[name] = tmp_path / f"{name}.csv"
        df.to_csv(paths[name], index=False)
    out = tmp_path / "out"
    rc = main(["estimate", "--net", str(mini_net_path), "--tracks", str(paths["tracks"]),
               "--poses", str(paths["poses"]), "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and err.startswith("campus-mod: error:")
    assert str(paths[table]) in err and repr(column) in err and "infinite" in err
    assert not out.exists()


def test_library_raises_the_observer_error(mini_net, logs):
    with pytest.raises(ObserverInputError, match="poses: missing column"):
        estimate_from_logs(mini_net, logs.tracks, logs.poses.drop(columns=["x_m"]))


def test_observer_uses_only_the_network_types_of_sumo_net():
    for path in OBSERVER.glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            mods = []
            if isinstance(node, ast.ImportFrom) and node.module:
                mods = [node.module]
            elif isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            for m in mods:
                if m.split(".")[0] == "sumo_net":
                    assert m in ("sumo_net.network", "sumo_net.net_reader"), (path.name, m)
