"""Estimator rules are extension points: a rule registered from outside the package is a
choice of the config and of ``campus-mod estimate``, and the built-in rules keep their
contracts (each interval rule's bounds are the roots of its own confidence distribution)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest
from scipy import special

from campus_scenario.cli import main
from observer.config import ObserverConfig
from observer.detected_interval import detected_rate_interval
from observer.detection import Detection
from observer.dispersion import dispersion
from observer.dispersion_rules import DISPERSION_RULES, dispersion_rule
from observer.errors import ObserverInputError
from observer.estimate import MovingObserver, estimate_from_logs
from observer.interval_rules import INTERVAL_RULES, interval_rule
from observer.poisson import poisson_rate_interval
from observer.speed_rules import SPEED_RULES, ExposureSpeeds, speed_rule
from observer.synthetic import network_logs
from observer.windows import Windows

BUILT_IN_INTERVALS = ("garwood", "jeffreys", "midp", "score")


class Wald:
    """Wald interval n -/+ z sqrt(n) (a toy: too narrow for small counts)."""

    def mean_interval(self, n: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
        z = special.ndtri(1.0 - alpha / 2.0)
        half = z * np.sqrt(n)
        return np.maximum(n - half, 0.0), n + half

    def confidence_distribution(self, n: np.ndarray, mu: np.ndarray, upper: bool
                                ) -> np.ndarray:
        return special.ndtr((mu - n) / np.sqrt(n))


@pytest.fixture
def wald():
    INTERVAL_RULES.register("wald", Wald)
    try:
        yield Wald
    finally:
        INTERVAL_RULES.unregister("wald")
    assert "wald" not in INTERVAL_RULES


@pytest.fixture(scope="module")
def logs(mini_net):
    return network_logs(np.random.default_rng(3), mini_net, duration_s=600.0,
                        rate_per_s=3.0 / 60.0)


def test_a_registered_interval_runs_through_the_estimate_command(wald, tmp_path, mini_net,
                                                                 mini_net_path, logs, capsys):
    tp, pp = tmp_path / "tracks.csv", tmp_path / "poses.csv"
    logs.tracks.to_csv(tp, index=False)
    logs.poses.to_csv(pp, index=False)
    with pytest.raises(SystemExit):
        main(["estimate", "--help"])
    assert "wald" in capsys.readouterr().out
    out = tmp_path / "out"
    rc = main(["estimate", "--net", str(mini_net_path), "--tracks", str(tp), "--poses",
               str(pp), "--out", str(out), "--quiet", "--no-figures", "--interval", "wald",
               "--speed-average", "pooled"])
    assert rc == 0
    est = pd.read_csv(out / "estimates.csv")
    # the same log in-process gives each link's phi; the pooled rule adds no speed variance,
    # so the bounds are Wald's of count / phi counts in exposure / phi
    res = estimate_from_logs(mini_net, logs.tracks, logs.poses,
                             ObserverConfig(interval="wald", speed_average="pooled"))
    seen = (est["exposure_s"] > 0).to_numpy()
    assert seen.sum() >= 5 and (est["count"] > 0).sum() >= 5
    n = est["count"].to_numpy(float) / res.dispersion
    t = est["exposure_s"].to_numpy(float) / res.dispersion
    z = special.ndtri(0.95)
    lo = np.maximum(n - z * np.sqrt(n), 0.0) / t * 60.0
    hi = (n + z * np.sqrt(n)) / t * 60.0
    np.testing.assert_allclose(est["lower_per_min"].to_numpy()[seen], lo[seen], rtol=1e-8)
    np.testing.assert_allclose(est["upper_per_min"].to_numpy()[seen], hi[seen], rtol=1e-8)
    jeffreys = estimate_from_logs(mini_net, logs.tracks, logs.poses,
                                  ObserverConfig(speed_average="pooled")).estimates
    counted = (est["count"] > 0).to_numpy()
    assert not np.allclose(est["upper_per_min"].to_numpy()[counted],
                           jeffreys["upper_per_min"].to_numpy()[counted])


def test_an_unregistered_rule_is_no_choice(wald):
    assert ObserverConfig(interval="wald").interval == "wald"
    INTERVAL_RULES.unregister("wald")
    with pytest.raises(ObserverInputError, match=r"^observer\.interval: expected one of "
                       r"'garwood', 'jeffreys', 'midp', 'score', got 'wald'$"):
        ObserverConfig(interval="wald")
    with pytest.raises(ValueError, match="unknown interval method 'wald'; known: garwood"):
        poisson_rate_interval(3, 60.0, 0.9, "wald")


def test_a_rule_object_may_be_passed_instead_of_a_name():
    a = poisson_rate_interval(np.array([0.0, 3.0, 7.5]), 60.0, 0.9, Wald())
    b = poisson_rate_interval(np.array([0.0, 3.0, 7.5]), 60.0, 0.9, interval_rule(Wald()))
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)


def test_a_registered_interval_corrects_for_detection(wald):
    counts, expo = np.array([4.0, 20.0, 60.0]), np.full(3, 600.0)
    r0, lo0, hi0 = detected_rate_interval(counts, expo, 0.9, "wald")
    r, lo, hi = detected_rate_interval(counts, expo, 0.9, "wald", Detection(180, 200))
    np.testing.assert_allclose(r, r0 / 0.9)
    assert np.all(lo >= lo0) and np.all(hi >= hi0)


def test_the_solve_fields_include_a_registered_rule(wald, mini_net, logs):
    obs = MovingObserver(mini_net)
    obs.feed_log(logs.tracks, logs.poses)
    cfg = ObserverConfig(interval="wald")
    pd.testing.assert_frame_equal(
        obs.estimate_table(cfg),
        estimate_from_logs(mini_net, logs.tracks, logs.poses, cfg).estimates,
        check_exact=True)


@pytest.mark.parametrize("name", BUILT_IN_INTERVALS)
@pytest.mark.parametrize("alpha", [0.1, 0.05])
def test_interval_bounds_are_roots_of_the_confidence_distribution(name, alpha):
    rule = interval_rule(name)
    n = np.array([0.5, 1.0, 3.0, 12.5, 80.0])
    lo, hi = rule.mean_interval(n, alpha)
    np.testing.assert_allclose(rule.confidence_distribution(n, lo, False), alpha / 2,
                               rtol=1e-7)
    np.testing.assert_allclose(rule.confidence_distribution(n, hi, True), 1 - alpha / 2,
                               rtol=1e-7)


def test_built_in_names_come_from_the_registries():
    assert INTERVAL_RULES.names() == BUILT_IN_INTERVALS
    assert SPEED_RULES.names() == ("link", "pooled", "paper")
    assert DISPERSION_RULES.names() == ("shrunk", "network", "link")
    for reg in (INTERVAL_RULES, SPEED_RULES, DISPERSION_RULES):
        assert all(e.summary for e in reg.entries())


def _windows() -> Windows:
    """Four windows on two links; the second and fourth saw nobody."""
    return Windows(t_s=np.array([0.0, 0.5, 1.0, 1.5]), vehicle=np.zeros(4, np.int64),
                   link=np.array([0, 0, 1, 1]), x2_m=np.zeros(4), x1_m=np.full(4, 10.0),
                   n=np.array([2, 0, 1, 0]), sum_speed=np.array([2.4, 0.0, 1.5, 0.0]),
                   sum_inv_speed=np.array([1 / 1.0 + 1 / 1.4, 0.0, 1 / 1.5, 0.0]))


def test_speed_rules():
    from observer.exposure import SpeedUnits, link_speeds, pooled_speed

    w = _windows()
    units = SpeedUnits(link=np.array([0, 0, 1]), weight=np.array([1, 1, 1]),
                       sum_speed=np.array([1.0, 1.4, 1.5]))
    cfg = ObserverConfig()
    pool = pooled_speed(w, cfg)
    pooled = speed_rule("pooled").speeds(w, units, 2, cfg)
    assert (pooled.window_mps == pool).all() and (pooled.link_mps == pool).all()
    assert (pooled.log_var == 0).all()
    paper = speed_rule("paper").speeds(w, units, 2, cfg)
    np.testing.assert_allclose(paper.window_mps[[0, 2]], [2 / (1 / 1.0 + 1 / 1.4), 1.5])
    # n = 0: the mean of every speed seen before (the prior before any)
    np.testing.assert_allclose(paper.window_mps[[1, 3]], [1.2, (2.4 + 1.5) / 3])
    assert np.isnan(paper.link_mps).all()
    link = speed_rule("link").speeds(w, units, 2, cfg)
    ls = link_speeds(w, units, 2, cfg)
    np.testing.assert_array_equal(link.window_mps, ls.speed_mps[w.link])
    np.testing.assert_array_equal(link.log_var, ls.log_var)
    quiet = speed_rule("link").speeds(w, units, 2, ObserverConfig(ci_speed=False))
    assert (quiet.log_var == 0).all()


def test_a_registered_speed_rule_is_used_by_the_estimator(mini_net, logs):
    @SPEED_RULES.register("constant")
    class Constant:
        """Every window at 1.3 m/s."""

        def speeds(self, windows, units, n_links, cfg):
            return ExposureSpeeds(np.full(len(windows), 1.3), np.full(n_links, 1.3),
                                  np.zeros(n_links))

    try:
        res = estimate_from_logs(mini_net, logs.tracks, logs.poses,
                                 ObserverConfig(speed_average="constant"))
    finally:
        SPEED_RULES.unregister("constant")
    assert (res.observations["speed_mps"] == 1.3).all()
    np.testing.assert_allclose(res.link_speed_mps, 1.3)


def test_dispersion_rules():
    s1, s2 = np.array([4.0, 0.0, 2.0]), np.array([10.0, 0.0, 2.0])
    np.testing.assert_allclose(dispersion_rule("link").link_phi(s1, s2, 10.0), [2.5, 1.0, 1.0])
    np.testing.assert_allclose(dispersion_rule("network").link_phi(s1, s2, 10.0), 2.0)
    np.testing.assert_allclose(dispersion_rule("shrunk").link_phi(s1, s2, 10.0),
                               [30 / 14, 2.0, 22 / 12])
    log_phi, window_phi = np.array([2.0, 3.0]), np.array([1.0, 1.5])
    assert dispersion_rule("link").profile_phi(log_phi, window_phi) is window_phi
    for scope in ("network", "shrunk"):
        assert dispersion_rule(scope).profile_phi(log_phi, window_phi) is log_phi


def test_a_dispersion_rule_object_is_used_as_it_is():
    class Twice:
        def link_phi(self, s1, s2, prior_hits):
            return np.full(len(s1), 2.0)

        def profile_phi(self, log_phi, window_phi):
            return log_phi

    link, hit_window, hit_unit = np.array([0, 1]), np.array([0, 0, 1]), np.array([0, 0, 1])
    np.testing.assert_array_equal(dispersion(link, hit_window, hit_unit, 2, Twice()), 2.0)
    with pytest.raises(ValueError, match="unknown dispersion scope 'nope'; known: shrunk"):
        dispersion(link, hit_window, hit_unit, 2, "nope")


def test_every_config_field_declares_unit_source_and_what_it_allows():
    from campus_core.fields import SOURCE_KINDS, spec_of, walk

    rows = list(walk(ObserverConfig))
    assert len(rows) == len(dataclasses.fields(ObserverConfig))
    for row in rows:
        assert row.spec is not None and row.spec.source_kind in SOURCE_KINDS, row.key
        if row.type.startswith("number"):
            assert row.spec.range is not None, row.key
            dimensionless = ("confidence", "speed_credibility_k", "dispersion_prior_hits")
            assert (row.spec.unit == "") == (row.key in dimensionless), row.key
    for name, reg in (("speed_average", SPEED_RULES), ("interval", INTERVAL_RULES),
                      ("dispersion_scope", DISPERSION_RULES)):
        assert spec_of(ObserverConfig, name).choices is reg
