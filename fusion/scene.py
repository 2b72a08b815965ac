"""A synthetic scene without SUMO: a shuttle looping past buildings, clutter and walkers.

The shuttle drives a rounded-rectangle loop at constant speed; sidewalks run along both sides
of the road (offset loops); pedestrians arrive as a Poisson process on each sidewalk, start at
a uniform point, walk a random distance in either direction at a N(mean, sd) speed and leave.
Buildings line the outside and the inside of the loop with gaps; clutter (trees, poles,
benches, bicycles) stands beside the sidewalks. Snapshots come at ``step_s`` like SUMO's, with
the persons within ``candidate_radius_m`` of the shuttle (like a context subscription).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import shapely
from shapely.geometry import LineString, Polygon, box

from fusion.errors import FusionConfigError
from fusion.world import Clutter, place_clutter

# Fixed traits of the synthetic scene (our choices):
#: Walking speeds are clipped to at least this (m/s); the longest trip at it sets how long
#: before t = 0 arrivals start, so the scene is in steady state from the start.
MIN_WALK_SPEED_MPS = 0.5
#: Group members walk side by side, offset along the sidewalk from the first member by a
#: normal of this standard deviation (m) (our choice). Their lateral spacing is
#: ``SceneConfig.group_spacing_m``.
PAIR_ALONG_SD_M = 0.2
#: Slowest cyclist speed a scene accepts (m/s); it sets how long before t = 0 cyclist
#: arrivals start.
MIN_RIDE_SPEED_MPS = 1.0
#: Agent kinds in ``Scene.person_kind``.
KIND_PEDESTRIAN = 0
KIND_CYCLIST = 1
#: Clutter stands at this lateral distance range from a sidewalk centre line (m), and never
#: within ROAD_CLEARANCE_M of the road centre line.
CLUTTER_OFFSET_M = (1.3, 3.0)
ROAD_CLEARANCE_M = 1.6
#: Buildings stand only along straight stretches: the road direction at both ends of the
#: building differs by less than arccos(STRAIGHT_COS) and the chord is at least
#: STRAIGHT_CHORD_FRACTION of the length. They keep BUILDING_SPACING_M from each other and
#: come at most SETBACK_TOLERANCE_M closer to the road than the setback.
STRAIGHT_COS = 0.999
STRAIGHT_CHORD_FRACTION = 0.95
BUILDING_SPACING_M = 1.0
SETBACK_TOLERANCE_M = 0.5
#: The shuttle's heading is the direction to its position this far ahead on the loop (m).
HEADING_LOOKAHEAD_M = 0.5


@dataclass(frozen=True)
class SceneConfig:
    """Synthetic scene parameters."""

    duration_s: float = 1320.0
    """Length of the run (s); 22 min as the paper's data set."""
    step_s: float = 0.1
    """Snapshot interval (s), like SUMO's step."""
    loop_length_m: float = 220.0
    """Loop extent along x (m)."""
    loop_width_m: float = 90.0
    """Loop extent along y (m)."""
    corner_radius_m: float = 8.0
    """Corner radius of the loop (m)."""
    shuttle_speed_mps: float = 3.5
    """Shuttle speed (m/s)."""
    sidewalk_offset_m: float = 4.5
    """Sidewalk centre line distance from the road centre (m), both sides."""
    sidewalk_halfwidth_m: float = 0.8
    """Walkers keep within this lateral distance of the sidewalk centre (m)."""
    arrivals_per_min: float = 3.0
    """Poisson arrival rate on each of the two sidewalks (1/min)."""
    walk_speed_mean_mps: float = 1.5
    """Mean walking speed (m/s)."""
    walk_speed_sd_mps: float = 0.4
    """Walking speed standard deviation (m/s); speeds are clipped to >= MIN_WALK_SPEED_MPS."""
    group_prob: float = 0.0
    """Probability that an arrival is a pair walking side by side (``group_spacing_m``
    apart)."""
    triple_prob: float = 0.0
    """Probability that an arrival is a group of three walking abreast."""
    group_spacing_m: tuple[float, float] = (0.7, 0.7)
    """Range of the lateral centre-to-centre spacing of group members (m), uniform per group.
    Our choice from crowd observations: people walking together keep 0.5-1.0 m apart side by
    side (Moussaid et al. 2010, PLoS ONE 5(4) e10047, walking groups)."""
    cyclists_per_min: float = 0.0
    """Poisson arrival rate of cyclists on each sidewalk (1/min): moving non-pedestrians the
    LIDAR sees like a person and the camera's person detector should reject."""
    cyclist_speed_mps: tuple[float, float] = (4.0, 6.0)
    """Range of cyclist speeds (m/s), uniform (typical urban cycling, 15-22 km/h; our
    choice)."""
    cyclist_trip_m: tuple[float, float] = (100.0, 400.0)
    """Range of riding distance of one cyclist (m)."""
    trip_m: tuple[float, float] = (60.0, 250.0)
    """Range of walking distance of one pedestrian (m)."""
    building_setback_m: float = 10.0
    """Distance of building fronts from the road centre (m)."""
    building_depth_m: float = 14.0
    """Building depth (m)."""
    building_length_m: tuple[float, float] = (12.0, 40.0)
    """Range of building lengths along the road (m)."""
    building_gap_m: tuple[float, float] = (4.0, 15.0)
    """Range of gaps between buildings (m)."""
    clutter_per_100m: float = 5.0
    """Clutter objects per 100 m of sidewalk."""
    candidate_radius_m: float = 55.0
    """Persons within this distance of the shuttle are in the snapshots (m)."""

    def __post_init__(self) -> None:
        for n in ("duration_s", "step_s", "loop_length_m", "loop_width_m", "shuttle_speed_mps",
                  "sidewalk_offset_m", "walk_speed_mean_mps", "candidate_radius_m"):
            if not getattr(self, n) > 0:
                raise FusionConfigError(f"scene config: {n} must be > 0, got {getattr(self, n)}",
                                        field=n)
        if not 0 <= self.group_prob <= 1:
            raise FusionConfigError(f"scene config: group_prob must be in [0, 1], got "
                                    f"{self.group_prob}", field="group_prob")
        if not (0 <= self.triple_prob <= 1 and self.group_prob + self.triple_prob <= 1):
            raise FusionConfigError("scene config: triple_prob must be in [0, 1 - group_prob], "
                                    f"got {self.triple_prob}", field="triple_prob")
        lo, hi = self.group_spacing_m
        if not 0 < lo <= hi:
            raise FusionConfigError("scene config: group_spacing_m must be (lo, hi) with "
                                    f"0 < lo <= hi, got {self.group_spacing_m}",
                                    field="group_spacing_m")
        if self.cyclists_per_min < 0:
            raise FusionConfigError("scene config: cyclists_per_min must be >= 0, got "
                                    f"{self.cyclists_per_min}", field="cyclists_per_min")
        lo, hi = self.cyclist_speed_mps
        if not MIN_RIDE_SPEED_MPS <= lo <= hi:
            raise FusionConfigError("scene config: cyclist_speed_mps must be (lo, hi) with "
                                    f"{MIN_RIDE_SPEED_MPS} <= lo <= hi, got "
                                    f"{self.cyclist_speed_mps}", field="cyclist_speed_mps")
        if 2 * self.corner_radius_m >= min(self.loop_length_m, self.loop_width_m):
            raise FusionConfigError("scene config: corner_radius_m must be < half the loop size",
                                    field="corner_radius_m")
        if self.sidewalk_offset_m >= self.corner_radius_m + min(self.loop_length_m,
                                                                self.loop_width_m) / 2:
            raise FusionConfigError("scene config: sidewalk_offset_m must be < corner_radius_m + "
                                    "half the smaller loop extent", field="sidewalk_offset_m")


