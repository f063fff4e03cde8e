"""User-facing errors.

A :class:`VlnclError` is an *expected* mistake (a missing file, a bad id, an
unknown name). The CLI prints its message on one line and exits non-zero,
without a traceback. Anything else is a bug and keeps its traceback.
"""


class VlnclError(Exception):
    """An expected, user-facing error. The message names the file, field and what was expected."""

    exit_code = 2


class DependencyNotInstalled(VlnclError):
    """An optional dependency is missing; the message says what to install."""
