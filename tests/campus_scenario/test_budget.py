"""The resource budget and the bad inputs that used to get through: one line, the documented
exit status, little memory, nothing half-written."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tracemalloc
from pathlib import Path

import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from campus_scenario import budget
from campus_scenario.config import load_scenario, replace
from campus_scenario.cosim import check_scenario
from campus_scenario.demand import MAX_WALKERS_ALIVE
from observer.estimate_command import EXIT_NOTHING_OBSERVED
from sumo_net.errors import InputError
from sumo_net.net_reader import load_network
from sumo_net.network import PedestrianNetwork

ROOT = Path(__file__).resolve().parents[2]
CAMPUS = ROOT / "sumo_net" / "maps" / "campus" / "campus.net.xml"
TIME = shutil.which("time") or "/usr/bin/time"
#: The acceptance bound on a refused command's peak memory.
MAX_RSS_KB = 500 * 1024


def _measured(argv: list[str], cwd: Path = ROOT) -> tuple[int, str, int]:
    """``campus-mod ARGV`` under ``/usr/bin/time -v``: exit status, its stderr without
    time's report, and its peak resident memory (kB)."""
    r = subprocess.run([TIME, "-v", sys.executable, "-m", "campus_scenario.cli", *argv],
                       capture_output=True, text=True, cwd=cwd)
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr)
    assert m, r.stderr
    own = r.stderr[:r.stderr.find("\tCommand being timed")].strip()
    own = "\n".join(line for line in own.splitlines() if not line.startswith("Command exited"))
    return r.returncode, own, int(m.group(1))


def _one_line(err: str, *fragments: str) -> None:
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    for f in fragments:
        assert f in lines[0], (f, lines[0])


@pytest.mark.skipif(not Path(TIME).exists(), reason="GNU time is not installed")
@pytest.mark.parametrize("how", ["toml", "flag"])
def test_a_billion_shuttles_are_refused_up_front(tmp_path, how):
    argv = ["run", "--out", str(tmp_path / "out"), "--duration", "60"]
    if how == "toml":
        (tmp_path / "big.toml").write_text("[shuttle]\ncount = 1000000000\n")
        argv.insert(1, str(tmp_path / "big.toml"))
    else:
        argv += ["--vehicles", "1000000000"]
    rc, err, rss_kb = _measured(argv)
    assert rc == 2
    _one_line(err, "shuttle.count", "1,000,000,000", f"at most {budget.MAX_SHUTTLES}")
    assert rss_kb < MAX_RSS_KB
    assert not (tmp_path / "out").exists() and not list(tmp_path.glob(".out*"))


@pytest.mark.skipif(not Path(TIME).exists(), reason="GNU time is not installed")
def test_estimate_out_that_is_a_file_is_one_line(tmp_path):
    target = tmp_path / "estimates.csv"
    target.write_text("keep me\n")
    rc, err, rss_kb = _measured(["estimate", "--net", str(CAMPUS), "--tracks", "t.csv",
                                 "--poses", "p.csv", "--out", str(target)], cwd=tmp_path)
    assert rc == 2
    _one_line(err, str(target), "not a folder", "--out")
    assert target.read_text() == "keep me\n" and rss_kb < MAX_RSS_KB


def test_estimate_that_observes_nothing_writes_its_outputs_and_exits_3(tmp_path):
    (tmp_path / "t.csv").write_text("time_s,track_id,x_m,y_m\n0.0,1,-5000.0,-5000.0\n")
    # a shuttle far from every link of the campus
    (tmp_path / "p.csv").write_text("time_s,vehicle_id,x_m,y_m,yaw_rad\n"
                                    + "".join(f"{t}.0,gem0,-5000.0,-5000.0,0.0\n"
                                              for t in range(20)))
    rc, err, rss_kb = _measured(["estimate", "--net", str(CAMPUS), "--tracks", "t.csv",
                                 "--poses", "p.csv", "--out", "est", "--quiet"], cwd=tmp_path)
    assert rc == EXIT_NOTHING_OBSERVED == 3
    lines = err.strip().splitlines()
    assert "observe no link" in lines[-1] and "Traceback" not in err, err
    assert sum("observe no link" in line for line in lines) == 1
    est = pd.read_csv(tmp_path / "est" / "estimates.csv")
    assert (est["exposure_s"] == 0).all() and est["rate_per_min"].isna().all()
    assert not est["reliable"].any() and rss_kb < MAX_RSS_KB