@dataclass(frozen=True)
class Scene:
    """A generated scene.

    Attributes
    ----------
    times_s : (s,) float array
        Snapshot times (s).
    poses : (s, 3) float array
        Shuttle front-bumper pose per snapshot (m, m, rad).
    person_ids, person_xy, person_vxy : lists of length s
        Candidate persons per snapshot: (n,) str, (n, 2) m, (n, 2) m/s.
    buildings : tuple of shapely.Polygon
    clutter : Clutter
    route : shapely.LineString
        The shuttle's loop.
    n_pedestrians : int
        Pedestrians generated (all of them, seen or not).
    person_kind : list of length s
        Per snapshot, (n,) int8 array: :data:`KIND_PEDESTRIAN` or :data:`KIND_CYCLIST` of each
        candidate (cyclists are in the candidate lists too, with ids ``cyc<k>``).
    n_cyclists : int
        Cyclists generated.
    """

    times_s: np.ndarray
    poses: np.ndarray
    person_ids: list
    person_xy: list
    person_vxy: list
    buildings: tuple
    clutter: Clutter
    route: LineString
    n_pedestrians: int
    person_kind: list | None = None
    n_cyclists: int = 0

    def kinds(self) -> list:
        """``person_kind``, or all pedestrians when the scene has no kinds."""
        if self.person_kind is not None:
            return self.person_kind
        return [np.zeros(len(i), np.int8) for i in self.person_ids]

    def truth(self) -> pd.DataFrame:
        """Ground-truth trajectories of the candidate pedestrians (cyclists left out):
        ``time_s, person_id, x_m, y_m``."""
        n = [len(i) for i in self.person_ids]
        ped = (np.concatenate(self.kinds()) == KIND_PEDESTRIAN) if n else np.zeros(0, bool)
        return pd.DataFrame({
            "time_s": np.repeat(self.times_s, n),
            "person_id": np.concatenate(self.person_ids) if n else [],
            "x_m": np.concatenate([a[:, 0] for a in self.person_xy]),
            "y_m": np.concatenate([a[:, 1] for a in self.person_xy]),
        })[ped].reset_index(drop=True)


