"""The observer's own error type for bad logs and bad configuration."""

from __future__ import annotations


class ObserverInputError(ValueError):
    """Bad input to the estimator: a log, a field or a config value that is not as expected.

    The message is one line that names the file (or config field), the field and what was
    expected; the command line prints it and exits with status 2.
    """
