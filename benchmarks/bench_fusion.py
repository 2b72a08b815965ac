"""Speed of the fusion perception: compiled kernels against the numpy reference, side by side.

Run: ``python benchmarks/bench_fusion.py [--repeats 5] [--minutes 2] [--no-compile-cost]
[--dm-quality]``. Uses the synthetic ROC scene (:mod:`fusion.synthetic_roc`), so it needs no
SUMO. Prints, per component of the pipeline, the time of the numpy reference and of the
compiled kernel on the same inputs (recorded from a run of the pipeline over the scene) and
their ratio; runs alternate reference, compiled, reference, ... and medians of the repeats are
quoted. Then the whole pipeline, and the one-off cost of compiling the kernels (empty numba
cache) against loading them (warm cache), each in a fresh process.
"""

from __future__ import annotations

import argparse
import copy
import itertools
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fusion import camera, dynamic_means, lidar, perception, tracker  # noqa: E402
from fusion.config import FusionPerceptionConfig  # noqa: E402
from fusion.perception import FusionPerception  # noqa: E402
from fusion.scene import make_scene  # noqa: E402
from fusion.synthetic_roc import ROC_PERCEPTION, ROC_SCENE  # noqa: E402


def _args(scene, m0: float, m1: float):
    per = round(60 / ROC_SCENE.step_s)
    sl = slice(round(m0 * per), round(m1 * per) + 1)
    return (scene.times_s[sl], scene.poses[sl], scene.person_ids[sl], scene.person_xy[sl],
            scene.person_vxy[sl])


def _feed(p: FusionPerception, scene, minutes: float) -> None:
    """The scene's snapshots, a simulated second per call (as the co-simulation does)."""
    arrays = _args(scene, 0, minutes)
    n = len(arrays[0])
    edges = [0, *range(11, n, 10), n]
    for e0, e1 in itertools.pairwise(edges):
        p.process(*(x[e0:e1] for x in arrays))


class _Recorder:
    """Wraps methods/functions and keeps (deep copies of) their arguments."""

    def __init__(self):
        self.calls: dict[str, list] = {}
        self._undo = []

    def wrap(self, owner, name: str, label: str) -> None:
        f = getattr(owner, name)
        calls = self.calls.setdefault(label, [])

        def g(*a, **k):
            calls.append(copy.deepcopy((a, k)))
            return f(*a, **k)

        setattr(owner, name, g)
        self._undo.append((owner, name, f))

    def restore(self) -> None:
        for owner, name, f in reversed(self._undo):
            setattr(owner, name, f)


def record(scene, cfg: FusionPerceptionConfig, minutes: float) -> dict[str, list]:
    """Inputs of every component call during a reference run over ``minutes`` of the scene."""
    rec = _Recorder()
    rec.wrap(dynamic_means.DynamicMeans, "cluster_frames", "dm")
    rec.wrap(lidar, "cast_scans", "cast")
    rec.wrap(lidar.Lidar, "measure", "measure")
    rec.wrap(lidar, "free_points", "points")
    rec.wrap(camera.CameraRig, "detect", "detect")
    rec.wrap(tracker.HitTracker, "update", "tracker")
    rec.wrap(perception._SnapshotBatch, "at", "interpolate")
    try:
        p = FusionPerception.from_config(cfg, scene.buildings, scene.clutter,
                                         np.random.default_rng(0), compiled=False)
        _feed(p, scene, minutes)
    finally:
        rec.restore()
    return rec.calls


