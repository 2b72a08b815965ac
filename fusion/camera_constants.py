"""Constants of the camera and detector model, shared by :mod:`fusion.camera` and its
compiled kernels (:mod:`fusion.kernels.camera`), which both import them from here."""

from __future__ import annotations

import numpy as np

#: Box truth codes besides person row indices (>= 0).
BOX_FALSE = -1
BOX_LOOKALIKE = -2
#: Agent kinds a perception is given with its persons: walkers, and moving non-pedestrians
#: (cyclists) that the LIDAR sees like a walker and the person detector mostly rejects.
AGENT_PEDESTRIAN = 0
AGENT_NONPEDESTRIAN = 1

#: Targets closer to the camera centre than this are not imaged (m): the silhouette would
#: fill the frame and the tangent construction degenerates (our choice).
MIN_TARGET_RANGE_M = 0.5
#: Visibility is tested along three rays per target, at these fractions of the silhouette's
#: angular half-width (left part, centre, right part); a target is visible if at least
#: ``MIN_VISIBLE_RAYS`` of them reach it (our choice: a half-occluded person is still detected).
VISIBILITY_RAY_FRACTIONS = (-0.8, 0.0, 0.8)
MIN_VISIBLE_RAYS = 2
#: A visibility ray ends this far before the target point, so the target's own surface never
#: counts as an occluder (m).
TARGET_CLEARANCE_M = 0.05
#: Box edges must lie within this angle of the optical axis (rad), just inside 90 deg, so that
#: ``tan`` of the edge bearing stays finite.
MAX_EDGE_ANGLE_RAD = np.pi / 2.05
#: False-positive boxes get the width of a person at a range drawn uniformly from this interval
#: (m) (our choice: spans the detector's working range).
FALSE_BOX_RANGE_M = (4.0, 25.0)
