"""Planar geometry shared by the sensors: angle wrapping and mount poses in the map frame.

Poses are ``(x_m, y_m, yaw_rad)`` in the map frame, yaw counter-clockwise from +x. A sensor
mounted at ``(mount_x_m, mount_y_m)`` in the vehicle frame (+x forward along the vehicle axis,
+y to the left) sits at ``xy + R(yaw) (mount_x_m, mount_y_m)`` in the map frame.
"""

from __future__ import annotations

import numpy as np


def wrap_angle(a_rad: np.ndarray) -> np.ndarray:
    """Angles wrapped into ``[-pi, pi)`` (rad), elementwise."""
    return (a_rad + np.pi) % (2.0 * np.pi) - np.pi


def mount_xy(pose: np.ndarray, mount_x_m, mount_y_m) -> np.ndarray:
    """Map-frame position of a point fixed on the vehicle.

    Parameters
    ----------
    pose : (..., 3) float array
        Vehicle pose(s): x (m), y (m), yaw (rad).
    mount_x_m, mount_y_m : float or array broadcastable to ``pose[..., 0]``
        Position in the vehicle frame: forward and to the left of the pose's origin (m).

    Returns
    -------
    (..., 2) float array
        Map-frame position (m).
    """
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    return np.stack([pose[..., 0] + c * mount_x_m - s * mount_y_m,
                     pose[..., 1] + s * mount_x_m + c * mount_y_m], axis=-1)


def mount_pose(pose: np.ndarray, mount_x_m: float, mount_y_m: float,
               compiled: bool = False) -> np.ndarray:
    """Map-frame pose of a sensor mounted on the vehicle with the vehicle's heading.

    Parameters
    ----------
    pose : (n, 3) float array
        Vehicle poses: x (m), y (m), yaw (rad).
    mount_x_m, mount_y_m : float
        Mount position in the vehicle frame (m), see :func:`mount_xy`.
    compiled : bool
        One compiled loop (:func:`fusion.kernels.world.mount_pose`) instead of numpy; the
        same values.

    Returns
    -------
    (n, 3) float array
        Sensor x (m), y (m) and the vehicle's yaw (rad).
    """
    if compiled:
        from fusion.kernels.world import mount_pose as kernel

        return kernel(np.ascontiguousarray(pose, np.float64), float(mount_x_m),
                      float(mount_y_m))
    return np.column_stack([mount_xy(pose, mount_x_m, mount_y_m), pose[:, 2]])