class _Polyline:
    def __init__(self, coords: np.ndarray) -> None:
        self.xy = np.asarray(coords, float)
        seg = np.hypot(*np.diff(self.xy, axis=0).T)
        self.cum = np.r_[0.0, np.cumsum(seg)]
        self.length = float(self.cum[-1])

    def at(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Point and unit tangent at arclength s (wrapped around the closed loop)."""
        s = np.mod(s, self.length)
        i = np.clip(np.searchsorted(self.cum, s, "right") - 1, 0, len(self.cum) - 2)
        w = (s - self.cum[i]) / np.maximum(self.cum[i + 1] - self.cum[i], 1e-12)
        p = self.xy[i] * (1 - w)[:, None] + self.xy[i + 1] * w[:, None]
        t = self.xy[i + 1] - self.xy[i]
        t = t / np.maximum(np.hypot(*t.T), 1e-12)[:, None]
        return p, t


def _ccw_ring(poly: Polygon) -> np.ndarray:
    c = np.asarray(poly.exterior.coords, float)
    area2 = np.sum(c[:-1, 0] * c[1:, 1] - c[1:, 0] * c[:-1, 1])
    return c if area2 > 0 else c[::-1]


def _buildings_along(line: _Polyline, side: float, cfg: SceneConfig, rng, keep_out) -> list:
    """Rectangles beside the straight parts of a loop, on the left (side=+1) or right (-1)."""
    out = []
    s = float(rng.uniform(0, cfg.building_gap_m[1]))
    while s < line.length:
        length = float(rng.uniform(*cfg.building_length_m))
        a, t = line.at(np.array([s, s + length]))
        if (abs(float(np.dot(t[0], t[1]))) > STRAIGHT_COS
                and np.hypot(*(a[1] - a[0])) > STRAIGHT_CHORD_FRACTION * length):
            n = np.array([-t[0][1], t[0][0]]) * side
            p0 = a[0] + n * cfg.building_setback_m
            p1 = a[1] + n * cfg.building_setback_m
            q1 = p1 + n * cfg.building_depth_m
            q0 = p0 + n * cfg.building_depth_m
            poly = Polygon([p0, p1, q1, q0]).buffer(0)
            if keep_out is None or not poly.intersects(keep_out):
                out.append(poly)
        s += length + float(rng.uniform(*cfg.building_gap_m))
    return out


def make_scene(config: SceneConfig, rng: np.random.Generator) -> Scene:
    """Generate a scene.

    Parameters
    ----------
    config : SceneConfig
    rng : numpy.random.Generator
        Children are spawned for buildings, clutter and pedestrians.

    Returns
    -------
    Scene
    """
    c = config
    r_b, r_c, r_p = rng.spawn(3)
    r = c.corner_radius_m
    inner = box(-c.loop_length_m / 2 + r, -c.loop_width_m / 2 + r,
                c.loop_length_m / 2 - r, c.loop_width_m / 2 - r)
    road_poly = inner.buffer(r, quad_segs=8)
    route = _Polyline(_ccw_ring(road_poly))
    walk_out = _Polyline(_ccw_ring(inner.buffer(r + c.sidewalk_offset_m, quad_segs=8)))
    walk_in = _Polyline(_ccw_ring(inner.buffer(r - c.sidewalk_offset_m, quad_segs=8)))
    # Buildings: outside (right of a CCW loop) and inside (left); none may come closer to the
    # road than the setback or overlap another.
    road_line = LineString(route.xy)
    buildings: list[Polygon] = []
    for b in (_buildings_along(route, -1.0, c, r_b, None)
              + _buildings_along(route, +1.0, c, r_b, None)):
        if road_line.distance(b) < c.building_setback_m - SETBACK_TOLERANCE_M:
            continue
        if any(b.distance(o) < BUILDING_SPACING_M for o in buildings):
            continue
        buildings.append(b)
    clutter = place_clutter([LineString(walk_out.xy), LineString(walk_in.xy)], buildings, r_c,
                            density_per_100m=c.clutter_per_100m, offset_m=CLUTTER_OFFSET_M)
    # Keep clutter off the road.
    if len(clutter.circles) or len(clutter.segments):
        road_band = road_line.buffer(ROAD_CLEARANCE_M)
        kc = ~shapely.intersects_xy(road_band, clutter.circles[:, 0], clutter.circles[:, 1])
        mid = 0.5 * (clutter.segments[:, :2] + clutter.segments[:, 2:])
        ks = ~shapely.intersects_xy(road_band, mid[:, 0], mid[:, 1])
        clutter = Clutter(clutter.circles[kc], clutter.circle_kind[kc], clutter.segments[ks],
                          clutter.segment_kind[ks], clutter.lookalike[kc])
    # Pedestrians: Poisson arrivals on each sidewalk, from before t = 0 for a steady state.
    t_lead = c.trip_m[1] / MIN_WALK_SPEED_MPS
    starts, walks = [], []
    for w in (walk_out, walk_in):
        n = r_p.poisson(c.arrivals_per_min * (c.duration_s + t_lead) / 60.0)
        starts.append(np.sort(r_p.uniform(-t_lead, c.duration_s, n)))
        walks.append(np.full(n, 0 if w is walk_out else 1))
    t0 = np.concatenate(starts)
    which = np.concatenate(walks)
    n = len(t0)
    s0 = r_p.uniform(0, walk_out.length, n) * np.where(which == 0, 1.0,
                                                        walk_in.length / walk_out.length)
    direction = r_p.choice([-1.0, 1.0], n)
    speed = np.maximum(r_p.normal(c.walk_speed_mean_mps, c.walk_speed_sd_mps, n),
                       MIN_WALK_SPEED_MPS)
    trip = r_p.uniform(*c.trip_m, n)
    lateral = np.clip(r_p.normal(0.0, c.sidewalk_halfwidth_m / 2, n), -c.sidewalk_halfwidth_m,
                      c.sidewalk_halfwidth_m)
    if c.group_prob > 0 or c.triple_prob > 0:
        u = r_p.random(n)
        triple = (u >= c.group_prob) & (u < c.group_prob + c.triple_prob)
        g = np.nonzero((u < c.group_prob) | triple)[0]
        g3 = np.nonzero(triple[g])[0]
        lo, hi = c.group_spacing_m
        gap = np.full(len(g), lo) if lo == hi else r_p.uniform(lo, hi, len(g))
        # The second member walks on the side of the first that is nearer the centre line; a
        # triple's first member walks in the middle, moved toward the centre line so that the
        # outer two stay within about the sidewalk half-width.
        side = np.where(lateral[g] > 0, -1.0, 1.0)
        room = np.maximum(c.sidewalk_halfwidth_m - gap[g3], 0.0)
        lateral[g[g3]] = np.clip(lateral[g[g3]], -room, room)
        lat2 = lateral[g] + gap * side
        s2 = s0[g] + r_p.normal(0.0, PAIR_ALONG_SD_M, len(g))
        members = [(g, lat2, s2)]
        if len(g3):
            members.append((g[g3], lateral[g[g3]] - gap[g3] * side[g3],
                            s0[g[g3]] + r_p.normal(0.0, PAIR_ALONG_SD_M, len(g3))))
        for m, lat, sm in members:
            t0 = np.r_[t0, t0[m]]
            which = np.r_[which, which[m]]
            s0 = np.r_[s0, sm]
            direction = np.r_[direction, direction[m]]
            speed = np.r_[speed, speed[m]]
            trip = np.r_[trip, trip[m]]
            lateral = np.r_[lateral, lat]
        n = len(t0)
    kind = np.full(n, KIND_PEDESTRIAN, np.int8)
    ids = np.array([f"ped{k}" for k in range(n)])
    n_cyc = 0
    if c.cyclists_per_min > 0:
        (r_y,) = rng.spawn(1)
        lead = c.cyclist_trip_m[1] / c.cyclist_speed_mps[0]
        ct0, cwh = [], []
        for wi in (0, 1):
            k = r_y.poisson(c.cyclists_per_min * (c.duration_s + lead) / 60.0)
            ct0.append(np.sort(r_y.uniform(-lead, c.duration_s, k)))
            cwh.append(np.full(k, wi))
        ct0 = np.concatenate(ct0)
        n_cyc = len(ct0)
        cwh = np.concatenate(cwh)
        cs0 = r_y.uniform(0, walk_out.length, n_cyc) * np.where(cwh == 0, 1.0,
                                                                walk_in.length / walk_out.length)
        t0 = np.r_[t0, ct0]
        which = np.r_[which, cwh]
        s0 = np.r_[s0, cs0]
        direction = np.r_[direction, r_y.choice([-1.0, 1.0], n_cyc)]
        speed = np.r_[speed, r_y.uniform(*c.cyclist_speed_mps, n_cyc)]
        trip = np.r_[trip, r_y.uniform(*c.cyclist_trip_m, n_cyc)]
        lateral = np.r_[lateral, np.clip(r_y.normal(0.0, c.sidewalk_halfwidth_m / 2, n_cyc),
                                         -c.sidewalk_halfwidth_m, c.sidewalk_halfwidth_m)]
        kind = np.r_[kind, np.full(n_cyc, KIND_CYCLIST, np.int8)]
        ids = np.r_[ids, np.array([f"cyc{k}" for k in range(n_cyc)])]
    t1 = t0 + trip / speed
    # Shuttle.
    times = np.arange(round(c.duration_s / c.step_s) + 1) * c.step_s
    p, _ = route.at(c.shuttle_speed_mps * times)
    p2, _ = route.at(c.shuttle_speed_mps * times + HEADING_LOOKAHEAD_M)
    yaw = np.arctan2(p2[:, 1] - p[:, 1], p2[:, 0] - p[:, 0])
    poses = np.c_[p, yaw]
    pid, pxy, pvxy, pkind = [], [], [], []
    order = np.argsort(t0)
    t0s, t1s = t0[order], t1[order]
    for k, t in enumerate(times):
        hi = np.searchsorted(t0s, t, "right")
        cand = order[:hi][t1s[:hi] >= t]
        s = (t - t0[cand]) * speed[cand] * direction[cand] + s0[cand]
        xy = np.zeros((len(cand), 2))
        tg = np.zeros((len(cand), 2))
        for wi, w in enumerate((walk_out, walk_in)):
            m = which[cand] == wi
            if m.any():
                xy[m], tg[m] = w.at(s[m])
        nrm = np.c_[-tg[:, 1], tg[:, 0]]
        xy = xy + lateral[cand, None] * nrm
        v = tg * (speed[cand] * direction[cand])[:, None]
        near = np.hypot(*(xy - poses[k, :2]).T) <= c.candidate_radius_m
        pid.append(ids[cand[near]])
        pxy.append(xy[near])
        pvxy.append(v[near])
        pkind.append(kind[cand[near]])
    return Scene(times, poses, pid, pxy, pvxy, tuple(buildings), clutter, LineString(route.xy), n,
                 pkind, n_cyc)
