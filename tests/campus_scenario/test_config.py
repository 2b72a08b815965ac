"""Scenario TOML -> frozen dataclasses, and the errors bad files get."""

from __future__ import annotations

import re

import pytest

from campus_scenario.config import DEFAULT_SCENARIO, ScenarioConfig, load_scenario
from campus_scenario.demand import link_rates, mean_factor, profile_pieces, resolve_routes
from campus_scenario.policy import LeastVisited
from sumo_net.errors import InputError


def test_default_scenario_is_the_papers_study():
    cfg, _ = load_scenario()
    assert DEFAULT_SCENARIO.is_file()
    assert cfg.duration_s == 3600 and cfg.demand.rate_per_min == 1.62
    assert cfg.shuttle.count == 1 and cfg.shuttle.speed_mps == 3.5
    assert cfg.shuttle.policy == "least_visited"
    assert (cfg.observer.range_m, cfg.observer.fov_deg) == (20.0, 160.0)
    assert cfg.walkers.speed_mean_mps == 1.5 and cfg.walkers.speed_sd_mps == 0.4
    assert cfg.map_path().name == "campus.net.xml" and cfg.map_path().is_file()


def _load(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text)
    return load_scenario(p)[0]


@pytest.mark.parametrize("text, fragments", [
    ("[scenario]\nduraton_s = 5\n", ["unknown key 'duraton_s'", "allowed: name, map, duration_s"]),
    ("[demand]\nrate = 1\n", ["[demand]", "unknown key 'rate'", "rate_per_min"]),
    ("[demand]\nrate_per_min = -1.0\n", ["demand.rate_per_min: expected a number > 0"]),
    ("[demand]\nrate_per_min = 0\n", ["demand.rate_per_min: expected a number > 0"]),
    ("[scenario]\nduration_s = 0\n", ["scenario.duration_s: expected a number in (0, 604800]"]),
    ("[scenario]\nduration_s = -60\n", ["duration_s: expected a number in (0, 604800] (s)"]),
    ("[shuttle]\ncount = 0\n", ["shuttle.count: expected an integer >= 1, got 0"]),
    ("[shuttle]\npolicy = 'random'\n", ["policy", "least_visited"]),
    ("[scenario]\nduration_s = 'long'\n", ["duration_s", "expected a number"]),
    ("[[demand.routes]]\nrate_per_min = 1.0\n", ["either links"]),
    ("[[demand.routes]]\norigin = '1'\ndestination = '2'\nrate_per_min = 0.0\n",
     ["demand.routes.rate_per_min: expected a number > 0"]),
    ("[observer]\nfov = 3\n", ["[observer]", "unknown key 'fov'"]),
    ("not toml ===", ["not valid TOML"]),
])
def test_bad_files_name_file_and_key(tmp_path, text, fragments):
    with pytest.raises(InputError) as e:
        _load(tmp_path, text)
    msg = str(e.value)
    assert msg.startswith(str(tmp_path / "s.toml"))
    assert "\n" not in msg
    for f in fragments:
        assert f in msg


def test_routes_superpose_into_link_rates(campus_net, tmp_path):
    cfg = _load(tmp_path, """
[[demand.routes]]
origin = "20"
destination = "26"
rate_per_min = 2.0
[[demand.routes]]
links = ["20->22"]
rate_per_min = 0.5
""")
    routes = resolve_routes(campus_net, cfg.demand)
    assert routes[0].links[0].startswith("20->") and routes[0].links[-1].endswith("->26")
    lam = link_rates(campus_net, routes) * 60
    idx = campus_net.link_ids.index("20->22")
    # eq. 2: a link's rate is the sum of the rates of the routes through it
    expect = 0.5 + (2.0 if "20->22" in routes[0].links else 0.0)
    assert lam[idx] == pytest.approx(expect)
    assert lam.sum() == pytest.approx(2.0 * len(routes[0].links) + 0.5)


def test_shortest_route_is_minimum_length(campus_net):
    import networkx as nx

    cfg = ScenarioConfig()
    from campus_scenario.config import DemandConfig, RouteDemand

    d = DemandConfig(routes=(RouteDemand(1.0, origin="1", destination="27"),))
    (r,) = resolve_routes(campus_net, d)
    length = sum(campus_net.link(lid).length_m for lid in r.links)
    assert length == pytest.approx(
        nx.shortest_path_length(campus_net.graph, "1", "27", weight="length_m"))
    assert cfg.demand.rate_per_min == 1.62


def test_unknown_and_unreachable_routes(mini_net):
    from campus_scenario.config import DemandConfig, RouteDemand

    with pytest.raises(InputError, match="unknown junction '99'"):
        resolve_routes(mini_net, DemandConfig(routes=(RouteDemand(1, origin="1",
                                                                  destination="99"),)))
    with pytest.raises(InputError, match="does not lead to"):
        resolve_routes(mini_net, DemandConfig(routes=(RouteDemand(1, links=("1->2", "3->4")),)))
    with pytest.raises(InputError, match="unknown link"):
        resolve_routes(mini_net, DemandConfig(links=("1->9",)))


