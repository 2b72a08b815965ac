"""Runs on real maps as users bring them: load -> run -> estimate on each real map of
tests/data (a hand-edited SUMO network shipped gzipped, OpenStreetMap extracts of a
university campus and of a city centre), active sensing on every one, the shuttle on shared
paths, GIS out (estimates.geojson) and in (``estimate --crs EPSG:4326``), a map whose roads
allow only ``passenger``, and the node rule chosen in the TOML or on the command line."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cli import main
from campus_scenario.config import ScenarioConfig, load_scenario, replace
from campus_scenario.policies import make_policy
from sumo_net.net_reader import load_network
from sumo_net.osm import import_osm
from sumo_net.shared_paths import shared_paths_net

DATA = Path(__file__).resolve().parents[1] / "data"
BOLOGNA = DATA / "bologna" / "acosta_peds.net.xml.gz"
NORTHWESTERN = DATA / "northwestern" / "northwestern_campus.osm.gz"
NORTHWESTERN_800M = DATA / "northwestern" / "northwestern_campus_800m.osm.gz"
HELSINKI = DATA / "osm" / "helsinki_centre.osm.gz"
MINI = DATA / "mini" / "mini.net.xml"
#: Slowest walker of the default vType (m/s): a walker who entered a link this long before
#: the window ended has passed its middle.
SLOWEST_MPS = 0.75


@pytest.fixture(scope="module")
def imports(tmp_path_factory):
    out = tmp_path_factory.mktemp("imports")
    return {"northwestern": import_osm(NORTHWESTERN, out / "nu").net,
            "helsinki": import_osm(HELSINKI, out / "hel").net}


def _real_maps(imports) -> dict[str, Path]:
    return {"bologna": BOLOGNA, **imports}


def _counters_keep_the_walkers(out: Path) -> None:
    """Every link's counter equals its walkers' own passes of it (truth.csv), and no link a
    walker entered early enough in the window to reach its middle counts zero."""
    est = pd.read_csv(out / "estimates.csv")
    counted = est[est["method"] == "stationary_counter"].set_index("link")["count"]
    truth = pd.read_csv(out / "truth.csv")
    summary = json.loads((out / "summary.json").read_text())
    end = summary["measurement_window_s"][1]
    rule = truth[truth["passed_counter"]].groupby("link").size()
    assert counted.to_dict() == rule.reindex(counted.index, fill_value=0).to_dict()
    length = est.drop_duplicates("link").set_index("link")["length_m"]
    win = truth[truth["in_window"]]
    early = win[win["t_s"] <= end - length.reindex(win["link"]).to_numpy() / SLOWEST_MPS]
    walked = early.groupby("link").size()
    zero = [lid for lid in walked.index if counted.get(lid, 0) == 0]
    assert not zero, zero


# -- active sensing on any map --------------------------------------------------------------------
def test_width_gain_builds_on_every_real_map(imports):
    """width_gain used to end in KeyError (a SUMO junction id) on every imported map: drive
    links whose ends are not walking nodes. It builds on each real map, roads and shared
    paths, and every drive link's traversal takes its own length / speed."""
    cfg = replace(ScenarioConfig(), shuttle=replace(ScenarioConfig().shuttle,
                                                    policy="width_gain"))
    for name, path in _real_maps(imports).items():
        for drive in ("roads", "paths"):
            vclass = load_network(path, vclass="auto").vclass
            src = path if drive == "roads" else shared_paths_net(path, vclass).net
            net = load_network(src, vclass=vclass)
            policy = make_policy(cfg, net)
            gain = policy.gain
            assert set(gain.drive_ids) == set(net.drive_links), (name, drive)
            assert gain.gain_s.sum() > 0, (name, drive)
            for d, t in zip(gain.drive_ids, gain.drive_time_s, strict=True):
                if d not in net.links:  # a drive link of its own (no walking link)
                    geom = net.drive_link(d).geometry
                    assert t == pytest.approx(geom.length / cfg.shuttle.speed_mps), (name, d)


