"""Realistic walkers: groups, paths of different pace, stops and count-table demand.

Statistical tests use tolerances from the distributions (Poisson, multinomial via chi-square,
binomial); the SUMO test checks that what was drawn is what SUMO walked.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from campus_scenario.cli import main
from campus_scenario.config import DemandConfig, WalkerConfig, load_scenario, replace
from campus_scenario.crowd import count_profile, draw_crowd, read_count_table
from campus_scenario.demand import resolve_routes
from sumo_net.errors import InputError

REALISTIC = Path(__file__).resolve().parents[2] / "campus_scenario" / "scenarios" / \
    "realistic.toml"


def _crowd(campus_net, walkers: WalkerConfig, seed: int = 0, duration_s: float = 3600.0):
    demand = DemandConfig(rate_per_min=1.62)
    routes = resolve_routes(campus_net, demand)
    return draw_crowd(campus_net, routes, demand, walkers, duration_s, 0.0,
                      np.random.default_rng(seed)), routes


def test_groups_arrive_so_that_persons_keep_the_rate(campus_net) -> None:
    w = WalkerConfig(group_size_probs=(0.6, 0.3, 0.1))
    crowd, routes = _crowd(campus_net, w)
    p = crowd.persons
    groups = p.drop_duplicates("group")
    # groups: Poisson with mean rate x T / E[size] over all routes
    mu = len(routes) * 1.62 * 60 / w.mean_group_size
    assert abs(len(groups) - mu) < 3.3 * np.sqrt(mu)
    # persons: compound Poisson, variance = rate x T x E[size^2] / E[size]
    e2 = sum((k + 1) ** 2 * q for k, q in enumerate(w.group_size_probs))
    mean_p = len(routes) * 1.62 * 60
    assert abs(len(p) - mean_p) < 3.3 * np.sqrt(mean_p * e2 / w.mean_group_size)
    # group sizes ~ multinomial(group_size_probs): chi-square
    obs = groups["group_size"].value_counts().reindex([1, 2, 3], fill_value=0).to_numpy()
    exp = np.array(w.group_size_probs) * len(groups)
    assert stats.chisquare(obs, exp).pvalue > 0.001
    # members: same departure, route and pace; side by side, group_spacing_m apart
    g = p.groupby("group")
    assert (g["depart_s"].nunique() == 1).all() and (g["route"].nunique() == 1).all()
    assert (g["pace_factor"].nunique() == 1).all()
    lat = p[p["group_size"] == 3].groupby("group")["lateral_m"].apply(sorted)
    assert all(np.allclose(np.diff(v), w.group_spacing_m) for v in lat)


def test_stops_and_paces_follow_their_distributions(campus_net) -> None:
    w = WalkerConfig(stop_prob=0.2, stop_mean_s=30.0, link_pace_classes_mps=(1.15, 1.5, 1.85))
    crowd, _ = _crowd(campus_net, w, seed=3)
    groups = crowd.persons.drop_duplicates("group")
    n, k = len(groups), int((groups["stop_link"] >= 0).sum())
    lo, hi = stats.binom.ppf([0.0005, 0.9995], n, 0.2)
    assert lo <= k <= hi
    d = groups.loc[groups["stop_link"] >= 0, "stop_s"].to_numpy()
    assert stats.kstest(d, "expon", args=(0, 30.0)).pvalue > 0.001
    f = groups.loc[groups["stop_link"] >= 0, "stop_frac"].to_numpy()
    assert f.min() >= 0.2 and f.max() <= 0.8 and not ((f > 0.45) & (f < 0.55)).any()
    assert set(np.unique(crowd.link_pace_mps)) <= {1.15, 1.5, 1.85}
    # pace factors: the truncated normal N(1.5, 0.4) on [0.75, 2.5], divided by its mean 1.5
    a, b = (0.75 - 1.5) / 0.4, (2.5 - 1.5) / 0.4
    v = groups["pace_factor"].to_numpy() * 1.5
    assert stats.kstest(v, "truncnorm", args=(a, b, 1.5, 0.4)).pvalue > 0.001


def test_plain_world_is_not_drawn_in_python() -> None:
    assert not WalkerConfig().realistic
    assert WalkerConfig(group_size_probs=(0.5, 0.5)).realistic


def test_count_profile_has_mean_one_over_the_run() -> None:
    d = DemandConfig(count_table="auckland-weekday", count_start_hour=11, count_hour_s=600.0)
    prof = count_profile(d, 3600.0)
    assert len(prof) == 6
    assert np.mean([p.factor for p in prof]) == pytest.approx(1.0)
    table = read_count_table("auckland-weekday")
    c = table.set_index("hour")["count"]
    # factors are the table's counts of 11:00-16:59 relative to their mean
    assert prof[1].factor / prof[0].factor == pytest.approx(c[12] / c[11])


@pytest.mark.parametrize("body,message", [
    ("hour,count\n" + "".join(f"{h},10\n" for h in range(23)), "missing [23]"),
    ("hour,count\n0,ten\n" + "".join(f"{h},10\n" for h in range(1, 24)),
     "row 2, field 'count': expected a number, got 'ten'"),
    ("hour,count\n0,-1\n" + "".join(f"{h},10\n" for h in range(1, 24)), "expected >= 0"),
    ("h,c\n1,2\n", "missing column 'hour'"),
])
def test_bad_count_table_is_one_line(tmp_path, capsys, body: str, message: str) -> None:
    (tmp_path / "counts.csv").write_text(body)
    (tmp_path / "s.toml").write_text('[demand]\ncount_table = "counts.csv"\n')
    with pytest.raises(InputError, match=message.replace("[", r"\[").replace("]", r"\]")):
        read_count_table(str(tmp_path / "counts.csv"))
    assert main(["run", str(tmp_path / "s.toml"), "--quiet", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err


@pytest.mark.parametrize("body,message", [
    ("group_size_probs = [0.6, 0.3]", "group_size_probs: expected probabilities that sum to 1"),
    ("group_size_probs = [1.2, -0.2]", "group_size_probs: expected an array of a number in [0, 1]"),
    ("stop_mean_s = -5", "walkers.stop_mean_s: expected a number >= 0 (s)"),
    ("stop_prob = 1.5", "walkers.stop_prob: expected a number in [0, 1]"),
    ("link_pace_mps = {\"1->2\" = 9.0}", "expected a pace in [0.75, 2.5] m/s"),
])
def test_bad_walker_fields_are_one_line(tmp_path, capsys, body: str, message: str) -> None:
    (tmp_path / "s.toml").write_text(f"[walkers]\n{body}\n")
    assert main(["run", str(tmp_path / "s.toml"), "--quiet", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err


@pytest.mark.sumo
def test_sumo_walks_what_was_drawn(tmp_path) -> None:
    out = tmp_path / "real"
    assert main(["run", str(REALISTIC), "--duration", "600", "--seed", "5", "--quiet",
                 "--out", str(out)]) == 0
    walkers = pd.read_csv(out / "walkers.csv").set_index("person")
    paces = pd.read_csv(out / "paces.csv").set_index("link")["pace_mps"]
    truth = pd.read_csv(out / "truth.csv")
    # every truth entry of a drawn person walks at that person's pace on that link
    t = truth.join(walkers[["pace_factor", "group"]], on="person")
    want = np.clip(t["pace_factor"] * t["link"].map(paces), 0.75, 2.5)
    assert np.allclose(t["speed_mps"], want, rtol=1e-5)  # speedFactor is written to 6 digits
    # SUMO's tripinfo: walks at the drawn speed (route length / time), stops as long as drawn
    speeds, stops = [], []
    for _, el in ET.iterparse(out / "sumo" / "tripinfo.out.xml"):
        if el.tag == "personinfo":
            pid = el.get("id")
            for c in el:
                if c.tag == "walk" and float(c.get("duration")) > 5:
                    speeds.append((pid, float(c.get("routeLength")) / float(c.get("duration"))))
                elif c.tag == "stop":
                    stops.append((pid, float(c.get("duration"))))
            el.clear()
    sp = pd.DataFrame(speeds, columns=["person", "v"]).join(walkers, on="person")
    assert len(sp) > 500
    # uniform demand: route i is link i alone (network order); realised speed within 3 % of
    # the set one (walkers slow a little around each other and at junctions)
    route_link = dict(enumerate(paces.index))
    set_v = np.clip(sp["pace_factor"] * sp["route"].map(route_link).map(paces), 0.75, 2.5)
    assert np.median(np.abs(sp["v"] / set_v - 1)) < 0.03
    st = pd.DataFrame(stops, columns=["person", "d"]).join(walkers, on="person")
    assert len(st) > 10
    assert np.allclose(st["d"], st["stop_s"], atol=0.11)  # one 0.1 s step
    # counters count persons exactly by the stated rule, groups and stops included
    c = pd.read_csv(out / "counters.csv").set_index("link").sum(axis=1)
    passed = truth[truth["passed_counter"]].groupby("link").size().reindex(c.index,
                                                                           fill_value=0)
    assert (passed == c).all()


def test_realistic_scenario_loads() -> None:
    cfg, _ = load_scenario(REALISTIC)
    assert cfg.walkers.realistic and cfg.demand.count_table == "auckland-weekday"
    assert replace(cfg.walkers, group_size_probs=(1.0,), link_pace_classes_mps=(),
                   stop_prob=0.0) == WalkerConfig()
