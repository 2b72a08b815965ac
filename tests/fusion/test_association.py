"""MLF and DF hits (eq. 1) and the alignment distance."""

import numpy as np
import pytest

from fusion.association import (
    DistributedFusion,
    MaximumLikelihoodFusion,
    alignment_distance,
    pair_boxes_with_clusters,
)


def _box_towards(target, origin=(0.0, 0.0), halfwidth=0.25, yaw_err=0.0):
    v = np.asarray(target) - origin
    r = np.hypot(*v)
    b = np.arctan2(v[1], v[0]) + yaw_err
    h = np.arcsin(halfwidth / r)
    return np.array([b + h, b, b - h])


def test_alignment_distance_zero_when_aligned_and_grows_with_yaw_error():
    c = np.array([[8.0, 3.0]])
    o = np.zeros((1, 2))
    d, r = alignment_distance(o, _box_towards(c[0])[None], c, 0.25)
    assert d[0] == pytest.approx(0.0, abs=1e-12) and r[0] == pytest.approx(np.hypot(8, 3))
    d, _ = alignment_distance(o, _box_towards(c[0], yaw_err=0.01)[None], c, 0.25)
    assert d[0] == pytest.approx(0.03)


def test_mlf_gives_one_hit_to_best_within_gate():
    d = np.array([0.05, 0.01, 0.2, 0.3, 0.4])
    box = np.array([0, 0, 0, 1, 1])
    h = MaximumLikelihoodFusion(0.1).hits(d, box, 2)
    np.testing.assert_array_equal(h, [0, 1, 0, 0, 0])


def test_df_partial_hits():
    d = np.array([0.0, 0.1, 0.3, 0.9])
    h = DistributedFusion(0.01, 0.5).hits(d, np.zeros(4, int), 1)
    np.testing.assert_allclose(h, [1.0, np.exp(-0.5), np.exp(-4.5), 0.0])


def test_pairs_share_group():
    bi, ci = pair_boxes_with_clusters(np.array([3, 1, 5]), np.array([1, 1, 3, 4]))
    np.testing.assert_array_equal(bi, [0, 1, 1])
    np.testing.assert_array_equal(ci, [2, 0, 1])