# -- load -> run -> estimate on each real map -----------------------------------------------------
@pytest.mark.sumo
def test_authored_gzipped_map_runs_and_estimates(tmp_path):
    """The hand-edited Bologna network, given as .net.xml.gz (``run --net`` used to append
    .net.xml and say it does not exist): the run picks its node rule and vehicle class,
    its counters keep the walkers, and ``estimate`` on the run's logs gives the run's
    moving-observer rows and an estimates.geojson in lon/lat."""
    import geopandas

    out = tmp_path / "run"
    assert main(["run", "--net", str(BOLOGNA), "--duration", "300", "--seed", "2",
                 "--policy", "width_gain", "--quiet", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["completed"] and s["node_rule"] == "decisions"
    assert s["shuttle_network"]["vclass"] == "bus"
    assert s["scenario"]["shuttle"]["vclass"] == "auto"
    assert s["shuttle_network"]["observed_links"] > 10
    _counters_keep_the_walkers(out)
    est = tmp_path / "est"
    assert main(["estimate", "--net", str(BOLOGNA), "--tracks", str(out / "tracks.csv"),
                 "--poses", str(out / "poses.csv"), "--no-figures", "--quiet",
                 "--out", str(est)]) == 0
    run_mo = pd.read_csv(out / "estimates.csv").query("method == 'moving_observer'")
    est_mo = pd.read_csv(est / "estimates.csv").query("method == 'moving_observer'")
    assert run_mo["count"].tolist() == est_mo["count"].tolist()
    gdf = geopandas.read_file(est / "estimates.geojson")
    assert gdf.crs.to_epsg() == 4326 and len(gdf) == len(est_mo)
    lon, lat = gdf.geometry.iloc[0].coords[0]
    assert 11.2 < lon < 11.4 and 44.4 < lat < 44.6  # Bologna


@pytest.mark.sumo
def test_campus_on_shared_paths_runs_and_estimates_from_lonlat(imports, tmp_path):
    """The university campus with ``--shuttle-drive paths``: the shuttle drives the footways
    between the buildings among the walkers (SUMO's vehicle keeps behind a walker ahead on
    its lane going its way: never within 0.3 m of one), sees more links than from the roads
    on the same seed (least_visited, 10 min; in 1 h, 88 % of the link length against 60 %),
    and ``estimate --crs EPSG:4326`` on the logs converted to lon/lat gives the same
    estimates as on the map-frame logs."""
    net_path = imports["northwestern"]
    runs = {}
    for drive in ("roads", "paths"):
        out = tmp_path / drive
        assert main(["run", "--net", str(net_path), "--duration", "600", "--seed", "4",
                     "--shuttle-drive", drive, "--quiet", "--out", str(out)]) == 0
        runs[drive] = json.loads((out / "summary.json").read_text())
        _counters_keep_the_walkers(out)
    roads, paths = (runs[d]["shuttle_network"] for d in ("roads", "paths"))
    assert runs["paths"]["scenario"]["shuttle"]["drive"] == "paths"
    assert paths["drivable_links"] >= 2.5 * roads["drivable_links"]
    assert paths["observed_links"] > roads["observed_links"], (roads, paths)
    assert paths["observed_drivable_links"] > roads["drivable_links"]  # off the roads
    out = tmp_path / "paths"
    poses = pd.read_csv(out / "poses.csv")
    tracks = pd.read_csv(out / "tracks.csv")
    m = tracks.merge(poses, on="time_s", suffixes=("", "_s"))
    dx, dy = m["x_m"] - m["x_m_s"], m["y_m"] - m["y_m_s"]
    c, s = np.cos(m["yaw_rad"]), np.sin(m["yaw_rad"])
    ahead, side = dx * c + dy * s, -dx * s + dy * c
    along = m["vx_mps"] * c + m["vy_mps"] * s
    # walkers ahead in its lane going its way: it keeps behind them (an oncoming walker is
    # not avoided by SUMO: they pass through each other, see sumo_net.shared_paths)
    leaders = (ahead > 0) & (side.abs() < 1.0) & (along > 0.3)
    assert leaders.any() and np.hypot(dx, dy)[leaders].min() > 0.3
    # the logs in lon/lat, through the network's own projection
    proj = load_network(net_path).projection()
    geo = tmp_path / "geo"
    geo.mkdir()
    lon, lat = proj.to_lonlat(tracks["x_m"], tracks["y_m"])
    turn = -proj.yaw_to_map(lon, lat, np.zeros(len(tracks)))  # map frame -> east-north
    ve = np.cos(turn) * tracks["vx_mps"] - np.sin(turn) * tracks["vy_mps"]
    vn = np.sin(turn) * tracks["vx_mps"] + np.cos(turn) * tracks["vy_mps"]
    tracks.drop(columns=["x_m", "y_m"]).assign(lon_deg=lon, lat_deg=lat, vx_mps=ve,
                                               vy_mps=vn).to_csv(geo / "tracks.csv",
                                                                 index=False)
    plon, plat = proj.to_lonlat(poses["x_m"], poses["y_m"])
    # headings east-counter-clockwise: the map yaw less the grid convergence
    east = proj.yaw_to_map(plon, plat, np.zeros(len(poses)))
    poses.drop(columns=["x_m", "y_m"]).assign(lon_deg=plon, lat_deg=plat,
                                             yaw_rad=poses["yaw_rad"] - east).to_csv(
        geo / "poses.csv", index=False)
    shared = Path(runs["paths"]["network"])
    for name, extra, tr, po in (("xy", [], out / "tracks.csv", out / "poses.csv"),
                                ("ll", ["--crs", "EPSG:4326"], geo / "tracks.csv",
                                 geo / "poses.csv")):
        assert main(["estimate", "--net", str(shared), "--tracks", str(tr), "--poses",
                     str(po), *extra, "--no-figures", "--quiet",
                     "--out", str(tmp_path / name)]) == 0
    a = pd.read_csv(tmp_path / "xy" / "estimates.csv")
    b = pd.read_csv(tmp_path / "ll" / "estimates.csv")
    assert a["count"].tolist() == b["count"].tolist()
    assert np.allclose(a["exposure_s"], b["exposure_s"], rtol=1e-6, atol=1e-6)


@pytest.mark.sumo
def test_city_extract_runs_with_width_gain(imports, tmp_path):
    """The Helsinki extract (the project's first real map) with width_gain, which crashed
    before the first step."""
    out = tmp_path / "run"
    assert main(["run", "--net", str(imports["helsinki"]), "--duration", "300", "--seed", "1",
                 "--policy", "width_gain", "--quiet", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["completed"] and s["shuttle_network"]["drive_links_driven"] > 3
    _counters_keep_the_walkers(out)


@pytest.mark.sumo
def test_map_frame_geojson_on_a_map_without_projection(tmp_path):
    import geopandas

    out = tmp_path / "run"
    assert main(["run", "--net", str(MINI), "--duration", "120", "--quiet",
                 "--out", str(out)]) == 0
    doc = json.loads((out / "estimates.geojson").read_text())
    assert doc["frame"] == "map"
    net = load_network(MINI)
    est = pd.read_csv(out / "estimates.csv")
    mo = est[est["method"] == "moving_observer"].set_index("link")
    for f in doc["features"]:
        p = f["properties"]
        lk = net.link(p["link"])
        assert np.allclose(f["geometry"]["coordinates"], np.asarray(lk.geometry.coords),
                           atol=1e-3)
        assert p["sumo_edges"] == list(lk.ped_edges)
        assert p["count"] == mo.loc[p["link"], "count"]
        assert p["reliable"] == bool(mo.loc[p["link"], "exposure_s"] >= 60)
    assert len(geopandas.read_file(out / "estimates.geojson")) == len(net.links)


# -- the vehicle class and the node rule, chosen --------------------------------------------------
def _passenger_map(tmp_path: Path) -> Path:
    p = tmp_path / "passenger.net.xml"
    p.write_text(MINI.read_text().replace('disallow="pedestrian"', 'allow="passenger"'))
    return p


@pytest.mark.sumo
def test_passenger_only_roads_run_without_options(tmp_path):
    """Road lanes that allow only ``passenger``: the run used to fail at once ("the shuttle
    can drive nowhere"); it runs as passenger and says so."""
    out = tmp_path / "run"
    assert main(["run", "--net", str(_passenger_map(tmp_path)), "--duration", "120",
                 "--quiet", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["shuttle_network"]["vclass"] == "passenger"
    assert s["shuttle_network"]["drive_links_driven"] > 0
    assert 'vClass="passenger"' in (out / "sumo" / "demand.rou.xml").read_text()


def test_no_drivable_class_is_one_line(tmp_path, fails):
    p = tmp_path / "bike.net.xml"
    p.write_text(MINI.read_text().replace('disallow="pedestrian"', 'allow="bicycle"'))
    fails(["run", "--net", str(p), "--duration", "60", "--out", str(tmp_path / "o")],
          "the shuttle can drive nowhere", "lanes allow bicycle, pedestrian",
          "passenger: no lane allows it")


def test_node_rule_in_the_toml_and_on_the_command_line(tmp_path, capsys):
    toml = tmp_path / "s.toml"
    toml.write_text(f'[map]\nsource = "{BOLOGNA}"\nnode_rule = "junctions"\n')
    cfg, _ = load_scenario(toml)
    assert cfg.map == str(BOLOGNA) and cfg.node_rule == "junctions"
    toml.write_text('[map]\nsource = "x.net.xml"\nrule = "junctions"\n')
    with pytest.raises(Exception, match=r"\[map\].*unknown key 'rule'.*source, node_rule"):
        load_scenario(toml)
    toml.write_text(f'map = "{BOLOGNA}"\nnode_rule = "decisions"\n')
    assert load_scenario(toml)[0].node_rule == "decisions"
    for rule, links in (("junctions", 308), ("decisions", 246)):
        assert main(["run", "--net", str(BOLOGNA), "--node-rule", rule, "--check",
                     "--out", str(tmp_path / rule)]) == 0
        assert f"{links} links" in capsys.readouterr().out


def test_shipped_scenarios_keep_their_defaults():
    cfg = ScenarioConfig()
    assert (cfg.node_rule, cfg.shuttle.vclass, cfg.shuttle.drive) == ("auto", "auto", "roads")
    net = load_network(cfg.map_path())
    assert net.node_rule == "junctions" and net.vclass == "delivery"


def test_shared_paths_copy_is_cached_and_named_after_the_map(tmp_path):
    src = tmp_path / "mini.net.xml"
    shutil.copyfile(MINI, src)
    a = shared_paths_net(src, "delivery", cache=tmp_path / "cache")
    b = shared_paths_net(src, "delivery", cache=tmp_path / "cache")
    assert a.net == b.net and a.net.name == "mini.paths.net.xml" and a.opened == ("2to5",)
    assert src.read_bytes() == MINI.read_bytes()


def _seen_share(net, cfg: ScenarioConfig, seed: int, horizon_s: float, gain) -> float:
    """Drive ``cfg``'s policy over the drive graph for ``horizon_s`` (each drive link takes
    its drive time) and return the share of link length with any expected exposure (the
    moving-observer windows along the path driven, from geometry alone)."""
    from campus_scenario.cosim import start_links

    rows = {d: i for i, d in enumerate(gain.drive_ids)}
    policy = make_policy(cfg, net)
    policy_rng, start_rng = np.random.default_rng(seed).spawn(2)
    (link,) = start_links(cfg, net, start_rng)
    seen = np.zeros(len(net.link_ids))
    t = 0.0
    while t < horizon_s:
        policy.visited("gem0", link)
        t += float(gain.drive_time_s[rows[link]])
        seen += gain.gain_s[rows[link]]
        link = policy.choose("gem0", link, net.drive_successors[link], policy_rng)
    lengths = net.lengths_m
    return float(lengths[seen > 0].sum() / lengths.sum())


def test_width_gain_leaves_the_links_it_has_seen(imports):
    """On the campus's roads every link within width_gain's 3-link lookahead is soon seen;
    planning within the lookahead alone then circled them (a third of what least_visited
    sees in 30 min, measured: 7-28 % of the link length against 54-60 %). Heading for the
    best drive link beyond the horizon, it sees as much as least_visited, seed by seed."""
    from campus_scenario.active_sensing import exposure_gain

    net = load_network(imports["northwestern"])
    base = ScenarioConfig()
    gain = exposure_gain(net, base.observer, base.walkers.speed_mean_mps,
                         base.shuttle.speed_mps)
    wg = replace(base, shuttle=replace(base.shuttle, policy="width_gain"))
    for seed in range(5):
        lv = _seen_share(net, base, seed, 1800.0, gain)
        assert _seen_share(net, wg, seed, 1800.0, gain) >= 0.9 * lv, seed


def test_lonlat_logs_need_a_projection_and_their_columns(tmp_path, fails):
    tracks = tmp_path / "tracks.csv"
    poses = tmp_path / "poses.csv"
    tracks.write_text("time_s,track_id,lon_deg,lat_deg\n1,0,11.3,44.49\n")
    poses.write_text("time_s,vehicle_id,lon_deg,lat_deg,yaw_rad\n1,g,11.3,44.49,0\n")
    base = ["estimate", "--tracks", str(tracks), "--poses", str(poses), "--no-figures",
            "--out", str(tmp_path / "o")]
    fails([*base, "--net", str(MINI), "--crs", "EPSG:4326"], str(tracks),
          "carries no projection")
    fails([*base, "--net", str(BOLOGNA), "--crs", "EPSG:3857"], "--crs 'EPSG:3857'",
          "expected one of map, EPSG:4326")
    poses.write_text("time_s,vehicle_id,x_m,y_m,yaw_rad\n1,g,0,0,0\n")
    fails([*base, "--net", str(BOLOGNA), "--crs", "epsg:4326"], str(poses),
          "missing column(s) lon_deg, lat_deg")


def test_every_link_of_every_real_map_has_a_counter(imports, tmp_path):
    """Under the default node rule no link of a real map is left without a stationary
    counter (one used to read zero: a road pair with one sidewalk of 0.92 m and one of 1.05 m
    between two junctions of the 800 m campus was a link, and a loop counts every walker only
    on a lane of at least 1 m), on the roads and on the shared paths."""
    from campus_scenario.counters import counter_lanes

    maps = {**_real_maps(imports), "northwestern_800m": import_osm(
        NORTHWESTERN_800M, tmp_path / "nu800").net}
    for name, path in maps.items():
        vclass = load_network(path, vclass="auto").vclass
        for src in (path, shared_paths_net(path, vclass).net):
            net = load_network(src, vclass=vclass)
            uncounted = [lk.id for lk in net.links.values()
                         if not counter_lanes(lk, net.lane_lengths_m)]
            assert not uncounted, (name, src.name, uncounted[:5])
