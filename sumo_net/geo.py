"""A SUMO network's own projection: map frame (x, y in m) <-> WGS84 lon/lat (degrees).

SUMO writes the projection of a geo-referenced network in its ``<location>`` element:
``projParameter`` (a PROJ string, e.g. UTM) and ``netOffset`` (added to the projected
coordinates to give the map frame). The conversion is sumolib's
(``Net.convertXY2LonLat`` / ``convertLonLat2XY``: subtract / add the offset, then PROJ),
vectorised over arrays with pyproj. A network without ``projParameter`` (or ``"!"``, SUMO's
"no projection") has none: its coordinates are the map frame only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from sumo_net.errors import InputError


@dataclass(frozen=True)
class MapProjection:
    """PROJ string and offset of a network (:func:`map_projection`)."""

    proj: str
    offset_m: tuple[float, float]

    def _proj(self):
        import pyproj  # local: only geo-referenced input and output need it

        return pyproj.Proj(self.proj)

    def to_lonlat(self, x_m: np.ndarray, y_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Map frame (m) -> lon, lat (degrees, WGS84)."""
        x = np.asarray(x_m, dtype=float) - self.offset_m[0]
        y = np.asarray(y_m, dtype=float) - self.offset_m[1]
        lon, lat = self._proj()(x, y, inverse=True)
        return np.asarray(lon, dtype=float), np.asarray(lat, dtype=float)

    def to_xy(self, lon_deg: np.ndarray, lat_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """lon, lat (degrees, WGS84) -> map frame (m)."""
        x, y = self._proj()(np.asarray(lon_deg, dtype=float), np.asarray(lat_deg, dtype=float))
        return (np.asarray(x, dtype=float) + self.offset_m[0],
                np.asarray(y, dtype=float) + self.offset_m[1])

    def yaw_to_map(self, lon_deg: np.ndarray, lat_deg: np.ndarray,
                   yaw_rad: np.ndarray, step_m: float = 0.5) -> np.ndarray:
        """A heading counter-clockwise from east (local east-north frame, rad) -> the map
        frame's yaw (rad): a ``step_m`` geodesic step on the WGS84 ellipsoid along the heading,
        projected (the map's north differs from true north by the grid convergence, up to a
        few degrees in UTM)."""
        import pyproj

        lon = np.asarray(lon_deg, dtype=float)
        lat = np.asarray(lat_deg, dtype=float)
        yaw = np.broadcast_to(np.asarray(yaw_rad, dtype=float), lon.shape)
        az = 90.0 - np.degrees(yaw)  # azimuth: degrees clockwise from north
        lon1, lat1, _ = pyproj.Geod(ellps="WGS84").fwd(
            lon, lat, az, np.full(lon.shape, float(step_m)))
        x0, y0 = self.to_xy(lon, lat)
        x1, y1 = self.to_xy(np.asarray(lon1), np.asarray(lat1))
        return np.arctan2(y1 - y0, x1 - x0)


def map_projection(location: Mapping[str, str], where: str = "network") -> MapProjection | None:
    """The projection of a network's ``<location>`` attributes, or None when it has none.

    Raises
    ------
    InputError
        A ``netOffset`` that is not two numbers.
    """
    proj = (location.get("projParameter") or "").strip()
    if not proj or proj == "!":
        return None
    try:
        ox, oy = (float(v) for v in location.get("netOffset", "0,0").split(","))
    except ValueError:
        raise InputError(f"{where}: <location netOffset={location.get('netOffset')!r}>: "
                         "expected 'x,y' numbers") from None
    return MapProjection(proj, (ox, oy))
