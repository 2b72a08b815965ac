"""The static world near a batch of sensor positions, and mount poses, in compiled loops
(same values as :meth:`fusion.world.StaticWorld.near` and :func:`fusion.frames.mount_pose`)."""

from __future__ import annotations

import math

import numba
import numpy as np

from fusion.kernels.common import JIT


@numba.njit(**JIT)
def near_masks(xy, centre, radius_m, segments, circles):
    """Which segments and circles lie within ``radius_m`` plus the spread of ``xy`` around
    ``centre`` (their mean, from numpy) of ``centre``."""
    spread = -np.inf
    for i in range(len(xy)):
        spread = max(spread, math.hypot(xy[i, 0] - centre[0], xy[i, 1] - centre[1]))
    rad = radius_m + spread if len(xy) else radius_m
    ks = np.empty(len(segments), np.bool_)
    for s in range(len(segments)):
        ax, ay, bx, by = segments[s, 0], segments[s, 1], segments[s, 2], segments[s, 3]
        ex = bx - ax
        ey = by - ay
        el2 = max(ex * ex + ey * ey, 1e-18)
        u = ((centre[0] - ax) * ex + (centre[1] - ay) * ey) / el2
        u = min(max(u, 0.0), 1.0)
        ks[s] = math.hypot(centre[0] - ax - u * ex, centre[1] - ay - u * ey) <= rad
    kc = np.empty(len(circles), np.bool_)
    for c in range(len(circles)):
        kc[c] = (math.hypot(circles[c, 0] - centre[0], circles[c, 1] - centre[1])
                 - circles[c, 2] <= rad)
    return ks, kc


@numba.njit(**JIT)
def mount_pose(pose, mount_x_m, mount_y_m):
    """:func:`fusion.frames.mount_pose` of (n, 3) poses."""
    out = np.empty((len(pose), 3))
    for i in range(len(pose)):
        c = math.cos(pose[i, 2])
        s = math.sin(pose[i, 2])
        out[i, 0] = pose[i, 0] + c * mount_x_m - s * mount_y_m
        out[i, 1] = pose[i, 1] + s * mount_x_m + c * mount_y_m
        out[i, 2] = pose[i, 2]
    return out
