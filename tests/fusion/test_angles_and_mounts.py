"""Angle wrapping and mount poses."""

import numpy as np

from fusion.frames import mount_pose, mount_xy, wrap_angle


def test_wrap_angle_into_minus_pi_pi():
    a = np.array([0.0, np.pi, -np.pi, 3 * np.pi / 2, -3 * np.pi / 2, 7.0, -7.0])
    w = wrap_angle(a)
    assert ((w >= -np.pi) & (w < np.pi)).all()
    np.testing.assert_allclose(np.cos(w), np.cos(a), atol=1e-15)
    np.testing.assert_allclose(np.sin(w), np.sin(a), atol=1e-15)
    assert w[1] == -np.pi and w[2] == -np.pi and w[0] == 0.0


def test_mount_xy_and_pose():
    pose = np.array([[1.0, 2.0, np.pi / 2], [0.0, 0.0, 0.0], [5.0, -1.0, np.pi]])
    xy = mount_xy(pose, -1.0, 0.5)
    # Heading +y: forward -1 is -y, left 0.5 is -x; heading +x: as given; heading -x: mirrored.
    np.testing.assert_allclose(xy, [[0.5, 1.0], [-1.0, 0.5], [6.0, -1.5]], atol=1e-15)
    p = mount_pose(pose, -1.0, 0.5)
    np.testing.assert_array_equal(p[:, :2], xy)
    np.testing.assert_array_equal(p[:, 2], pose[:, 2])
    # Per-row mounts broadcast like scalars.
    np.testing.assert_array_equal(mount_xy(pose, np.full(3, -1.0), np.full(3, 0.5)), xy)
