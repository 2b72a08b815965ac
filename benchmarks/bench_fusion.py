"""Speed of the fusion perception: one LIDAR scan, Dynamic Means per frame, a simulated minute.

Run: ``python benchmarks/bench_fusion.py [--repeats 3] [--minutes 5]``. Prints medians over
repeats. Uses the synthetic ROC scene (:mod:`fusion.synthetic_roc`), so it needs no SUMO. Target:
the whole perception at the paper's sensor rates >= 60x faster than real time.
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace

import numpy as np

from fusion.config import FusionPerceptionConfig
from fusion.dynamic_means import (
    ClusterState,
    DynamicMeans,
    _objective,
    dynamic_means_reference,
    dynamic_means_step,
    end_of_step,
    scan_blobs,
)
from fusion.geometry import mount_pose
from fusion.lidar import Lidar, scan_points
from fusion.perception import FusionPerception
from fusion.raycast import cast_scans
from fusion.scene import make_scene
from fusion.static_map import rasterize
from fusion.synthetic_roc import ROC_PERCEPTION, ROC_SCENE
from fusion.world import StaticWorld


def _median_time(fn, repeats: int) -> float:
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def bench_scan(scene, cfg: FusionPerceptionConfig, repeats: int) -> None:
    lc = cfg.lidar
    world_all = StaticWorld.build(scene.buildings, scene.clutter)
    idx = np.arange(1000, 1050)
    pose = mount_pose(scene.poses[idx], lc.mount_x_m, lc.mount_y_m)
    world = world_all.near(pose[:, :2], lc.max_range_m)
    pf = np.concatenate([np.full(len(scene.person_ids[i]), k) for k, i in enumerate(idx)])
    pxy = np.vstack([scene.person_xy[i] for i in idx])
    circles = np.vstack([world.circles, np.c_[pxy, np.full(len(pxy), lc.body_radius_m)]])
    cf = np.r_[np.full(len(world.circles), -1), pf]
    start, step = -np.radians(lc.fov_deg) / 2, np.radians(lc.resolution_deg)

    def one():
        for k in range(len(idx)):
            m = (cf == k) | (cf < 0)
            cast_scans(pose[k:k + 1, :2], pose[k:k + 1, 2], start, step, lc.n_beams,
                       lc.max_range_m, world.segments, circles[m], np.full(int(m.sum()), -1),
                       world.one_sided)

    def batch():
        cast_scans(pose[:, :2], pose[:, 2], start, step, lc.n_beams, lc.max_range_m,
                   world.segments, circles, cf, world.one_sided)

    def batch30():
        cast_scans(pose[:, :2], pose[:, 2], start, step, lc.n_beams, cfg.dynamic_means.max_range_m,
                   world.segments, circles, cf, world.one_sided)

    t1 = _median_time(one, repeats) / len(idx)
    tb = _median_time(batch, repeats) / len(idx)
    t30 = _median_time(batch30, repeats) / len(idx)
    print(f"LIDAR scan ({lc.n_beams} beams, {len(world.segments)} segments + "
          f"{len(world.circles)} clutter circles + ~{len(pxy) / len(idx):.0f} persons near):")
    print(f"  one scan per call     {t1 * 1e6:8.1f} us/scan")
    print(f"  50 scans per call     {tb * 1e6:8.1f} us/scan  ({tb * 50 * 1e3:.2f} ms per "
          f"simulated second at 50 Hz)")
    print(f"  50 scans, cast to {cfg.dynamic_means.max_range_m:.0f} m (pipeline) {t30 * 1e6:8.1f} "
          f"us/scan")


def bench_dm(scene, cfg: FusionPerceptionConfig, repeats: int) -> None:
    lc, dmc = cfg.lidar, cfg.dynamic_means
    lid = Lidar(lc)
    world_all = StaticWorld.build(scene.buildings, scene.clutter)
    grid = rasterize(scene.buildings, cfg.static_map)
    t_frames = np.arange(200, 700) / 50.0
    j = np.clip(np.searchsorted(scene.times_s, t_frames) - 1, 0, len(scene.times_s) - 2)
    pose = scene.poses[j]
    sensor = mount_pose(pose, lc.mount_x_m, lc.mount_y_m)
    world = world_all.near(sensor[:, :2], lc.max_range_m)
    pf = np.concatenate([np.full(len(scene.person_ids[i]), k) for k, i in enumerate(j)])
    pxy = np.vstack([scene.person_xy[i] for i in j])
    rng = np.random.default_rng(0)
    r, _ = lid.measure(sensor[:, :2], sensor[:, 2], world, pf, pxy, np.zeros_like(pxy),
                       t_frames, rng, True)
    pts, fr, bm = scan_points(r, lid.beam_angles_rad, sensor[:, :2], sensor[:, 2])
    keep = ~grid.is_occupied(pts)
    pts, fr, bm = pts[keep], fr[keep], bm[keep]
    bf, sums, cnts, sse, _ = scan_blobs(pts, fr, bm, dmc.blob_gap_m, 0.5 * np.sqrt(dmc.lambda_m2),
                                        sensor[:, :2], np.radians(lc.resolution_deg))
    bounds = np.searchsorted(bf, np.arange(len(t_frames) + 1))
    pb = np.searchsorted(fr, np.arange(len(t_frames) + 1))
    nf = len(t_frames)

    def fast():
        dm = DynamicMeans(dmc)
        for f in range(nf):
            a, b = bounds[f], bounds[f + 1]
            dm.step(float(t_frames[f]), sums[a:b], cnts[a:b], sse[a:b])

    def fast_points():
        dm = DynamicMeans(dmc)
        for f in range(nf):
            a, b = pb[f], pb[f + 1]
            dm.step(float(t_frames[f]), pts[a:b], np.ones(b - a))

    tf = _median_time(fast, repeats) / nf
    tp = _median_time(fast_points, max(1, repeats // 2)) / nf
    # Reference (random order, 10 restarts) on points vs the fast variant on points and on
    # blobs, all from the reference's state frame after frame: same partition? objective?
    rng = np.random.default_rng(1)
    state = ClusterState.empty()
    same_p, same_b, t_ref, n_ref, rel = 0, 0, 0.0, 60, []

    def part(lab):
        return lab[:, None] == lab[None, :]

    for f in range(n_ref):
        a, b = pb[f], pb[f + 1]
        y = pts[a:b]
        ones, zeros = np.ones(len(y)), np.zeros(len(y))
        t = time.perf_counter()
        lab_r, th_r, n_r, obj_r = dynamic_means_reference(y, state, dmc, rng, restarts=10)
        t_ref += time.perf_counter() - t
        lab_p, _, _ = dynamic_means_step(y, ones, zeros, state, dmc)
        _, bs, bc, be, pblob = scan_blobs(y, np.zeros(len(y), np.int64), bm[a:b], dmc.blob_gap_m,
                                          0.5 * np.sqrt(dmc.lambda_m2), sensor[f:f + 1, :2],
                                          np.radians(lc.resolution_deg))
        lab_b, th_b, _ = dynamic_means_step(bs, bc, be, state, dmc)
        gam = 1 / (1 / state.weight + state.age * dmc.tau) if len(state) else np.zeros(0)
        obj_b = _objective(lab_b[pblob], y, ones, zeros, th_b, gam, state.phi, state.age,
                           dmc.q, dmc.lambda_m2, len(state))
        rel.append(obj_b / obj_r - 1 if obj_r > 0 else 0.0)
        same_p += bool(np.array_equal(part(lab_p), part(lab_r)))
        same_b += bool(np.array_equal(part(lab_b[pblob]), part(lab_r)))
        state, _, _ = end_of_step(state, th_r, n_r, np.arange(len(th_r) - len(state)) + 1000 * f,
                                  dmc)
    print(f"Dynamic Means ({(pb[-1]) / nf:.0f} filtered points, {bounds[-1] / nf:.1f} blobs "
          f"per frame on average):")
    print(f"  fast, on single points (pipeline)   {tp * 1e6:8.1f} us/frame")
    print(f"  fast, on blobs (use_blobs=True)     {tf * 1e6:8.1f} us/frame")
    print(f"  reference, 10 restarts              {t_ref / n_ref * 1e6:8.1f} us/frame")
    print(f"  same partition as the reference: fast on points {same_p}/{n_ref} frames, "
          f"fast on blobs {same_b}/{n_ref}")
    print(f"  DM objective, fast on blobs vs reference: median {np.median(rel):+.1%}, "
          f"worst {np.max(rel):+.1%} (negative = lower = better)")


def bench_full(scene, cfg: FusionPerceptionConfig, minutes: int, repeats: int) -> None:
    per = round(60 / ROC_SCENE.step_s)
    n_min = min(minutes, (len(scene.times_s) - 1) // per)

    def args(m0, m1):
        sl = slice(m0 * per, m1 * per + 1)
        return (scene.times_s[sl], scene.poses[sl], scene.person_ids[sl], scene.person_xy[sl],
                scene.person_vxy[sl])

    # process(): consecutive simulated minutes through one perception, one call per minute
    # (each call is batched internally in 1 s pieces).
    walls, cpus = [], []
    for _ in range(repeats):
        p = FusionPerception.from_config(cfg, scene.buildings, scene.clutter,
                                         np.random.default_rng(0))
        w = []
        c0 = time.process_time()
        for m in range(n_min):
            a = args(m, m + 1)
            if m:
                a = tuple(x[1:] for x in a)
            t = time.perf_counter()
            p.process(*a)
            w.append(time.perf_counter() - t)
        walls.append(w)
        cpus.append(time.process_time() - c0)
    per_min = np.median(np.array(walls), axis=0)
    total = float(np.median(np.sum(walls, axis=1)))
    cpu = float(np.median(cpus))

    def stepwise():
        p = FusionPerception.from_config(cfg, scene.buildings, scene.clutter,
                                         np.random.default_rng(0))
        a = args(0, 1)
        for i in range(len(a[0])):
            p.step(a[0][i], a[1][i], a[2][i], a[3][i], a[4][i])

    ts = _median_time(stepwise, max(1, repeats // 2))
    persons = np.mean([len(x) for x in scene.person_ids[: n_min * per]])
    print(f"Full perception on the ROC scene (LIDAR 50 Hz, 3 cameras 30 fps, "
          f"{persons:.1f} candidate persons per step on average), median of {repeats}:")
    print(f"  process(), {n_min} consecutive simulated minutes: {total:6.2f} s  -> "
          f"{n_min * 60 / total:5.0f}x real time (CPU time {cpu:.2f} s -> "
          f"{n_min * 60 / cpu:.0f}x)")
    print(f"    per simulated minute: median {np.median(per_min):.2f} s "
          f"({60 / np.median(per_min):.0f}x), slowest {per_min.max():.2f} s "
          f"({60 / per_min.max():.0f}x)")
    print(f"  step() every 0.1 s, first minute: {ts:6.2f} s  -> {60 / ts:5.0f}x real time")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--minutes", type=int, default=5, help="simulated minutes of the full run")
    a = ap.parse_args()
    cfg = ROC_PERCEPTION
    scene = make_scene(replace(ROC_SCENE, duration_s=max(600.0, 60.0 * a.minutes)),
                       np.random.default_rng(0))
    bench_scan(scene, cfg, a.repeats)
    bench_dm(scene, cfg, a.repeats)
    bench_full(scene, cfg, a.minutes, a.repeats)


if __name__ == "__main__":
    main()
