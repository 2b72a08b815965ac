"""The exception the fusion package raises for bad configuration or input values."""

from __future__ import annotations


class FusionConfigError(ValueError):
    """A fusion configuration value or input is not what was expected.

    Parameters
    ----------
    message : str
        One line that names the field and what was expected, e.g. ``"lidar.rate_hz must be a
        finite number > 0, got -3"``; a command line prints it as it is and exits with status 2.
    field : str, optional
        Dotted path of the offending field within the fusion config (``"lidar.rate_hz"``), so a
        caller that nests the fusion table elsewhere can prefix its own path.
    """

    def __init__(self, message: str, field: str | None = None) -> None:
        super().__init__(message)
        self.field = field
