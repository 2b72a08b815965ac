"""Compiled kernels against the numpy reference: the same bits on random inputs.

Every comparison is exact (``np.array_equal`` on floats): the kernels promise the reference's
rounding, not an approximation of it. Inputs are small so that the tests stay fast once the
kernels are compiled (numba caches them on disk; a cold cache compiles them in the first run).
"""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
import shapely
from shapely.geometry import Polygon, box

from fusion.association import alignment_distance, pair_boxes_with_clusters
from fusion.camera import BOX_FALSE, BOX_LOOKALIKE, Calibration, CameraRig
from fusion.config import (
    CameraConfig,
    DynamicMeansConfig,
    FusionPerceptionConfig,
    LidarConfig,
    LocalizationConfig,
    StaticMapConfig,
)
from fusion.dynamic_means import CompiledDynamicMeans, DynamicMeans, scan_blobs
from fusion.frames import mount_pose
from fusion.kernels.association import pair_distance, pair_vectors
from fusion.kernels.common import c_pow, pairwise_sum
from fusion.kernels.raycast import cast_scans as cast_scans_compiled
from fusion.kernels.world import mount_pose as mount_pose_compiled
from fusion.lidar import Lidar, free_points
from fusion.localization import LocalizationError
from fusion.perception import FusionPerception, _SnapshotBatch
from fusion.raycast import cast_scans
from fusion.static_map import contains_centres, rasterize
from fusion.tracker import HitEvents, HitTracker
from fusion.world import Clutter, StaticWorld, building_segments


