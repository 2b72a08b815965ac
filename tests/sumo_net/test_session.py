"""The libsumo adapter: a real simulation on the mini map."""

from __future__ import annotations

import numpy as np
import pytest
import sumolib
from shapely.geometry import LineString, Point

from sumo_net.session import (
    NearbyPersons,
    SumoError,
    SumoSession,
    angle_to_yaw,
    stack_nearby,
    yaw_to_angle,
)

pytestmark = pytest.mark.sumo

ROUTES = """<routes>
<vType id="ped" vClass="pedestrian" desiredMaxSpeed="1.5"/>
<vType id="shuttle" vClass="passenger" length="3.0" maxSpeed="5"/>
<personFlow id="f" type="ped" begin="0" end="120" period="exp(0.2)">
  <walk edges="1to2 2to3"/>
</personFlow>
</routes>
"""


@pytest.fixture
def routes(tmp_path):
    p = tmp_path / "r.rou.xml"
    p.write_text(ROUTES)
    return p


def test_snapshots_see_walkers_on_their_lanes(mini_net_path, routes):
    net = sumolib.net.readNet(str(mini_net_path))
    seen = 0
    with SumoSession(mini_net_path, routes=[routes], step_s=0.1, seed=3,
                     options=["--pedestrian.striping.dawdling", "0"]) as s:
        s.add_vehicle("gem", ["1to2", "2to3", "3to4", "4to1"], type_id="shuttle", speed_mps=3.5)
        for _ in range(600):
            s.step()
            snap = s.snapshot()
            assert snap.person_xy.shape == (len(snap.person_ids), 2)
            assert snap.vehicle_pose.shape == (len(snap.vehicle_ids), 3)
            for pid, xy, road, pos in zip(snap.person_ids, snap.person_xy, snap.person_road,
                                          snap.person_lanepos, strict=True):
                if road.startswith(":"):
                    continue  # walkingarea / crossing
                lane = net.getEdge(road).getLane(0)
                assert lane.allows("pedestrian"), pid
                d = LineString(lane.getShape()).distance(Point(xy))
                assert d <= lane.getWidth() / 2 + 0.05, (pid, road, d)
                assert -0.01 <= pos <= lane.getLength() + 0.01
                seen += 1
        assert s.time_s == pytest.approx(60.0)
        assert list(s.vehicle_ids()) == ["gem"]
        _x, _y, _yaw = s.vehicle_poses()[0]
        # the shuttle drives east on 1to2 (or has turned on to the next edge)
        assert s.vehicle_speed("gem") == pytest.approx(3.5, abs=0.6)
    assert seen > 100


def test_context_subscription_returns_nearby_persons(mini_net_path, routes):
    with SumoSession(mini_net_path, routes=[routes], seed=1) as s:
        s.add_vehicle("gem", ["1to2"], type_id="shuttle", speed_mps=0.0)
        s.step()
        s.subscribe_persons_near("gem", 40.0)
        for _ in range(300):
            s.step()
        near_p = s.persons_near("gem")
        pose = s.vehicle_poses()[0]
        allxy = s.person_xy()
        near = np.hypot(*(allxy - pose[:2]).T) <= 40.0
        assert len(near_p) > 0 and set(near_p.ids) == set(s.person_ids()[near])
        assert list(near_p.ids) == sorted(near_p.ids)
        # the arrays agree with the per-person getters
        order = {p: i for i, p in enumerate(s.person_ids())}
        idx = [order[p] for p in near_p.ids]
        assert np.allclose(near_p.xy, allxy[idx])
        assert np.allclose(near_p.speed, s.person_speed()[idx])
        assert np.allclose(np.hypot(*near_p.vxy.T), near_p.speed)


def test_batched_context_results_equal_the_per_step_arrays(mini_net_path, routes):
    """The loop keeps SUMO's raw context results; converting many steps at once
    (stack_nearby) gives exactly, bit for bit, the arrays of converting each step alone,
    also when some steps were already converted (a consumer read their arrays)."""
    with SumoSession(mini_net_path, routes=[routes], seed=1) as s:
        s.add_vehicle("gem", ["1to2"], type_id="shuttle", speed_mps=0.0)
        s.step()
        s.subscribe_persons_near("gem", 40.0)
        raws = []
        for _ in range(400):
            s.step()
            res = s._sumo.vehicle.getContextSubscriptionResults("gem")
            if res:
                raws.append(dict(res))
    assert len(raws) > 50
    one_by_one = [NearbyPersons.from_context(r) for r in raws]
    xy = np.concatenate([p.xy for p in one_by_one])
    speed = np.concatenate([p.speed for p in one_by_one])
    yaw = np.concatenate([p.yaw for p in one_by_one])
    ids = [i for p in one_by_one for i in p.ids]
    batch = [NearbyPersons.from_context(r) for r in raws]
    for p in batch[::7]:  # some already converted
        _ = p.xy
    got = stack_nearby(batch)
    assert got[0] == ids
    for a, b in zip(got[1:], (xy, speed, yaw), strict=True):
        assert a.shape == b.shape and np.array_equal(a, b)
    assert np.array_equal(yaw, angle_to_yaw([r[i][0x43] for r in raws for i in sorted(r)]))
    empty = stack_nearby([])
    assert empty[0] == [] and empty[1].shape == (0, 2)