@pytest.mark.sumo
def test_run_that_observes_nothing_writes_its_outputs_and_exits_3(tmp_path):
    # a sensing range of half a metre: the shuttle sees no link's walkers
    (tmp_path / "blind.toml").write_text("[scenario]\nduration_s = 60.0\nwarmup_s = 0.0\n"
                                         "[observer]\nrange_m = 0.5\n")
    r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", "run",
                        str(tmp_path / "blind.toml"), "--quiet", "--out", str(tmp_path / "o"),
                        "--writers", "estimates,summary"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == EXIT_NOTHING_OBSERVED, r.stderr
    _one_line(r.stderr, "observed no link", "exit 3")
    est = pd.read_csv(tmp_path / "o" / "estimates.csv")
    mo = est[est["method"] == "moving_observer"]
    assert (mo["exposure_s"] == 0).all() and mo["rate_per_min"].isna().all()
    assert est.loc[est["method"] == "ground_truth", "reliable"].all()


# -- the budget itself ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def campus():
    cfg, _ = load_scenario(None)
    net = load_network(CAMPUS)
    return cfg, net


def test_the_shipped_scenario_uses_what_the_module_says(campus):
    cfg, net = campus
    resolved, routes = check_scenario(cfg, net)
    u = budget.check_budget(resolved, net, routes)
    assert (u.shuttles, u.shuttle_steps, u.link_minutes) == (1, 36_000, 4_440)
    assert u.link_entries == pytest.approx(74 * 1.62 * 60)  # about 7,200
    assert u.within()


def _grid(k: int) -> PedestrianNetwork:
    nodes = {f"{i}_{j}": (60.0 * i, 60.0 * j) for i in range(k) for j in range(k)}
    paths = [(f"{i}_{j}", f"{i + 1}_{j}") for i in range(k - 1) for j in range(k)]
    paths += [(f"{i}_{j}", f"{i}_{j + 1}") for i in range(k) for j in range(k - 1)]
    return PedestrianNetwork.from_polylines(nodes, paths)


GRIDS = {k: _grid(k) for k in (2, 8, 40)}


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.function_scoped_fixture])
@given(count=st.integers(1, 10**9), duration_s=st.floats(1.0, 7 * 24 * 3600.0),
       step_s=st.sampled_from([0.01, 0.05, 0.1, 0.5, 1.0]),
       rate=st.floats(0.01, 1e4), k=st.sampled_from(sorted(GRIDS)))
def test_a_scenario_is_refused_or_within_every_limit(campus, count, duration_s, step_s, rate, k):
    cfg, _ = campus
    net = GRIDS[k]
    cfg = replace(cfg, map="grid", duration_s=duration_s, step_s=step_s,
                  shuttle=replace(cfg.shuttle, count=count, start_links=()),
                  demand=replace(cfg.demand, rate_per_min=rate))
    from campus_scenario.demand import resolve_routes

    routes = resolve_routes(net, cfg.demand)
    tracemalloc.start()
    try:
        u = budget.check_budget(cfg, net, routes)
    except InputError as exc:
        msg = str(exc)
        assert "\n" not in msg and "at most" in msg
        assert any(f in msg for f in ("shuttle.count", "demand", "links x"))
        refused = True
    else:
        refused = False
    finally:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    # the check sizes nothing by the values it checks
    assert peak < 2 * 1024 * 1024
    u = budget.usage(cfg, net, routes)
    assert refused == (not u.within())
    if not refused:
        assert u.shuttles <= budget.MAX_SHUTTLES
        assert u.shuttle_steps <= budget.MAX_SHUTTLE_STEPS
        assert u.link_minutes <= budget.MAX_LINK_MINUTES
        assert u.link_entries <= budget.MAX_LINK_ENTRIES
        assert u.walkers_alive <= MAX_WALKERS_ALIVE


def test_an_experiment_on_a_scenario_beyond_the_budget_is_refused_up_front(tmp_path, fails):
    (tmp_path / "big.toml").write_text("[shuttle]\ncount = 1000000000\n")
    fails(["experiment", "network", "--quick", "--runs", "1", "--scenario",
           str(tmp_path / "big.toml"), "--out", str(tmp_path / "x")],
          "shuttle.count", "at most 100")
    assert not (tmp_path / "x").exists()