def _same(a, b):
    """Exactly equal arrays (dtype, shape and every bit but NaN payloads)."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.dtype == b.dtype and a.shape == b.shape
    np.testing.assert_array_equal(a, b, strict=True)


# ----------------------------------------------------------------------------- primitives
@pytest.mark.parametrize("n", [0, 1, 7, 8, 9, 127, 128, 129, 300, 1001, 5000])
def test_pairwise_sum_is_numpys_sum(n):
    rng = np.random.default_rng(n)
    for lo in (0, 3):
        a = rng.normal(size=n + lo) * 10.0 ** rng.uniform(-4, 4, n + lo)
        assert pairwise_sum(a, lo, n) == np.sum(a[lo:lo + n])


def test_c_pow_is_pythons_power_where_x_times_x_is_not():
    x = np.random.default_rng(1).normal(size=200_000) * 10.0 ** 3
    py = np.array([v ** 2 for v in x.tolist()])
    differ = x * x != py
    assert differ.sum() > 0  # the reason for c_pow: x * x is not what Python computes
    assert all(c_pow(v, 2.0) == w for v, w in zip(x[differ], py[differ], strict=True))


# ----------------------------------------------------------------------------- Dynamic Means
def _walkers(seed, n_frames=120, blobs=False):
    """Points of walkers that appear, stop being seen and reappear, plus static blobs."""
    rng = np.random.default_rng(seed)
    start = rng.uniform(-15, 15, (12, 2))
    vel = rng.normal(0, 1.2, (12, 2))
    life = np.sort(rng.integers(0, n_frames, (12, 2)), axis=1)
    pts, fr = [], []
    for f in range(n_frames):
        for k in range(12):
            if life[k, 0] <= f <= life[k, 1] and rng.random() < 0.85:
                m = int(rng.integers(1, 9))
                pts.append(start[k] + vel[k] * f / 50 + rng.normal(0, 0.12, (m, 2)))
                fr += [f] * m
        if f % 17 == 0:
            fr += [f] * 3
            pts.append(rng.uniform(-20, 20, (3, 2)))
    pts, fr = np.vstack(pts), np.array(fr)
    order = np.argsort(fr, kind="stable")
    pts, fr = pts[order], fr[order]
    t = np.arange(n_frames) / 50.0
    if blobs:
        beam = np.arange(len(fr))
        bf, sums, cnts, sse, _ = scan_blobs(pts, fr, beam, 0.15, 0.4)
        return t, np.searchsorted(bf, np.arange(n_frames + 1)), sums, cnts, sse
    return (t, np.searchsorted(fr, np.arange(n_frames + 1)), pts, np.ones(len(pts)),
            np.zeros(len(pts)))


@pytest.mark.parametrize("blobs", [False, True])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_compiled_dynamic_means_equals_reference(seed, blobs):
    cfg = DynamicMeansConfig()
    t, bounds, sums, cnts, sse = _walkers(seed, blobs=blobs)
    ref, comp = DynamicMeans(cfg), CompiledDynamicMeans(cfg)
    half = len(t) // 2
    # Two calls (state carried between them), the second after a reference step on both.
    for lo, hi in ((0, half), (half, len(t))):
        b = bounds[lo:hi + 1]
        a0 = b[0]
        args = (t[lo:hi], b - a0, sums[a0:b[-1]], cnts[a0:b[-1]], sse[a0:b[-1]])
        for x, y in zip(ref.cluster_frames(*args), comp.cluster_frames(*args), strict=True):
            _same(x, y)
        for k in ("ids", "phi", "weight", "age"):
            _same(getattr(ref.state, k), getattr(comp.state, k))
        _same(ref._filt, comp._filt)
        assert ref.n_ids == comp.n_ids > 0
    assert ref.n_ids > 12  # births after deaths happened


# ----------------------------------------------------------------------------- LIDAR
def _random_world(seed):
    rng = np.random.default_rng(seed)
    blds = [box(*c, *(c + rng.uniform(3, 12, 2))) for c in rng.uniform(-30, 25, (6, 2))]
    seg = building_segments(blds)
    # A duplicated edge: equal ranges from two segments, the later one's label wins.
    seg = np.vstack([seg, seg[:1]])
    clutter = Clutter(circles=np.c_[rng.uniform(-25, 25, (8, 2)), rng.uniform(0.05, 0.3, 8)],
                      circle_kind=np.array(["tree"] * 8), lookalike=np.ones(8, bool),
                      segments=np.c_[rng.uniform(-20, 20, (3, 2)), rng.uniform(-20, 20, (3, 2))],
                      segment_kind=np.array(["bench"] * 3))
    world = StaticWorld.build(blds, clutter)
    world = StaticWorld(np.vstack([world.segments, seg[-1:]]), np.r_[world.one_sided, True],
                        world.circles, world.n_building_segments, world.lookalike)
    return blds, clutter, world


def _cast_both(rng, world, sxy, syaw, n_persons):
    """Scans of frames ``sxy``, ``syaw`` with ``n_persons`` walkers drawn from ``rng`` (each in
    one frame), by the reference and the compiled cast: asserted equal, the reference's
    returned."""
    person = np.c_[rng.uniform(-20, 20, (n_persons, 2)), np.full(n_persons, 0.22)]
    circles = np.vstack([world.circles, person])
    cf = np.r_[np.full(len(world.circles), -1), rng.integers(0, len(syaw), n_persons)]
    lc = LidarConfig()
    args = (sxy, syaw, -np.radians(lc.fov_deg) / 2, np.radians(lc.resolution_deg), lc.n_beams,
            30.0, world.segments, circles, cf, world.one_sided)
    r_ref, l_ref = cast_scans(*args)
    r_new, l_new = cast_scans_compiled(*args)
    _same(r_ref, r_new)
    _same(l_ref, l_new)
    return r_ref, l_ref


def test_compiled_cast_equals_reference_including_ties_and_wraps():
    rng = np.random.default_rng(4)
    _, _, world = _random_world(4)
    nf = 12
    sxy = rng.uniform(-20, 20, (nf, 2))
    sxy[0] = world.circles[0, :2]  # inside a circle: the full turn
    syaw = rng.uniform(-4, 4, nf)
    syaw[1] = np.pi  # intervals through +-pi
    # Frame 2 faces the duplicated building edge from its outside (right) side.
    a, bb = world.segments[0, :2], world.segments[0, 2:]
    right = np.array([bb[1] - a[1], a[0] - bb[0]]) / np.hypot(*(bb - a))
    sxy[2] = 0.5 * (a + bb) + 4.0 * right
    syaw[2] = np.arctan2(-right[1], -right[0])
    r_ref, l_ref = _cast_both(rng, world, sxy, syaw, 30)
    assert np.isfinite(r_ref).sum() > 500
    assert (l_ref == len(world.segments) - 1).any()  # the duplicated edge won some ties


def test_compiled_cast_shares_beam_directions_only_between_equal_headings():
    """Frames with the same yaw bits (adjacent or not) share their beam directions; a yaw one
    ulp away, or -0.0 beside 0.0, gets its own; the scans are the reference's either way."""
    rng = np.random.default_rng(14)
    _, _, world = _random_world(14)
    a, b = 0.7, -2.9
    syaw = np.array([a, a, b, a, np.nextafter(a, 4.0), b, b, 0.0, -0.0, a, 0.0, np.pi, np.pi])
    nf = len(syaw)
    sxy = rng.uniform(-15, 15, (nf, 2))
    r_ref, _ = _cast_both(rng, world, sxy, syaw, 40)
    assert np.isfinite(r_ref).sum() > 1000
    from fusion.kernels.raycast import _heading_groups

    grp, ng = _heading_groups(syaw.view(np.int64))
    assert grp.tolist() == [0, 0, 1, 0, 2, 1, 1, 3, 4, 0, 3, 5, 5] and ng == 6