def test_route_index_keeps_passed_edges_and_arrivals_are_reported(mini_net_path, routes):
    """What the loop's steering relies on: SUMO keeps the passed edges at the front of a route
    also after setRoute (the route index goes on counting them), and a vehicle whose route
    runs out arrives and is reported once."""
    with SumoSession(mini_net_path, routes=[routes], step_s=0.1, seed=3) as s:
        s.add_vehicle("gem", ["1to2", "2to3"], type_id="shuttle", speed_mps=3.5)
        seen, arrived_at = [], None
        for _ in range(2000):
            s.step()
            if "gem" in s.arrived_vehicle_ids():
                arrived_at = s.time_s
                break
            if "gem" not in s.vehicle_id_list():
                continue
            k = s.vehicle_route_index("gem")
            road = s.vehicle_road("gem")
            if not road.startswith(":"):
                seen.append((k, road))
            if road == "2to3" and len(s._sumo.vehicle.getRoute("gem")) == 2:
                s.set_route("gem", ["2to3", "3to4"])  # begins with the current edge
                assert s.vehicle_route_index("gem") == 1  # 1to2 is still in front
        assert arrived_at is not None and "gem" not in s.vehicle_id_list()
        s.step()
        assert "gem" not in s.arrived_vehicle_ids()  # reported in one step only
    assert dict(seen) == {0: "1to2", 1: "2to3", 2: "3to4"}


def test_second_session_refused(mini_net_path, routes):
    with SumoSession(mini_net_path, routes=[routes]):
        with pytest.raises(RuntimeError, match="already running"):
            SumoSession(mini_net_path, routes=[routes]).__enter__()
    # after close a new one may start
    with SumoSession(mini_net_path, routes=[routes]) as s:
        assert s.sumo_step_wall_s == 0.0 < s.sumo_start_wall_s  # loading is not a step
        s.step()
        assert s.sumo_step_wall_s > 0.0


def test_bound_calls_equal_libsumos_and_refuse_a_closed_session(mini_net_path, routes):
    """The per-step reads go to libsumo's compiled functions: the same values as libsumo's
    public API, and a closed (or never started) session refuses them instead of calling
    into a SUMO that is not running."""
    fresh = SumoSession(mini_net_path, routes=[routes])
    with pytest.raises(RuntimeError, match="not running"):
        fresh.step()
    with pytest.raises(RuntimeError, match="not running"):
        fresh.departed_person_ids()
    with SumoSession(mini_net_path, routes=[routes]) as s:
        ls = s._sumo
        seen = 0
        for _ in range(200):
            s.step()
            assert s.time_s == ls.simulation.getTime()
            assert s.departed_person_ids() == ls.simulation.getDepartedPersonIDList()
            assert s.arrived_person_ids() == ls.simulation.getArrivedPersonIDList()
            for pid in ls.person.getIDList():
                seen += 1
                assert s.person_road(pid) == ls.person.getRoadID(pid)
                assert s.person_lane(pid) == ls.person.getLaneID(pid)
                assert s.person_lane_position(pid) == ls.person.getLanePosition(pid)
                assert s.person_speed_factor(pid) == ls.person.getSpeedFactor(pid)
        assert seen > 0
    for call in (s.step, s.vehicle_id_list, s.departed_person_ids, s.arrived_vehicle_ids):
        with pytest.raises(RuntimeError, match="not running"):
            call()
    with pytest.raises(RuntimeError, match="not running"):
        s.persons_near("gem")


def test_sumo_error_message_surfaces(mini_net_path, tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><person id="p" depart="0"><walk edges="nope"/></person></routes>')
    with pytest.raises(SumoError, match="nope"):
        with SumoSession(mini_net_path, routes=[bad]):
            pass
    # the failed start left no live session behind
    with SumoSession(mini_net_path) as s:
        s.step()


def test_angle_conventions():
    assert angle_to_yaw(0.0) == pytest.approx(np.pi / 2)  # north
    assert angle_to_yaw(90.0) == pytest.approx(0.0)  # east
    assert yaw_to_angle(np.pi) == pytest.approx(270.0)  # west


def test_context_vars_are_libsumos():
    import libsumo

    from sumo_net.session import CONTEXT_VARS

    c = libsumo.constants
    assert CONTEXT_VARS == (c.VAR_POSITION, c.VAR_SPEED, c.VAR_ANGLE)
