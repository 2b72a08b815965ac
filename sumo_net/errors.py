"""The one exception type that the command line turns into a one-line message and exit 2."""

from __future__ import annotations


class InputError(ValueError):
    """Bad user input: a file, a field or a value that is not what was expected.

    The message is one line that names the file (or config key), the field and what was
    expected; ``campus-mod`` prints it to stderr and exits with status 2.
    """