@pytest.mark.parametrize("body", ["circle", "legs"])
def test_compiled_lidar_measure_and_points_equal_reference(body):
    blds, _, world = _random_world(5)
    rng = np.random.default_rng(5)
    nf = 8
    sxy, syaw = rng.uniform(-15, 15, (nf, 2)), rng.uniform(-3, 3, nf)
    pf = rng.integers(0, nf, 25)
    pxy, pv = rng.uniform(-20, 20, (25, 2)), rng.normal(0, 1.3, (25, 2))
    t = np.arange(nf) / 50.0
    cfg = replace(LidarConfig(), body=body)
    # Same noise stream, same returns and truth labels.
    lid_ref = Lidar(cfg, np.random.default_rng(9))
    phase = np.random.default_rng(5).uniform(0, 6, 25)
    r0, c0 = lid_ref.measure(sxy, syaw, world, pf, pxy, pv, t, None, True, phase, 30.0)
    lid_new = Lidar(cfg, np.random.default_rng(9), compiled=True)
    r1, c1 = lid_new.measure(sxy, syaw, world, pf, pxy, pv, t, None, True, phase, 30.0)
    _same(r0, r1)
    _same(c0, c1)
    assert (c0 >= 0).any() and np.isfinite(r0).any()
    grid = rasterize(blds, StaticMapConfig())
    ang = lid_ref.beam_angles_rad
    for x, y in zip(free_points(r0, ang, sxy, syaw, grid),
                    free_points(r0, ang, sxy, syaw, grid, compiled=True), strict=True):
        _same(x, y)


