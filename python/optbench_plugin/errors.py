"""Exceptions that become ``error`` replies of a given kind (protocol section 5)."""


class PluginError(Exception):
    """An error with a protocol ``kind``; the serve loop replies ``error`` with it.

    Any other ``Exception`` raised by plugin code is replied as kind
    ``library``; a reply that the base classes find malformed, as ``internal``.
    """

    kind = "internal"

    def __init__(self, message, kind=None):
        super().__init__(message)
        if kind is not None:
            self.kind = kind


class InvalidParams(PluginError):
    """Raise from ``start`` or ``define`` when a parameter has a bad value."""

    kind = "invalid_params"


class Unsupported(PluginError):
    """Raise when the plugin cannot handle a dimension, a bound or a request."""

    kind = "unsupported"


def one_line(text, limit=1000):
    """Collapse ``text`` to one line of at most ``limit`` characters."""
    line = " ".join(str(text).split())
    return line if len(line) <= limit else line[: limit - 3] + "..."
