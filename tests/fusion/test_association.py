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


def test_centre_distance_compares_every_box_edge_with_the_centre_bearing():
    from fusion.association import centre_distance

    c = np.array([[8.0, 3.0]])
    box = _box_towards(c[0])
    # A perfectly aligned box still has its two edges one half-angle off the centre.
    d = centre_distance(np.zeros((1, 2)), box[None], c)
    assert d[0] == pytest.approx(2 * np.arcsin(0.25 / np.hypot(8, 3)))
    # So a narrow box (a far walker) is "closer" to a near cluster than the width-aware
    # distance says: the two readings rank clusters differently.
    far = np.array([[16.0, 6.0]])
    dn = centre_distance(np.zeros((2, 2)), np.vstack([_box_towards(far[0])] * 2), np.r_[far, c])
    dw, _ = alignment_distance(np.zeros((2, 2)), np.vstack([_box_towards(far[0])] * 2),
                               np.r_[far, c], 0.25)
    assert dw[0] < dw[1] and dn[0] == pytest.approx(dn[1])


def test_shared_hits_split_each_box_s_one_hit():
    d = np.array([0.02, 0.05, 0.6, 0.03, 0.9, 0.02, 0.02])
    box = np.array([0, 0, 0, 1, 2, 3, 3])
    for sigma in (0.0, 1e-6, 0.001, 0.01, 1.0):
        h = DistributedFusion(sigma, 0.5, share=True).hits(d, box, 4)
        # Boxes with a pair in the gate hand out exactly one hit; box 2 (only a pair beyond
        # the gate) none.
        np.testing.assert_allclose(np.bincount(box, h, 4), [1.0, 1.0, 0.0, 1.0])
        assert h[2] == 0.0 and h[4] == 0.0
    # Raw hits of one box can sum to more than one.
    raw = DistributedFusion(0.01, 0.5).hits(d, box, 4)
    assert np.bincount(box, raw, 4)[0] > 1.5
    # Tiny sigma: the ratio of the same kernel, no underflow: the best gets the whole hit.
    h = DistributedFusion(1e-7, 0.5, share=True).hits(d, box, 4)
    np.testing.assert_allclose(h, [1.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.5])
    # sigma = 0 is that limit.
    np.testing.assert_allclose(DistributedFusion(0.0, 0.5, share=True).hits(d, box, 4), h)


def test_paper_mlf_has_no_gate():
    from fusion.association_rules import ASSOCIATIONS
    from fusion.config import AssociationConfig

    d = np.array([2.0, 3.0])
    a = AssociationConfig()
    np.testing.assert_array_equal(ASSOCIATIONS.get("mlf_nogate")(a).hits(d, np.zeros(2, int), 1),
                                  [1.0, 0.0])
    np.testing.assert_array_equal(ASSOCIATIONS.get("mlf")(a).hits(d, np.zeros(2, int), 1),
                                  [0.0, 0.0])


def test_every_registered_rule_is_a_method_choice_and_builds():
    from fusion.association_rules import ASSOCIATIONS
    from fusion.config import AssociationConfig
    from fusion.errors import FusionConfigError

    assert set(ASSOCIATIONS.names()) >= {"df", "mlf", "mlf_nogate", "df_shared", "df_centre",
                                         "df_centre_shared"}
    d = np.array([0.01, 0.2, 0.04])
    for name in ASSOCIATIONS.names():
        rule = ASSOCIATIONS.get(name)(AssociationConfig(method=name))
        h = rule.hits(d, np.array([0, 0, 1]), 2)
        assert h.shape == (3,) and (h >= 0).all() and h.max() > 0
    with pytest.raises(FusionConfigError, match=r"association\.method"):
        AssociationConfig(method="nope")


def test_default_associators_are_df_and_mlf_then_the_confirming_rule():
    from dataclasses import replace

    from fusion.config import FusionPerceptionConfig
    from fusion.perception import default_associators

    cfg = FusionPerceptionConfig()
    a = default_associators(cfg)
    assert list(a) == ["df", "mlf", cfg.association.method]
    assert (a["df"].sigma_rad2, a["df"].gate_rad, a["df"].distance, a["df"].share) == (
        0.01, 0.5, "width", False)
    assert a["mlf"].gate_rad == 0.06
    # The default confirms with the comparison's pooled choice: shared hits, decayed.
    assert cfg.association.method == "df_shared" and a["df_shared"].share
    assert cfg.association.hit_decay_s == 4.0
    b = default_associators(replace(cfg, association=replace(cfg.association, method="df")))
    assert list(b) == ["df", "mlf"]