def test_noisy_returns_draw_numpys_stream_and_leave_it_where_numpy_does():
    """The LIDAR noise drawn inside the kernel (numba's Generator methods on the generator's
    own bit stream) equals numpy's draws, including the ziggurat's rare tail and wedge
    branches (about 1 draw in 100, so thousands here), and the generator continues as it
    would after numpy's draws."""
    from fusion.kernels.lidar import add_noise, label_returns, noisy_returns

    rng = np.random.default_rng(21)
    nf, nb = 400, 541
    range_m = np.where(rng.random((nf, nb)) < 0.4, rng.uniform(0.5, 60, (nf, nb)), np.inf)
    lab = np.where(np.isfinite(range_m), rng.integers(0, 40, (nf, nb)), -1)
    prow = rng.integers(0, 7, 20)
    args = (12, 25, 5, prow)
    ref_rng, new_rng = np.random.default_rng(8), np.random.default_rng(8)
    code = label_returns(lab, *args, -1, -2, -3)
    z = ref_rng.standard_normal((nf, nb))
    u = ref_rng.random((nf, nb))
    ref = add_noise(range_m, code, z, 0.02, u, 0.01, 30.0, -1)
    new, new_code = noisy_returns(new_rng, range_m, lab, *args, 0.02, 0.01, 30.0, -1, -2, -3)
    _same(ref, new)
    _same(code, new_code)
    assert (np.abs(z) > 3.4426).any()  # the tail beyond the ziggurat's last layer was drawn
    _same(ref_rng.standard_normal(1000), new_rng.standard_normal(1000))
    assert ref_rng.bit_generator.state == new_rng.bit_generator.state


# ----------------------------------------------------------------------------- cameras
def test_compiled_camera_detect_equals_reference():
    _, _, world = _random_world(6)
    rng = np.random.default_rng(6)
    nf = 10
    pose = np.c_[rng.uniform(-10, 10, (nf, 2)), rng.uniform(-3, 3, nf)]
    believed = pose + rng.normal(0, [0.05, 0.05, 0.005], (nf, 3))
    pf = rng.integers(0, nf, 60)
    pxy = pose[pf, :2] + rng.uniform(-12, 12, (60, 2))
    cfg = replace(CameraConfig(), false_boxes_per_frame=0.8, lookalike_prob=0.3)
    cal = Calibration.draw(cfg, np.random.default_rng(2))
    bld = world.segments[: world.n_building_segments]
    look = world.circles[world.lookalike, :2]
    # Per-row detection factors (miss streaks, non-pedestrians) and per-frame lookalike
    # probabilities (firing streaks) as the pipeline passes them.
    scale = rng.choice([0.0, 0.2, 1.0], 60)
    look_p = rng.choice([0.0, 1.0], (nf, len(look)))
    for noise, extra in ((True, ()), (False, ()), (True, (scale, look_p))):
        ref = CameraRig(cfg, cal, np.random.default_rng(3))
        new = CameraRig(cfg, cal, np.random.default_rng(3), compiled=True)
        a = ref.detect(pose, believed, pf, pxy, bld, look, None, noise, 0.22, *extra)
        b = new.detect(pose, believed, pf, pxy, bld, look, None, noise, 0.22, *extra)
        for k in ("frame", "camera", "u_px", "origin_xy", "bearing_rad", "truth"):
            _same(getattr(a, k), getattr(b, k))
        assert (a.truth >= 0).sum() > (0 if extra else 5)
        assert not noise or ((a.truth == BOX_FALSE).any() and (a.truth == BOX_LOOKALIKE).any())
        # The generators were consumed alike.
        assert ref.rng.random() == new.rng.random()


# ----------------------------------------------------------------------------- fusion glue
def test_compiled_pairing_and_alignment_equal_reference():
    rng = np.random.default_rng(7)
    box_k = np.sort(rng.integers(0, 20, 80))
    rng.shuffle(box_k[:10])
    ck = np.sort(rng.integers(0, 20, 150))
    origin = rng.uniform(-5, 5, (80, 2))
    bearing = rng.uniform(-4, 4, (80, 3))
    cxy = rng.uniform(-40, 40, (150, 2))
    bi, ci = pair_boxes_with_clusters(box_k, ck)
    d, r = alignment_distance(origin[bi], bearing[bi], cxy[ci], 0.25)
    keep = r <= 30.0
    step = rng.integers(0, 5, 80)
    b2, c2, vx, vy, r2, ratio = pair_vectors(box_k, ck, origin, cxy, 0.25)
    _same(bi, b2)
    _same(ci, c2)
    _same(r, r2)
    ob, oc, d2, st = pair_distance(b2, c2, bearing, np.arctan2(vy, vx), np.arcsin(ratio), r2,
                                   30.0, step)
    _same(bi[keep], ob)
    _same(ci[keep], oc)
    _same(d[keep], d2)
    _same(step[bi[keep]], st)