def _timers(calls: dict[str, list], cfg: FusionPerceptionConfig):
    """Per component: (label, number of calls, f(compiled) -> seconds of all calls)."""
    from fusion.kernels.raycast import cast_scans as cast_compiled

    def dm(compiled):
        obj = (dynamic_means.CompiledDynamicMeans if compiled
               else dynamic_means.DynamicMeans)(cfg.dynamic_means)
        t = time.perf_counter()
        for (_, *a), k in calls["dm"]:
            obj.cluster_frames(*a, **k)
        return time.perf_counter() - t

    def cast(compiled):
        f = cast_compiled if compiled else lidar.cast_scans
        t = time.perf_counter()
        for a, k in calls["cast"]:
            f(*a, **k)
        return time.perf_counter() - t

    def measure(compiled):
        obj = lidar.Lidar(cfg.lidar, np.random.default_rng(1), compiled=compiled)
        t = time.perf_counter()
        for (_, *a), k in calls["measure"]:
            obj.measure(*a, **k)
        return time.perf_counter() - t

    def points(compiled):
        t = time.perf_counter()
        for a, _ in calls["points"]:
            lidar.free_points(*a[:5], compiled)
        return time.perf_counter() - t

    def detect(compiled):
        rig = calls["detect"][0][0][0]
        obj = camera.CameraRig(rig.config, rig.calibration, np.random.default_rng(2),
                               compiled=compiled)
        t = time.perf_counter()
        for (_, *a), k in calls["detect"]:
            obj.detect(*a, **k)
        return time.perf_counter() - t

    def track(compiled):
        tr0 = calls["tracker"][0][0][0]
        obj = tracker.HitTracker(tr0.methods, tr0.confirm_method, tr0.hit_threshold,
                                 compiled=compiled)
        t = time.perf_counter()
        for (_, *a), k in calls["tracker"]:
            obj.update(*a, **k)
        return time.perf_counter() - t

    def interpolate(compiled):
        t = time.perf_counter()
        for (batch, times, *_), _ in calls["interpolate"]:
            batch.at(times, compiled)
        return time.perf_counter() - t

    return [("Dynamic Means (cluster_frames)", len(calls["dm"]), dm),
            ("LIDAR ray casting (cast_scans)", len(calls["cast"]), cast),
            ("LIDAR scan incl. labels, noise (measure)", len(calls["measure"]), measure),
            ("returns -> free map points", len(calls["points"]), points),
            ("cameras: projection, boxes (detect)", len(calls["detect"]), detect),
            ("tracker: hit accumulation (update)", len(calls["tracker"]), track),
            ("snapshot interpolation", len(calls["interpolate"]), interpolate)]


def _alternate(f, repeats: int) -> tuple[float, float]:
    """Medians of ``f(False)`` and ``f(True)``, alternating; one warm-up call each first."""
    f(False), f(True)
    ref, comp = [], []
    for _ in range(repeats):
        ref.append(f(False))
        comp.append(f(True))
    return statistics.median(ref), statistics.median(comp)


def bench_components(scene, cfg, minutes: float, repeats: int) -> None:
    calls = record(scene, cfg, minutes)
    frames = sum(len(a[1]) for a, _ in calls["dm"])
    print(f"Components on {minutes:g} simulated min of the ROC scene ({frames} LIDAR frames, "
          f"{len(calls['detect'])} batches), medians of {repeats}, alternating:")
    print(f"  {'component':42s} {'calls':>6s} {'numpy ms':>9s} {'numba ms':>9s} "
          f"{'numpy/numba':>11s}")
    for label, n, f in _timers(calls, cfg):
        r, c = _alternate(f, repeats)
        print(f"  {label:42s} {n:6d} {r * 1e3:9.1f} {c * 1e3:9.1f} {r / c:10.1f}x")
    print("  (measure includes the cast; the noise draws of numpy's generator are the same in "
          "both)")


def bench_pipeline(scene, cfg, minutes: float, repeats: int) -> None:
    def run(compiled):
        p = FusionPerception.from_config(cfg, scene.buildings, scene.clutter,
                                         np.random.default_rng(0), compiled=compiled)
        t = time.perf_counter()
        _feed(p, scene, minutes)
        return time.perf_counter() - t

    r, c = _alternate(run, repeats)
    sim = minutes * 60
    print(f"Whole pipeline, {minutes:g} simulated min in 1-s calls (LIDAR 50 Hz, 3 cameras "
          f"30 fps), medians of {repeats}:")
    print(f"  numpy reference {r:7.2f} s ({sim / r:5.0f}x real time)   compiled {c:7.2f} s "
          f"({sim / c:5.0f}x real time)   ratio {r / c:.1f}x")


_FIRST_CALL = """
import time, numpy as np
t0 = time.perf_counter()
from fusion.perception import FusionPerception
from fusion.scene import make_scene
from fusion.synthetic_roc import ROC_PERCEPTION, ROC_SCENE
from dataclasses import replace
scene = make_scene(replace(ROC_SCENE, duration_s=3.0), np.random.default_rng(0))
t1 = time.perf_counter()
p = FusionPerception.from_config(ROC_PERCEPTION, scene.buildings, scene.clutter,
                                 np.random.default_rng(0), compiled={compiled})
t2 = time.perf_counter()
p.process(scene.times_s[:11], scene.poses[:11], scene.person_ids[:11], scene.person_xy[:11],
          scene.person_vxy[:11])
t3 = time.perf_counter()
p.process(scene.times_s[11:22], scene.poses[11:22], scene.person_ids[11:22],
          scene.person_xy[11:22], scene.person_vxy[11:22])
t4 = time.perf_counter()
print(t3 - t2, t4 - t3)
"""