def test_unreachable_od_pair():
    from campus_scenario.config import DemandConfig, RouteDemand
    from sumo_net.network import PedestrianNetwork

    net = PedestrianNetwork.from_polylines({"a": (0, 0), "b": (100, 0), "c": (0, 500),
                                            "d": (100, 500)}, [("a", "b"), ("c", "d")])
    with pytest.raises(InputError, match="'d' is unreachable from origin 'a'"):
        resolve_routes(net, DemandConfig(routes=(RouteDemand(1, origin="a", destination="d"),)))


def test_profile_pieces_and_mean():
    from campus_scenario.config import DemandConfig, ProfilePiece

    d = DemandConfig(profile=(ProfilePiece(0, 1.0), ProfilePiece(600, 3.0),
                              ProfilePiece(1200, 1.0)))
    assert profile_pieces(d, 1800) == [(0, 600, 1.0), (600, 1200, 3.0), (1200, 1800, 1.0)]
    assert mean_factor(d, 1800) == pytest.approx(5 / 3)
    assert profile_pieces(d, 900) == [(0, 600, 1.0), (600, 900, 3.0)]
    with pytest.raises(InputError, match="that start at start_s = 0"):
        DemandConfig(profile=(ProfilePiece(10, 1.0),))


def test_least_visited_policy(campus_net):
    import numpy as np

    pol = LeastVisited(campus_net)
    rng = np.random.default_rng(0)
    # a link with two onward options besides the U-turn
    link, opts = next((lk, o) for lk, o in campus_net.drive_successors.items()
                      if len([x for x in o if x != campus_net.link(lk).reverse_id]) == 2)
    cand = [o for o in opts if o != campus_net.link(link).reverse_id]
    assert all(pol.choose("v", link, opts, rng) in cand for _ in range(20))
    pol.visited("v", cand[0])
    assert all(pol.choose("v", link, opts, rng) == cand[1] for _ in range(10))
    pol.visited("v", cand[1])
    picks = [pol.choose("v", link, opts, rng) for _ in range(60)]
    assert set(picks) == set(cand)  # ties broken by the generator
    # the U-turn only when it is the only option
    rev = campus_net.link(link).reverse_id
    assert pol.choose("v", link, (rev,), rng) == rev


def test_the_fusion_section_is_a_typed_part_of_the_scenario(tmp_path):
    """One loader: [perception.fusion.*] tables become the fusion package's dataclasses, with
    unknown keys and wrong types refused like in every other section."""
    from fusion.config import FusionPerceptionConfig

    ok = tmp_path / "ok.toml"
    ok.write_text('[perception]\nmode = "fusion"\n[perception.fusion.camera]\n'
                  'yaws_deg = [40, -40]\n[perception.fusion.association]\nmethod = "mlf"\n')
    cfg, _ = load_scenario(ok)
    f = cfg.perception.fusion
    assert isinstance(f, FusionPerceptionConfig)
    assert f.camera.yaws_deg == (40.0, -40.0) and f.association.method == "mlf"
    cases = [
        ("[perception.fusion.lidarr]\nx = 1\n",
         ["unknown key 'lidarr'; allowed: lidar, camera, localization, static_map, "
          "dynamic_means, association, noise, batch_s"]),
        ("[perception.fusion.lidar]\nrate_hz = 'fast'\n",
         ["perception.fusion.lidar.rate_hz: expected a number, got 'fast'"]),
        ("[perception.fusion.lidar]\nrate_hz = -1\n",
         ["lidar.rate_hz: expected a number > 0 (Hz), got -1"]),
        ("[perception.fusion.association]\nmethod = 'best'\n",
         ["association.method: expected one of 'df', 'mlf'"]),
    ]
    for body, fragments in cases:
        bad = tmp_path / "bad.toml"
        bad.write_text(body)
        with pytest.raises(InputError) as exc:
            load_scenario(bad)
        msg = str(exc.value)
        assert str(bad) in msg and "\n" not in msg, msg
        for f in fragments:
            assert f in msg, msg