def test_compiled_tracker_equals_reference():
    rng = np.random.default_rng(8)
    trackers = [HitTracker(["df", "mlf"], "df", 2.5, compiled=c) for c in (False, True)]
    n_ids = 0
    for _ in range(6):
        n_out = int(rng.integers(1, 12))
        n_ids += int(rng.integers(0, 6))
        nr = int(rng.integers(0, 40))
        step = np.sort(rng.integers(0, n_out, nr))
        cid = rng.integers(0, max(n_ids, 1), nr) if n_ids else np.zeros(nr, np.int64)
        xy, vxy, n = rng.normal(size=(nr, 2)), rng.normal(size=(nr, 2)), rng.uniform(1, 9, nr)
        ev = {}
        if n_ids:
            ne = int(rng.integers(0, 30))
            ev["df"] = HitEvents(rng.integers(0, n_ids, ne), rng.integers(0, n_out, ne),
                                 rng.uniform(0, 1, ne))
        times = np.arange(n_out) * 0.1
        outs = [t.update(times, step, cid, xy, vxy, n, n_ids, ev) for t in trackers]
        for a, b in zip(*outs, strict=True):
            assert a.t_s == b.t_s
            _same(a.track_id, b.track_id)
            _same(a.xy, b.xy)
    pd.testing.assert_frame_equal(trackers[0].history(), trackers[1].history())
    _same(trackers[0].final_hits("df"), trackers[1].final_hits("df"))
    assert trackers[0].final_hits("df").sum() > 0


def test_compiled_localization_equals_reference():
    cfg = LocalizationConfig()
    a = LocalizationError(cfg, np.random.default_rng(3))
    b = LocalizationError(cfg, np.random.default_rng(3), compiled=True)
    t0 = 0.0
    for n in (1, 50, 5, 50, 3):
        g = t0 + np.arange(1, n + 1) / 50.0
        q = np.sort(np.random.default_rng(n).uniform(t0 + 1e-3, g[-1], 7))
        q[-1] = g[-1]
        for x, y in zip(a.sample(g, q), b.sample(g, q), strict=True):
            _same(x, y)
        t0 = g[-1]


def test_compiled_snapshot_batch_and_world_cull_equal_reference():
    rng = np.random.default_rng(10)
    snaps = []
    for i in range(11):
        ids = np.array([f"p{k}" for k in sorted(rng.choice(30, 8, replace=False))])
        snaps.append((0.1 * i, np.array([i * 0.3, 1.0, 3.0 + 0.7 * i]), ids,
                      rng.uniform(-9, 9, (8, 2)), rng.normal(size=(8, 2))))
    a, b = _SnapshotBatch.of(snaps), _SnapshotBatch.of(snaps, compiled=True)
    for k in ("t", "pose", "person_id", "xy", "vxy", "present"):
        _same(getattr(a, k), getattr(b, k))
    times = np.sort(rng.uniform(0.0, 1.0, 40))
    for x, y in zip(a.at(times), a.at(times, compiled=True), strict=True):
        _same(x, y)
    _, _, world = _random_world(11)
    xy = rng.uniform(-10, 10, (20, 2))
    w1, w2 = world.near(xy, 12.0), world.near(xy, 12.0, compiled=True)
    for k in ("segments", "one_sided", "circles", "lookalike"):
        _same(getattr(w1, k), getattr(w2, k))
    assert w1.n_building_segments == w2.n_building_segments
    assert 0 < len(w1.segments) < len(world.segments)
    pose = np.c_[rng.uniform(-9, 9, (30, 2)), rng.uniform(-7, 7, 30)]
    _same(mount_pose(pose, -0.2, 0.1), mount_pose_compiled(pose, -0.2, 0.1))


