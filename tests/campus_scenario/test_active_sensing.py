"""width_gain (active sensing), by its behaviour: on the same seeds it reaches the links not
seen yet sooner than least_visited, and its route depends on the map and its own tie-breaks
only, never on the walkers it counts or their speeds (the estimator's unbiasedness under it
rests on that; see :mod:`campus_scenario.active_sensing`)."""

from __future__ import annotations

import inspect
from pathlib import Path

import numpy as np
import pytest

from campus_scenario.active_sensing import WidthGain, exposure_gain
from campus_scenario.config import ScenarioConfig, replace
from campus_scenario.cosim import simulate, start_links
from campus_scenario.oracle import OraclePerception
from campus_scenario.policies import POLICIES, make_policy
from campus_scenario.policy import LeastVisited
from campus_scenario.scenario_pipeline import generators

#: First minutes of driving over which the links not seen yet are counted.
HORIZON_S = 1200.0
SEEDS = range(20)


def _mean_unseen(net, cfg: ScenarioConfig, seed: int) -> float:
    """Drive the scenario's policy over the drive graph for :data:`HORIZON_S` (each drive
    link takes its length / speed) and return the time-averaged number of links that no
    traversal so far has observed (zero expected exposure: the moving-observer windows of the
    sensing region along the path driven, from geometry alone)."""
    gain = exposure_gain(net, cfg.observer, cfg.walkers.speed_mean_mps, cfg.shuttle.speed_mps)
    rows = {d: i for i, d in enumerate(gain.drive_ids)}
    policy = make_policy(cfg, net)
    policy_rng, start_rng = np.random.default_rng(seed).spawn(2)
    (link,) = start_links(cfg, net, start_rng)
    seen = np.zeros(len(net.link_ids))
    t = area = 0.0
    while t < HORIZON_S:
        policy.visited("gem0", link)
        r = rows[link]
        dt = min(float(gain.drive_time_s[r]), HORIZON_S - t)
        area += float((seen <= 0).sum()) * dt
        seen += gain.gain_s[r]
        t += dt
        link = policy.choose("gem0", link, net.drive_successors[link], policy_rng)
    return area / HORIZON_S


def test_width_gain_reaches_unseen_links_sooner(campus_net):
    """On the campus (74 links; the 12 links of tests/data/mini are all seen within two
    minutes by either policy, too few to tell them apart) width_gain leaves fewer links
    unseen over the first 20 minutes than least_visited, seed by seed."""
    base = ScenarioConfig()
    lv = [_mean_unseen(campus_net, base, s) for s in SEEDS]
    wg_cfg = replace(base, shuttle=replace(base.shuttle, policy="width_gain"))
    wg = [_mean_unseen(campus_net, wg_cfg, s) for s in SEEDS]
    wins = sum(w < v for w, v in zip(wg, lv, strict=True))
    # sign test: were the policies alike, P(width_gain better on >= 15 of 20 seeds) = 0.021
    assert wins >= 15, (wins, lv, wg)
    assert np.mean(wg) < 0.85 * np.mean(lv), (np.mean(wg), np.mean(lv))


class CountingOracle:
    """The oracle, counting every person it is handed (what a count-reading policy would
    read)."""

    def __init__(self, inner: OraclePerception) -> None:
        self.inner = inner
        self.seen = 0

    @property
    def candidate_radius_m(self) -> float:
        return self.inner.candidate_radius_m

    @property
    def person_of_track(self) -> dict[int, str]:
        return self.inner.person_of_track

    def observe(self, t_s, vehicle, pose, persons) -> None:
        self.seen += len(persons.ids)
        self.inner.observe(t_s, vehicle, pose, persons)

    def finish(self):
        return self.inner.finish()


