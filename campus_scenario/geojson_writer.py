"""The ``geojson`` output writer: ``estimates.geojson`` of a run (:mod:`observer.geojson`)."""

from __future__ import annotations

from campus_scenario.writers import RunRecord, Writer
from observer.geojson import write_estimates_geojson


class GeoJSONWriter(Writer):
    """estimates.geojson: every link's estimates with its geometry (lon/lat when the network
    carries a projection, else the map frame)."""

    def write(self, record: RunRecord) -> None:
        write_estimates_geojson(record.net, record.estimates, record.out / "estimates.geojson")