def test_tiled_rasterisation_equals_pointwise_contains():
    rng = np.random.default_rng(12)
    for k in range(30):
        n = int(rng.integers(3, 10))
        ang = np.sort(rng.uniform(0, 2 * np.pi, n))
        poly = Polygon(np.c_[np.cos(ang), np.sin(ang)] * rng.uniform(3, 25, (n, 1))).buffer(
            rng.uniform(0, 1.0), quad_segs=4)
        if k % 3 == 0:
            poly = box(-10.0, -10.0, 10.2, 4.6)  # edges on cell boundaries
        shapely.prepare(poly)
        res = float(rng.choice([0.1, 0.2]))
        cx = np.floor(poly.bounds[0]) + (np.arange(int(60 / res)) + 0.5) * res - 10
        cy = np.floor(poly.bounds[1]) + (np.arange(int(55 / res)) + 0.5) * res - 10
        _same(contains_centres(poly, cx, cy), shapely.contains_xy(poly, *np.meshgrid(cx, cy)))


def _same_perception(a, b) -> None:
    """Two perceptions' history, truth and sensor tables are equal bit for bit."""
    pd.testing.assert_frame_equal(a.history(), b.history(), check_exact=True)
    pd.testing.assert_frame_equal(a.truth_table(), b.truth_table(), check_exact=True)
    pd.testing.assert_frame_equal(a.sensor_table(), b.sensor_table(), check_exact=True)


# ----------------------------------------------------------------------------- the pipeline
def _straight_scene(duration_s=6.0, step_s=0.1):
    """Shuttle along +x past walkers both ways, two buildings and two trees."""
    times = np.arange(int(duration_s / step_s) + 1) * step_s
    poses = np.c_[3.5 * times, np.zeros_like(times), np.zeros_like(times)]
    starts = [(10, 4.0, 1.3), (30, -4.0, -1.5), (45, 4.2, -1.2), (40, -4.0, 1.6), (8, 6.0, 0.0)]
    ids = [np.array([f"p{i}" for i in range(len(starts))]) for _ in times]
    xy = [np.array([[x0 + v * t, y] for x0, y, v in starts]) for t in times]
    vxy = [np.array([[v, 0.0] for _, _, v in starts]) for _ in times]
    buildings = [box(0, 9, 30, 20), box(40, -22, 70, -9)]
    clutter = Clutter(circles=np.array([[20.0, 6.0, 0.2], [50.0, -6.5, 0.25]]),
                      circle_kind=np.array(["tree", "tree"]), lookalike=np.array([True, True]))
    return times, poses, ids, xy, vxy, buildings, clutter


def test_compiled_pipeline_equals_reference_with_noise():
    times, poses, ids, xy, vxy, bld, clu = _straight_scene()
    cfg = FusionPerceptionConfig()
    runs = []
    for compiled in (False, True):
        p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(4),
                                         compiled=compiled)
        # Calls of different lengths: batches of 1 s and of single steps.
        p.process(times[:15], poses[:15], ids[:15], xy[:15], vxy[:15])
        for i in range(15, 25):
            p.step(times[i], poses[i], ids[i], xy[i], vxy[i])
        p.process(times[25:], poses[25:], ids[25:], xy[25:], vxy[25:])
        runs.append(p)
    a, b = runs
    _same_perception(a, b)
    assert len(a.history()) > 50 and a.final_hits("df").max() > 0


