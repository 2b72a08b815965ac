import numpy as np
import pytest

from observer.config import ObserverConfig
from observer.errors import ObserverInputError
from observer.geometry import link_geometry, observed_pieces
from sumo_net.network import PedestrianNetwork


def _straight():
    return PedestrianNetwork.from_polylines({"a": (0, 0), "b": (100, 0)}, [("a", "b")])


def test_straight_link_sector_and_band():
    g = link_geometry(_straight())
    p = observed_pieces(g, np.array([[50.0, 0.0]]), np.array([0.0]),
                        ObserverConfig(visibility_halfwidth_m=0.0))
    # a->b sees [50, 70]; b->a (reversed geometry) the same stretch at arclength [30, 50]
    assert list(p.link) == [0, 1]
    np.testing.assert_allclose(p.x2_m, [50, 30])
    np.testing.assert_allclose(p.x1_m, [70, 50])
    p = observed_pieces(g, np.array([[50.0, 0.0]]), np.array([0.0]), ObserverConfig())
    # both sidewalks at +/-3 m inside: from 3/tan(80 deg) ahead to sqrt(20^2 - 3^2)
    np.testing.assert_allclose(p.x2_m[0], 50 + 3 / np.tan(np.radians(80)))
    np.testing.assert_allclose(p.x1_m[0], 50 + np.sqrt(400 - 9))


def test_reflex_fov_and_full_circle():
    g = link_geometry(_straight())
    cfg = ObserverConfig(visibility_halfwidth_m=0.0, fov_deg=270)
    p = observed_pieces(g, np.array([[50.0, 0.0]]), np.array([np.pi / 2]), cfg)
    np.testing.assert_allclose([p.x2_m[0], p.x1_m[0]], [30, 70])
    cfg = ObserverConfig(visibility_halfwidth_m=0.0, fov_deg=360)
    p = observed_pieces(g, np.array([[50.0, 5.0]]), np.array([0.0]), cfg)
    h = np.sqrt(400 - 25)
    np.testing.assert_allclose([p.x2_m[0], p.x1_m[0]], [50 - h, 50 + h])


def test_curved_link_gives_two_pieces():
    # a U-shaped link whose two legs cross the sector, the bottom outside the range
    pts = [(0, 0), (0, 60), (10, 60), (10, 0)]
    net = PedestrianNetwork.from_polylines({"a": (0, 0), "b": (10, 0)}, [("a", "b", pts)])
    g = link_geometry(net)
    cfg = ObserverConfig(visibility_halfwidth_m=0.0, fov_deg=360, range_m=15)
    p = observed_pieces(g, np.array([[5.0, 60.0 - 30.0]]), np.array([0.0]), cfg)
    a_b = p.link == 0
    assert a_b.sum() == 2
    h = np.sqrt(15**2 - 25)
    np.testing.assert_allclose(p.x2_m[a_b], [30 - h, 70 + 60 - 30 - h])
    np.testing.assert_allclose(p.x1_m[a_b] - p.x2_m[a_b], [2 * h, 2 * h])


def test_occlusion_removes_hidden_stretch():
    from shapely.geometry import box

    net = PedestrianNetwork.from_polylines({"a": (0, 0), "b": (100, 0)}, [("a", "b")],
                                           buildings=[box(58, -1, 60, 1)])
    g = link_geometry(net)
    cfg = ObserverConfig(visibility_halfwidth_m=0.0, occlusion=True)
    p = observed_pieces(g, np.array([[50.0, 0.0]]), np.array([0.0]), cfg)
    assert p.x1_m[p.link == 0].max() == pytest.approx(58.0)


@pytest.mark.parametrize("kw", [{"range_m": 0}, {"fov_deg": 400}, {"confidence": 1.0},
                                {"speed_average": "mean"}, {"mount_offset_m": (1,)}])
def test_config_validation(kw):
    with pytest.raises(ObserverInputError, match=next(iter(kw))):
        ObserverConfig(**kw)