def bench_compile_cost() -> None:
    def first_call(cache_dir: str, compiled: bool) -> tuple[float, float]:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, PYTHONPATH=str(ROOT))
        out = subprocess.run([sys.executable, "-c", _FIRST_CALL.format(compiled=compiled)],
                             env=env, capture_output=True, text=True, check=True, cwd=ROOT)
        a, b = out.stdout.split()
        return float(a), float(b)

    with tempfile.TemporaryDirectory(prefix="numba-cache-") as tmp:
        cold = first_call(tmp, True)
        warm = first_call(tmp, True)
    ref = first_call(tempfile.gettempdir(), False)
    print("One-off cost of the kernels, first 1-s call of a new perception in a fresh process:")
    print(f"  empty numba cache (compiles every kernel, writes the cache): {cold[0]:6.2f} s")
    print(f"  warm cache (loads the compiled kernels):                     {warm[0]:6.2f} s")
    print(f"  numpy reference, first call:                                 {ref[0]:6.2f} s")
    print(f"  the next 1-s call: compiled {warm[1] * 1e3:.1f} ms, reference {ref[1] * 1e3:.1f} ms")


def bench_dm_quality(scene, cfg) -> None:
    """The fast Dynamic Means variant against the published algorithm (10 restarts)."""
    from fusion.dynamic_means import (
        ClusterState,
        dynamic_means_reference,
        dynamic_means_step,
        end_of_step,
    )
    from fusion.frames import mount_pose
    from fusion.lidar import scan_points
    from fusion.static_map import rasterize
    from fusion.world import StaticWorld

    lc, dmc = cfg.lidar, cfg.dynamic_means
    t_frames = np.arange(200, 260) / 50.0
    j = np.clip(np.searchsorted(scene.times_s, t_frames) - 1, 0, len(scene.times_s) - 2)
    sensor = mount_pose(scene.poses[j], lc.mount_x_m, lc.mount_y_m)
    world = StaticWorld.build(scene.buildings, scene.clutter).near(sensor[:, :2], lc.max_range_m)
    pf = np.concatenate([np.full(len(scene.person_ids[i]), k) for k, i in enumerate(j)])
    pxy = np.vstack([scene.person_xy[i] for i in j])
    lid = lidar.Lidar(lc, np.random.default_rng(0))
    r, _ = lid.measure(sensor[:, :2], sensor[:, 2], world, pf, pxy, np.zeros_like(pxy),
                       t_frames)
    pts, fr, _ = scan_points(r, lid.beam_angles_rad, sensor[:, :2], sensor[:, 2])
    keep = ~rasterize(scene.buildings, cfg.static_map).is_occupied(pts)
    pts, fr = pts[keep], fr[keep]
    pb = np.searchsorted(fr, np.arange(len(t_frames) + 1))
    rng = np.random.default_rng(1)
    state = ClusterState.empty()
    same, t_ref, t_fast = 0, 0.0, 0.0
    for f in range(len(t_frames)):
        y = pts[pb[f]:pb[f + 1]]
        t = time.perf_counter()
        lab_r, th_r, n_r, _ = dynamic_means_reference(y, state, dmc, rng, restarts=10)
        t_ref += time.perf_counter() - t
        t = time.perf_counter()
        lab_p, _, _ = dynamic_means_step(y, np.ones(len(y)), np.zeros(len(y)), state, dmc)
        t_fast += time.perf_counter() - t
        same += bool(np.array_equal(lab_p[:, None] == lab_p[None, :],
                                    lab_r[:, None] == lab_r[None, :]))
        state, _, _ = end_of_step(state, th_r, n_r,
                                  np.arange(len(th_r) - len(state)) + 1000 * f, dmc)
    n = len(t_frames)
    print(f"Dynamic Means as run (one deterministic pass) vs as published (10 random restarts), "
          f"{pts.shape[0] / n:.0f} points per frame:")
    print(f"  same partition in {same}/{n} frames; {t_fast / n * 1e6:.0f} us vs "
          f"{t_ref / n * 1e6:.0f} us per frame (numpy)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--minutes", type=float, default=2.0, help="simulated minutes")
    ap.add_argument("--no-compile-cost", action="store_true",
                    help="skip the cold/warm numba cache measurement (fresh processes)")
    ap.add_argument("--dm-quality", action="store_true",
                    help="also compare Dynamic Means with the published 10-restart algorithm")
    a = ap.parse_args()
    cfg = ROC_PERCEPTION
    scene = make_scene(replace(ROC_SCENE, duration_s=max(120.0, 60.0 * a.minutes + 1)),
                       np.random.default_rng(0))
    bench_components(scene, cfg, min(a.minutes, 1.0), a.repeats)
    bench_pipeline(scene, cfg, a.minutes, max(1, a.repeats // 2))
    if not a.no_compile_cost:
        bench_compile_cost()
    if a.dm_quality:
        bench_dm_quality(scene, cfg)


if __name__ == "__main__":
    main()