@pytest.mark.parametrize("with_kinds", [False, True])
@pytest.mark.parametrize("compiled", [False, True])
def test_process_rows_equals_process(compiled, with_kinds):
    """Stacked rows (ids as a list, the arrays of many steps in one, agent kinds stacked too)
    give the same tracks, truth and sensor tables as per-step arrays, batch for batch and draw
    for draw."""
    times, poses, ids, xy, vxy, bld, clu = _straight_scene()
    # Persons come and go (an empty step, too), so batches gather different id sets.
    keep = [np.arange(len(i)) % 3 != k % 3 if k != 20 else np.zeros(len(i), bool)
            for k, i in enumerate(ids)]
    ids = [i[m] for i, m in zip(ids, keep, strict=True)]
    xy = [a[m] for a, m in zip(xy, keep, strict=True)]
    vxy = [a[m] for a, m in zip(vxy, keep, strict=True)]
    kinds = [np.arange(len(i)) % 2 for i in ids] if with_kinds else [None] * len(ids)
    cfg = FusionPerceptionConfig()
    runs = []
    for stacked in (False, True):
        p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(4),
                                         compiled=compiled)
        for a, b in ((0, 12), (12, 13), (13, 37), (37, len(times))):
            if stacked:
                p.process_rows(times[a:b], poses[a:b], [len(i) for i in ids[a:b]],
                               [str(x) for i in ids[a:b] for x in i],
                               np.concatenate(xy[a:b]), np.concatenate(vxy[a:b]),
                               person_kind=np.concatenate(kinds[a:b]) if with_kinds else None)
            else:
                p.process(times[a:b], poses[a:b], ids[a:b], xy[a:b], vxy[a:b],
                          kinds[a:b] if with_kinds else None)
        runs.append(p)
    a, b = runs
    _same_perception(a, b)
    assert len(a.history()) > 50 and a.final_hits("df").max() > 0
    with pytest.raises(ValueError, match="counts"):
        b.process_rows([99.0], [poses[0]], [2], ["p0"], xy[0][:1], vxy[0][:1])


def test_compiled_pipeline_equals_reference_with_streaks_and_cyclists():
    from fusion.synthetic_roc import CROWD_PERCEPTION

    times, poses, ids, xy, vxy, bld, clu = _straight_scene()
    kinds = [np.arange(len(i)) % 2 for i in ids]
    runs = []
    for compiled in (False, True):
        p = FusionPerception.from_config(CROWD_PERCEPTION, bld, clu, np.random.default_rng(4),
                                         compiled=compiled)
        p.process(times[:15], poses[:15], ids[:15], xy[:15], vxy[:15], kinds[:15])
        for i in range(15, 25):
            p.step(times[i], poses[i], ids[i], xy[i], vxy[i], kinds[i])
        p.process(times[25:], poses[25:], ids[25:], xy[25:], vxy[25:], kinds[25:])
        runs.append(p)
    a, b = runs
    _same_perception(a, b)
    assert a.final_hits("df").max() > 0


def test_static_map_is_rasterised_once_per_buildings_and_config():
    """Perceptions on one map share one grid, equal to a fresh rasterisation; another config
    or other buildings get their own."""
    from fusion.perception import _static_map

    blds = (box(0, 9, 30, 20), box(40, -22, 70, -9))
    cfg = FusionPerceptionConfig()
    a = FusionPerception.from_config(cfg, list(blds), None, np.random.default_rng(1))
    b = FusionPerception.from_config(cfg, list(blds), None, np.random.default_rng(2))
    assert a.static_filter is b.static_filter
    fresh = rasterize(blds, cfg.static_map)
    _same(a.static_filter.occupied, fresh.occupied)
    _same(a.static_filter.origin_xy, fresh.origin_xy)
    other = replace(cfg.static_map, dilation_m=cfg.static_map.dilation_m + 0.5)
    assert _static_map(blds, other) is not a.static_filter
    assert _static_map(blds, other).occupied.sum() > fresh.occupied.sum()
    assert _static_map(blds[:1], cfg.static_map).occupied.sum() < fresh.occupied.sum()
