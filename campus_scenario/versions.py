"""The versions a run records and ``campus-mod --version`` prints (read from the installed
distributions' metadata, so nothing is imported)."""

from __future__ import annotations

import platform
from importlib import metadata

#: The SUMO distributions, installed as one set (pyproject pins them to one version).
SUMO_PACKAGES = ("eclipse-sumo", "libsumo", "sumolib", "sumo-data")
#: The other distributions summary.json lists.
SCIENTIFIC_PACKAGES = ("numpy", "scipy", "pandas", "shapely", "networkx")


def version_of(name: str) -> str:
    """An installed distribution's version, or ``not installed``."""
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def versions() -> dict[str, str]:
    """summary.json's ``versions``: Python, campus-mod, the SUMO set and the scientific
    packages."""
    return {"python": platform.python_version(),
            **{p: version_of(p) for p in ("campus-mod", *SUMO_PACKAGES, *SCIENTIFIC_PACKAGES)}}


def version_text() -> str:
    """``campus-mod --version``: the package's version and the SUMO distributions'."""
    sumo = ", ".join(f"{name} {version_of(name)}" for name in SUMO_PACKAGES)
    return (f"campus-mod {version_of('campus-mod')} (Python {platform.python_version()}; "
            f"SUMO: {sumo})")
