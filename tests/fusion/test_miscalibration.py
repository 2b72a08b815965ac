"""Camera calibration errors beyond a constant yaw (drift, jitter, position, time offset)."""

import numpy as np
import pytest

from fusion.camera import Boxes, Calibration
from fusion.errors import FusionConfigError
from fusion.miscalibration import MiscalibratedCamera, MiscalibrationConfig, captured_before
from fusion.sensors import SensorFrames


class _Rig:
    """Two cameras; every frame one box per camera, straight ahead of it (bearing 0)."""

    def __init__(self):
        from fusion.config import CameraConfig

        self.config = CameraConfig(yaws_deg=(30.0, -30.0))
        self.calibration = Calibration.exact(2)

    def detect(self, true_pose, *args, **kwargs):
        nf = len(true_pose)
        fr = np.repeat(np.arange(nf), 2)
        cam = np.tile([0, 1], nf)
        z = np.zeros((2 * nf, 3))
        return Boxes(fr, cam, z, np.zeros((2 * nf, 2)), z.copy(), np.zeros(2 * nf, np.int64))


class _Camera:
    def __init__(self):
        self.rig = _Rig()
        self.rate_hz, self.reach_m, self.mount_xy_m = 30.0, 30.0, (-1.0, 0.0)
        self.calibration = self.rig.calibration
        self.seen = None

    def measure(self, state, frames):
        self.seen = frames
        return self.rig.detect(frames.pose)


def _frames(t):
    n = len(t)
    pose = np.c_[2.0 * t, np.zeros(n), np.zeros(n)]  # 2 m/s along +x
    return SensorFrames(t, pose, np.zeros((n, 3)), np.zeros(1, np.int64), np.zeros(1, np.int64),
                        np.array([[5.0, 1.0]]), np.array([[1.0, -0.5]]))


def test_drift_turns_each_camera_s_bearings_by_minus_its_error():
    cam = MiscalibratedCamera(_Camera(), MiscalibrationConfig(yaw_drift_deg_per_min=0.6),
                              np.random.default_rng(0))
    b = cam.measure(None, _frames(np.array([60.0, 120.0])))
    # After 60 s camera 0 is 0.6 deg off, camera 1 -0.6 deg; at 120 s twice that.
    want = -np.radians([0.6, -0.6, 1.2, -1.2])
    np.testing.assert_allclose(b.bearing_rad[:, 1], want)
    np.testing.assert_allclose(b.bearing_rad[:, 0], want)


def test_jitter_is_independent_per_frame_and_camera_with_the_configured_spread():
    cam = MiscalibratedCamera(_Camera(), MiscalibrationConfig(yaw_jitter_deg=1.0),
                              np.random.default_rng(1))
    b = cam.measure(None, _frames(np.arange(5000) / 30.0))
    e = -b.bearing_rad[:, 1]
    assert np.degrees(e.std()) == pytest.approx(1.0, rel=0.05)
    assert abs(np.corrcoef(e[0::2], e[1::2])[0, 1]) < 0.05


def test_position_error_goes_into_the_calibration_the_boxes_are_made_with():
    inner = _Camera()
    MiscalibratedCamera(inner, MiscalibrationConfig(position_offset_m=(0.2, -0.1)),
                        np.random.default_rng(0))
    np.testing.assert_allclose(inner.rig.calibration.xy_err_m, [[0.2, -0.1], [0.2, -0.1]])


def test_time_offset_shows_the_world_of_the_capture_time_from_the_stamp_time_belief():
    f = _frames(np.arange(4) / 30.0)
    g = captured_before(f, 0.1)
    np.testing.assert_allclose(g.person_xy, [[4.9, 1.05]])
    np.testing.assert_allclose(g.pose[:, 0], f.pose[:, 0] - 0.2)
    # Believed pose (true + error) stays the stamp time's.
    np.testing.assert_allclose(g.pose + g.pose_error, f.pose + f.pose_error)
    inner = _Camera()
    MiscalibratedCamera(inner, MiscalibrationConfig(time_offset_s=0.1),
                        np.random.default_rng(0)).measure(None, f)
    np.testing.assert_allclose(inner.seen.person_xy, g.person_xy)


def test_config_fields_are_checked():
    assert not MiscalibrationConfig().any
    with pytest.raises(FusionConfigError, match=r"miscalibration\.yaw_jitter_deg"):
        MiscalibrationConfig(yaw_jitter_deg=-1.0)
    with pytest.raises(FusionConfigError, match="position_offset_m"):
        MiscalibrationConfig(position_offset_m=(0.1,))


@pytest.mark.parametrize("cls", ["AssociationConfig", "MiscalibrationConfig"])
def test_every_field_declares_unit_source_and_what_it_allows(cls):
    import dataclasses

    from campus_core.fields import SOURCE_KINDS, spec_of, walk
    from fusion import config, miscalibration
    from fusion.association_rules import ASSOCIATIONS

    c = getattr(config, cls, None) or getattr(miscalibration, cls)
    rows = list(walk(c))
    assert len(rows) == len(dataclasses.fields(c))
    for row in rows:
        assert row.spec is not None and row.spec.source_kind in SOURCE_KINDS, row.key
        if row.type.startswith("number") or row.type.startswith("tuple"):
            assert row.spec.range is not None, row.key
    if cls == "AssociationConfig":
        assert spec_of(c, "method").choices is ASSOCIATIONS
