"""The protocol channel: JSON Lines on two inherited file descriptors.

optbench writes requests on the descriptor named by ``OPTBENCH_PROTOCOL_IN``
(default 3) and reads replies on the one named by ``OPTBENCH_PROTOCOL_OUT``
(default 4); see ``docs/protocol.md`` section 1. Nothing else is ever written
to the channel.
"""

import json
import os
import sys

IN_VAR = "OPTBENCH_PROTOCOL_IN"
OUT_VAR = "OPTBENCH_PROTOCOL_OUT"
DEFAULT_IN = 3
DEFAULT_OUT = 4
MAX_LINE = 64 * 1024 * 1024
"""The longest line, in bytes with its newline, that the protocol allows."""


def encode(message):
    """Return ``message`` as one protocol line (bytes, ending in a newline).

    Floats are written by ``repr`` (shortest round trip), so they cross the
    channel bit for bit; NaN and infinities raise ``ValueError``.
    """
    text = json.dumps(message, allow_nan=False, separators=(",", ":"))
    return text.encode("utf-8") + b"\n"


class ChannelError(Exception):
    """The channel cannot be opened (the plugin was not started by optbench)."""


def _descriptor(var, default):
    raw = os.environ.get(var)
    if raw is None:
        fd = default
    else:
        try:
            fd = int(raw)
        except ValueError:
            raise ChannelError("%s=%r is not a descriptor number" % (var, raw)) from None
    try:
        os.fstat(fd)
    except OSError:
        if raw is None:
            raise ChannelError(
                "descriptor %d is not open and %s is not set: this plugin must be "
                "started by optbench (or by `python -m optbench_plugin.selftest`), "
                "which passes the protocol channel on descriptors 3 and 4" % (fd, var)
            ) from None
        raise ChannelError("%s=%d names a descriptor that is not open" % (var, fd)) from None
    return fd


class Channel:
    """A request/reply channel over two file descriptors.

    ``recv()`` returns the next line (bytes, without the newline) or ``None``
    at end of file; ``send_line(data)`` writes one encoded line and flushes.
    The channel keeps its own duplicate of an output descriptor that is 0, 1
    or 2, so that redirecting stdout to stderr cannot redirect the channel.
    """

    def __init__(self, in_fd, out_fd):
        if out_fd <= 2:
            out_fd = os.dup(out_fd)
        self._in = os.fdopen(in_fd, "rb", closefd=False)
        self._out = os.fdopen(out_fd, "wb", closefd=False)

    @classmethod
    def from_env(cls):
        """Open the channel named by the environment (or 3 and 4 by default).

        Raises ``ChannelError`` with a message for a person when a descriptor
        is not open.
        """
        return cls(_descriptor(IN_VAR, DEFAULT_IN), _descriptor(OUT_VAR, DEFAULT_OUT))

    def recv(self):
        """Return the next line without its newline, or ``None`` at end of file."""
        line = self._in.readline()
        if not line:
            return None
        return line[:-1] if line.endswith(b"\n") else line

    def send_line(self, data):
        """Write one encoded line (bytes ending in a newline) and flush it."""
        self._out.write(data)
        self._out.flush()


def open_or_exit():
    """Open the channel from the environment, or exit with status 2 and a message."""
    try:
        return Channel.from_env()
    except ChannelError as e:
        sys.stderr.write("optbench_plugin: %s\n" % e)
        sys.stderr.flush()
        raise SystemExit(2)