class Spy:
    """Wraps a policy and records every choice it makes."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.visits = inner.visits
        self.picks: list[tuple[str, str]] = []

    def visited(self, vehicle: str, link: str) -> None:
        self.inner.visited(vehicle, link)

    def choose(self, vehicle, link, options, rng):
        pick = self.inner.choose(vehicle, link, options, rng)
        self.picks.append((link, pick))
        return pick


class CountSteered(LeastVisited):
    """A policy that breaks the rule on purpose: it picks among the ways on by the number of
    persons perception has been handed so far (the control that shows the check can fail)."""

    perception: CountingOracle

    def choose(self, vehicle, link, options, rng):
        rev = self.net.drive_reverse_id(link)
        cand = [o for o in options if o != rev] or list(options)
        return cand[self.perception.seen % len(cand)]


#: Two worlds on one seed: few slow-and-alike walkers, and many of widely spread speeds (the
#: same configured mean speed, the only walker figure width_gain may use).
WORLDS = {"sparse": (0.3, 0.05), "crowded": (12.0, 0.6)}


def _estimate_readers():
    """Every public function and class of the observer's estimation modules (counts,
    exposure, speeds, intervals, the streaming estimator)."""
    import observer.dispersion
    import observer.estimate
    import observer.exposure
    import observer.matching
    import observer.poisson
    import observer.stream

    for mod in (observer.estimate, observer.stream, observer.poisson, observer.matching,
                observer.exposure, observer.dispersion):
        for name, fn in vars(mod).items():
            if (inspect.isfunction(fn) or inspect.isclass(fn)) and fn.__module__ == mod.__name__ \
                    and not name.startswith("_"):
                yield mod, name


def _routes(policy: str, mini_net, tmp_path: Path) -> dict[str, list]:
    """The choices of ``policy`` in each world, same seed, on the mini map."""
    picks = {}
    spies: list[Spy] = []
    current: list[CountingOracle] = []

    def factory(c, n):
        inner = WidthGain.from_config(c, n) if policy == "spy_width_gain" else CountSteered(n)
        inner.perception = current[-1]
        spies.append(Spy(inner))
        return spies[-1]

    POLICIES.register(policy, factory)
    try:
        for world, (rate, sd) in WORLDS.items():
            cfg = ScenarioConfig(map=str(mini_net.source), duration_s=300.0, warmup_s=60.0,
                                 seed=3)
            cfg = replace(cfg, demand=replace(cfg.demand, rate_per_min=rate),
                          walkers=replace(cfg.walkers, speed_sd_mps=sd),
                          shuttle=replace(cfg.shuttle, policy=policy))
            current.append(CountingOracle(OraclePerception(
                cfg.observer, cfg.perception.candidate_margin_m)))
            sim = simulate(cfg, mini_net, tmp_path / f"{policy}-{world}",
                           generators(cfg.seed)[0], perception=current[-1])
            assert current[-1].seen > 0 and len(sim.tracks) > 0
            picks[world] = spies[-1].picks
    finally:
        POLICIES.unregister(policy)
    return picks


@pytest.mark.sumo
def test_width_gain_never_reads_counts_or_speeds(mini_net, tmp_path, monkeypatch):
    """Same seed, worlds of 0.3 and 12 walkers per minute per link: width_gain drives the
    same route in both, while every estimate reader raises; a policy that does read counts
    (the control) drives different routes, so the check can fail."""
    def forbidden(*args, **kwargs):
        raise AssertionError("an estimate was read during the run")

    with monkeypatch.context() as m:
        for mod, name in _estimate_readers():
            m.setattr(mod, name, forbidden)
        wg = _routes("spy_width_gain", mini_net, tmp_path)
    a, b = wg["sparse"], wg["crowded"]
    n = min(len(a), len(b))
    assert n >= 8, "too few choices to compare"
    assert len(set(a)) > 3  # it drove more than one loop of the square
    # the crowded world may slow the shuttle at crossings, so one run can end a link or two
    # earlier: the routes agree as far as both go
    assert a[:n] == b[:n]

    control = _routes("spy_count_steered", mini_net, tmp_path)
    c, d = control["sparse"], control["crowded"]
    m_ = min(len(c), len(d))
    assert c[:m_] != d[:m_], "the control did not notice the walkers: the check is blind"