def test_policy_and_perception_names_come_from_their_registries(tmp_path):
    """A registered policy or perception model is a valid choice in a scenario file (the
    config reads the names when it checks them); an unknown one is refused naming the field
    and every registered name."""
    from campus_scenario.perceptions import PERCEPTIONS
    from campus_scenario.policies import POLICIES

    text = '[shuttle]\npolicy = "toy_policy"\n[perception]\nmode = "toy_perception"\n'
    with pytest.raises(InputError, match=re.escape(
            "shuttle.policy: expected one of 'least_visited', 'width_gain', got 'toy_policy'")):
        _load(tmp_path, text)
    POLICIES.register("toy_policy", LeastVisited.from_config)
    PERCEPTIONS.register("toy_perception", "campus_scenario.oracle:OraclePerception.from_config")
    try:
        cfg = _load(tmp_path, text)
        assert (cfg.shuttle.policy, cfg.perception.mode) == ("toy_policy", "toy_perception")
        with pytest.raises(InputError, match=re.escape(
                "perception.mode: expected one of 'oracle', 'fusion', 'toy_perception', got "
                "'radar'")):
            _load(tmp_path, '[perception]\nmode = "radar"\n')
    finally:
        POLICIES.unregister("toy_policy")
        PERCEPTIONS.unregister("toy_perception")
    from campus_scenario.config import ShuttleConfig

    with pytest.raises(InputError, match="got 'toy_policy'"):  # gone once unregistered
        ShuttleConfig(policy="toy_policy")


def test_make_policy_and_make_perception_build_the_named_built_ins(campus_net):
    import numpy as np

    from campus_scenario.active_sensing import WidthGain
    from campus_scenario.config import replace
    from campus_scenario.oracle import OraclePerception
    from campus_scenario.perceptions import make_perception
    from campus_scenario.policies import make_policy

    cfg = ScenarioConfig()
    assert type(make_policy(cfg, campus_net)) is LeastVisited
    wg_cfg = replace(cfg, shuttle=replace(cfg.shuttle, policy="width_gain", lookahead_links=2))
    wg = make_policy(wg_cfg, campus_net)
    assert isinstance(wg, WidthGain) and wg.lookahead == 2
    assert wg.gain.gain_s.shape == (len(campus_net.drive_successors), len(campus_net.link_ids))
    p_cfg = replace(cfg, perception=replace(cfg.perception, oracle_identity="tracker",
                                            oracle_track_gap_s=2.5, candidate_margin_m=3.0),
                    walkers=replace(cfg.walkers, cyclist_share=0.1))
    oracle = make_perception(p_cfg, campus_net, np.random.default_rng(0))
    assert isinstance(oracle, OraclePerception)
    assert (oracle.identity, oracle.track_gap_s, oracle.candidate_margin_m) == ("tracker", 2.5,
                                                                                 3.0)
    assert oracle.skip_prefix == "cyc_"  # cyclists are not tracked when there are any
    assert make_perception(cfg, campus_net, np.random.default_rng(0)).skip_prefix == ""


def test_field_messages_are_one_line_naming_the_key():
    """The one validator's wording, and the cross-field rules worded like it."""
    from campus_scenario.config import (
        DemandConfig,
        PerceptionConfig,
        ProfilePiece,
        RouteDemand,
        ShuttleConfig,
        WalkerConfig,
    )

    cases = [
        (lambda: ShuttleConfig(speed_mps=20.0),
         "shuttle.speed_mps: expected a number in (0, 15] (m/s), got 20.0"),
        (lambda: ShuttleConfig(count=2, start_links=("a",)),
         "shuttle.start_links: expected one link per shuttle (count = 2), got 1"),
        (lambda: WalkerConfig(speed_min_mps=1.6),
         "walkers.speed_mean_mps: expected speed_min_mps < speed_mean_mps < speed_max_mps"),
        (lambda: WalkerConfig(group_size_probs=(0.1,) * 10),
         "walkers.group_size_probs: expected 1 to 6 probabilities"),
        (lambda: WalkerConfig(group_spacing_m=3.0),
         "walkers.group_spacing_m: expected a number in [0, 2] (m), got 3.0"),
        (lambda: WalkerConfig(link_pace_classes_mps=(3.0,)),
         "walkers.link_pace_classes_mps: expected paces in [0.75, 2.5] m/s, got 3.0"),
        (lambda: PerceptionConfig(oracle_identity="guess"),
         "perception.oracle_identity: expected one of 'person', 'tracker', got 'guess'"),
        (lambda: PerceptionConfig(clutter_per_100m=-1.0),
         "perception.clutter_per_100m: expected a number >= 0 (1/(100 m)), got -1.0"),
        (lambda: DemandConfig(count_start_hour=24),
         "demand.count_start_hour: expected an integer in [0, 23] (h), got 24"),
        (lambda: ProfilePiece(-1.0, 1.0), "demand.profile.start_s: expected a number >= 0"),
        (lambda: RouteDemand(1.0, origin="1"),
         "demand.routes: expected origin and destination both given"),
        (lambda: RouteDemand(1.0, links=("1->2",), origin="1"),
         "demand.routes: expected either links = [...] or origin and destination"),
        (lambda: ScenarioConfig(step_s=2.0),
         "scenario.step_s: expected a number in (0, 1] (s), got 2.0"),
        (lambda: ScenarioConfig(warmup_s=90.0),
         "scenario.warmup_s: expected a multiple of 60 s"),
    ]
    for make, message in cases:
        with pytest.raises(InputError) as exc:
            make()
        assert str(exc.value).startswith(message), str(exc.value)
        assert "\n" not in str(exc.value)
