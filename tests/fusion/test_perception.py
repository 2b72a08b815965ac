"""The whole pipeline: determinism, step == process, noise-free exactness, DF vs MLF."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from shapely.geometry import box

from fusion.config import (
    CameraConfig,
    LidarConfig,
    LocalizationConfig,
    PerceptionConfig,
    perception_config_from_mapping,
)
from fusion.evaluation import ground_truth_set, match_tracks, roc_curve
from fusion.perception import FusionPerception
from fusion.world import Clutter
from sumo_net.errors import InputError


def straight_scene(duration_s=20.0, step_s=0.1):
    """Shuttle along +x at 3.5 m/s; walkers on sidewalks at y = +-4 both ways; a building."""
    times = np.arange(int(duration_s / step_s) + 1) * step_s
    poses = np.c_[3.5 * times, np.zeros_like(times), np.zeros_like(times)]
    starts = [(10, 4.0, 1.3), (30, -4.0, -1.5), (45, 4.2, -1.2), (40, -4.0, 1.6)]
    ids, xy, vxy = [], [], []
    for t in times:
        p = np.array([[x0 + v * t, y] for x0, y, v in starts])
        ids.append(np.array([f"p{i}" for i in range(len(starts))]))
        xy.append(p)
        vxy.append(np.array([[v, 0.0] for _, _, v in starts]))
    buildings = [box(0, 9, 30, 20), box(40, -22, 70, -9)]
    clutter = Clutter(circles=np.array([[20.0, 6.0, 0.2], [50.0, -6.5, 0.25]]),
                      circle_kind=np.array(["tree", "tree"]), lookalike=np.array([True, True]))
    return times, poses, ids, xy, vxy, buildings, clutter


def exact_config(**camera):
    """Every error off except what the caller sets on the camera."""
    cam = replace(CameraConfig(), pixel_sigma_px=0.0, false_boxes_per_frame=0.0,
                  lookalike_prob=0.0, detect_prob_near=1.0, detect_range50_m=1e3,
                  calib_yaw_sigma_deg=0.0, calib_xy_sigma_m=0.0, calib_focal_rel_sigma=0.0,
                  **camera)
    return PerceptionConfig(
        lidar=replace(LidarConfig(), range_sigma_m=0.0, dropout_prob=0.0),
        camera=cam,
        localization=LocalizationConfig(sigma_xy_m=0.0, sigma_yaw_deg=0.0),
    )


def run(cfg, seed=0, batched=True):
    times, poses, ids, xy, vxy, bld, clu = straight_scene()
    p = FusionPerception(cfg, bld, clu, np.random.default_rng(seed))
    if batched:
        p.process(times, poses, ids, xy, vxy)
    else:
        for i in range(len(times)):
            p.step(times[i], poses[i], ids[i], xy[i], vxy[i])
    return p


def test_same_seed_same_output_and_step_equals_process_without_noise():
    cfg = PerceptionConfig()
    a = run(cfg, 5).history()
    pd.testing.assert_frame_equal(a, run(cfg, 5).history())
    pd.testing.assert_frame_equal(run(cfg, 5, batched=False).history(),
                                  run(cfg, 5, batched=False).history())
    assert not a.equals(run(cfg, 6).history())
    # Random streams are consumed per batch, so step() and process() draw differently with
    # noise; without noise they are the same computation.
    exact = PerceptionConfig(noise=False)
    pd.testing.assert_frame_equal(run(exact, batched=True).history(),
                                  run(exact, batched=False).history())


def test_noise_free_tracks_follow_pedestrians_exactly():
    p = run(PerceptionConfig(noise=False))
    hist, truth = p.history(), p.truth_table()
    gt = ground_truth_set(truth)
    m = match_tracks(hist, truth)
    assert set(gt) == {"p0", "p1", "p2", "p3"}
    assert set(m.dropna()) == set(gt)
    # Positions: the centroid of the visible arc (inside the body radius) plus the lag of the
    # Dynamic Means prior and the alpha-beta filter at walking speed.
    merged = hist.merge(truth, on="time_s")
    d = np.hypot(merged.x_m_x - merged.x_m_y, merged.y_m_x - merged.y_m_y).to_numpy()
    d = d[d < 1.0]
    assert d.max() <= 0.4 and np.median(d) <= LidarConfig().body_radius_m
    # Noise-free perception is deterministic regardless of the seed.
    pd.testing.assert_frame_equal(hist, run(PerceptionConfig(noise=False), seed=9).history())


def _hit_rate(p, method, threshold):
    hist, truth = p.history(), p.truth_table()
    c = roc_curve(p.final_hits(method), match_tracks(hist, truth), ground_truth_set(truth), 20.0)
    i = np.searchsorted(c.threshold, threshold)
    return c.hit_rate[min(i, len(c.hit_rate) - 1)] if i < len(c.threshold) else 0.0


def test_df_beats_mlf_under_calibration_error():
    exact = run(exact_config())
    assert _hit_rate(exact, "mlf", 10) == 1.0 and _hit_rate(exact, "df", 10) == 1.0
    off = run(exact_config(calib_yaw_offset_deg=(2.5, -2.5, 2.5)))
    assert _hit_rate(off, "df", 10) == 1.0
    assert _hit_rate(off, "mlf", 10) < 0.5
    assert off.final_hits("df").max() > 10


def test_config_errors_are_one_line_input_errors():
    with pytest.raises(InputError, match="unknown key 'lidarr'"):
        perception_config_from_mapping({"lidarr": {}})
    with pytest.raises(InputError, match=r"lidar\.rate_hz"):
        perception_config_from_mapping({"lidar": {"rate_hz": -1}})
    with pytest.raises(InputError, match="allowed"):
        perception_config_from_mapping({"camera": {"fps": 30}})
    cfg = perception_config_from_mapping({"camera": {"yaws_deg": [40, -40]},
                                          "fusion": {"method": "mlf"}})
    assert cfg.camera.yaws_deg == (40.0, -40.0) and cfg.fusion.method == "mlf"
    with pytest.raises(InputError):
        FusionPerception(PerceptionConfig(), [], None, None)
