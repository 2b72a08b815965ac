"""``estimates.geojson``: every link's estimates with its geometry, for GIS (QGIS, geopandas).

One GeoJSON Feature per directed link, its LineString the link's centre line FROM -> TO.
Coordinates are WGS84 lon/lat (degrees, RFC 7946) when the network carries a projection
(``<location projParameter>`` of the net file, converted as sumolib converts it); otherwise
they are the map frame (m) and the collection says so in its foreign member
``"frame": "map"`` (GIS tools then read the numbers as if they were degrees).

Properties of each feature: ``link, from_node, to_node, length_m``; ``sumo_edges`` (the SUMO
edge ids its walkers use, in chain order) and ``drive_edges`` (the shuttle's, may be empty);
the moving observer's ``rate_per_min, lower_per_min, upper_per_min, count, exposure_s,
observations, reliable``; and ``counter_rate_per_min`` and ``truth_rate_per_min`` where the
table has those methods. Missing numbers are ``null``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from observer.io import atomic_write
from observer.rows import reliable
from sumo_net.network import PedestrianNetwork

_MO_FIELDS = ("rate_per_min", "lower_per_min", "upper_per_min", "count", "exposure_s",
              "observations")


def _num(v: Any) -> Any:
    if v is None:
        return None
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    try:
        f = float(v)
    except (TypeError, ValueError):
        return v
    return None if math.isnan(f) else f


def estimates_geojson(net: PedestrianNetwork, estimates: pd.DataFrame) -> dict[str, Any]:
    """The GeoJSON FeatureCollection of ``estimates`` (estimates.csv's rows) on ``net``.

    Parameters
    ----------
    net : PedestrianNetwork
    estimates : DataFrame
        One row per (link, method), columns as in estimates.csv (``reliable`` optional).
    """
    proj = net.projection()
    by_method = {m: g.set_index("link") for m, g in estimates.groupby("method", sort=False)}
    mo = by_method.get("moving_observer")
    features = []
    for lid in net.link_ids:
        lk = net.link(lid)
        xy = np.asarray(lk.geometry.coords, dtype=float)[:, :2]
        if proj is not None:
            lon, lat = proj.to_lonlat(xy[:, 0], xy[:, 1])
            coords = [[round(float(a), 8), round(float(b), 8)] for a, b in zip(lon, lat,
                                                                               strict=True)]
        else:
            coords = [[round(float(a), 3), round(float(b), 3)] for a, b in xy]
        props: dict[str, Any] = {
            "link": lid, "from_node": lk.from_node, "to_node": lk.to_node,
            "length_m": round(float(lk.length_m), 3),
            "sumo_edges": list(lk.ped_edges), "drive_edges": list(lk.drive_edges),
        }
        if mo is not None and lid in mo.index:
            row = mo.loc[lid]
            for f in _MO_FIELDS:
                props[f] = _num(row[f]) if f in row.index else None
            rel = row["reliable"] if "reliable" in row.index else None
            if rel is None or (isinstance(rel, float) and math.isnan(rel)):
                rel = bool(reliable(np.array([row["exposure_s"]]))[0])
            props["reliable"] = bool(rel) if not isinstance(rel, str) else rel == "True"
        else:
            props.update(dict.fromkeys(_MO_FIELDS), reliable=False)
        for method, key in (("stationary_counter", "counter_rate_per_min"),
                            ("ground_truth", "truth_rate_per_min")):
            g = by_method.get(method)
            if g is not None and lid in g.index:
                props[key] = _num(g.loc[lid, "rate_per_min"])
        features.append({"type": "Feature", "id": lid, "properties": props,
                         "geometry": {"type": "LineString", "coordinates": coords}})
    out: dict[str, Any] = {"type": "FeatureCollection", "features": features}
    if proj is None:
        out["frame"] = "map"
    return out


def write_estimates_geojson(net: PedestrianNetwork, estimates: pd.DataFrame,
                            path: str | Path) -> Path:
    """Write :func:`estimates_geojson` atomically to ``path``."""
    text = json.dumps(estimates_geojson(net, estimates), separators=(",", ":")) + "\n"
    return atomic_write(path, lambda p: p.write_text(text))
