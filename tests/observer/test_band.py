"""The observed-stretch band per link: its own walk half-width, capped at the sensing range."""

import dataclasses

import numpy as np
import pytest

from observer.config import ObserverConfig
from observer.estimate import estimate_from_logs
from observer.synthetic import parallel_paths, synthetic_logs
from sumo_net.network import PedestrianNetwork

HALFWIDTHS = (1.5, 5.2, 30.0)  # a footpath, a road with sidewalks, a merged OSM plaza


def _with_halfwidths(net: PedestrianNetwork) -> PedestrianNetwork:
    links = [dataclasses.replace(lk, walk_halfwidth_m=HALFWIDTHS[i // 2])
             for i, lk in enumerate(net.links.values())]
    return PedestrianNetwork(net.nodes, links)


@pytest.fixture(scope="module")
def logs():
    return synthetic_logs(np.random.default_rng(2), n_paths=3, duration_s=600.0,
                          sidewalk_offset_m=1.0)


def test_bands_and_tolerances_per_link():
    net = _with_halfwidths(parallel_paths(3))
    cfg = ObserverConfig()
    np.testing.assert_allclose(cfg.bands(net), [1.5, 1.5, 5.2, 5.2, 20.0, 20.0])
    np.testing.assert_allclose(cfg.tolerances(net), [2.5, 2.5, 6.2, 6.2, 31.0, 31.0])
    assert cfg.wide_links(net) == ["a2->b2", "b2->a2"]
    old = ObserverConfig(halfwidth_source="network")
    np.testing.assert_allclose(old.bands(net), 20.0)
    np.testing.assert_allclose(ObserverConfig(visibility_halfwidth_m=2.0).bands(net), 2.0)
    np.testing.assert_allclose(ObserverConfig(band_cap_m=10.0).bands(net)[4:], 10.0)


def test_one_wide_link_no_longer_blinds_the_whole_network(logs):
    net = _with_halfwidths(logs.network)
    # the network's largest half-width (30 m, capped at the 20 m range) for every link:
    # no stretch of any link is ever fully inside the sector, nothing is estimated
    old = estimate_from_logs(net, logs.tracks, logs.poses, ObserverConfig.legacy())
    assert (old.estimates["observations"] == 0).all()
    new = estimate_from_logs(net, logs.tracks, logs.poses, ObserverConfig())
    e = new.estimates.set_index("link")
    assert (e.loc[["a0->b0", "b0->a0", "a1->b1", "b1->a1"], "observations"] > 20).all()
    assert (e.loc[["a2->b2", "b2->a2"], "observations"] == 0).all()
    note = [n for n in new.notes if "wider than" in n]
    assert len(note) == 1 and "a2->b2" in note[0] and "b2->a2" in note[0]
    assert "a0->b0" not in note[0]
