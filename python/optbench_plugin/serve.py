"""The serve loop: read a request, write its reply, until end of file."""

import os
import sys

from .channel import open_or_exit
from .optimizer import OptimizerSession
from .problem import ProblemSession

_SESSIONS = {"optimizer": OptimizerSession, "problem": ProblemSession}


def _stdout_to_stderr():
    """Point descriptor 1 at stderr, so that prints (even from C) cannot mix with replies."""
    sys.stdout.flush()
    os.dup2(2, 1)


def serve(plugin, channel=None):
    """Answer requests for ``plugin`` (an Optimizer or a Problem) until end of file.

    Without ``channel`` it opens the channel from the environment (exiting
    with a message if optbench did not pass one) and sends stdout to stderr
    first. Returns 0 at end of file.
    """
    session = _SESSIONS[plugin.role](plugin)
    if channel is None:
        channel = open_or_exit()
        _stdout_to_stderr()
    while True:
        line = channel.recv()
        if line is None:
            return 0
        channel.send_line(session.respond(line))


def main(plugin):
    """Serve ``plugin`` and end the process with the status of ``serve``.

    The process ends with ``os._exit`` after flushing stdout and stderr:
    interpreter shutdown would wait for non-daemon threads that libraries
    leave behind (nevergrad's recast optimisers) and could miss the stop
    deadline.
    """
    status = serve(plugin)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)
