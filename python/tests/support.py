"""Shared helpers of the tests: drive a session in-process, run the self-test."""

import contextlib
import io
import json
import os
import sys

from optbench_plugin import selftest
from optbench_plugin.optimizer import OptimizerSession
from optbench_plugin.problem import ProblemSession

HERE = os.path.dirname(os.path.abspath(__file__))
SEED = 11400714819323198485
HELLO = {"type": "hello", "protocol": [1, 1], "framework": "tests", "role": "optimizer"}


def start_message(dim=3, seed=SEED, params=None, lower=-5.0, upper=5.0, budget=1000):
    """A ``start`` request in the box ``[lower, upper]^dim`` with x0 at the centre."""
    return {
        "type": "start",
        "run": "tests/%d" % seed,
        "dim": dim,
        "lower": [lower] * dim,
        "upper": [upper] * dim,
        "x0": [(lower + upper) / 2] * dim,
        "seed": seed,
        "seed32": selftest.fold32(seed),
        "budget": {"evaluations": budget, "iterations": None},
        "params": params or {},
    }


class Driver:
    """Speaks to a plugin instance through its session, one request at a time."""

    def __init__(self, plugin):
        kind = OptimizerSession if plugin.role == "optimizer" else ProblemSession
        self.session = kind(plugin)

    def request(self, message):
        """Send a dict (or a raw line) and return the decoded reply."""
        line = message if isinstance(message, (bytes, str)) else json.dumps(message)
        with contextlib.redirect_stderr(io.StringIO()):
            data = self.session.respond(line)
        assert data.endswith(b"\n") and data.count(b"\n") == 1, data
        return json.loads(data)

    def run(self, start, evaluations, f=lambda x: sum(v * v for v in x)):
        """Start, then ask/tell until ``evaluations`` or ``[]``; return the points."""
        reply = self.request(start)
        assert reply["type"] == "started", reply
        points = []
        while len(points) < evaluations:
            reply = self.request({"type": "ask", "remaining": evaluations - len(points)})
            assert reply["type"] == "points", reply
            if not reply["points"] or len(points) + len(reply["points"]) > evaluations:
                break
            points += reply["points"]
            told = self.request({"type": "tell", "ids": reply["ids"],
                                 "values": [f(x) for x in reply["points"]], "failed": []})
            assert told["type"] == "ok", told
        assert self.request({"type": "stop", "reason": "budget"}) == {"type": "stopped"}
        return points


def selftest_main(*argv):
    """Run the self-test in-process; return (exit status, its output)."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = selftest.main(list(argv))
    return status, out.getvalue()


def importable(name):
    """True if the module ``name`` imports."""
    try:
        __import__(name)
    except ImportError:
        return False
    return True


def python_path():
    """The environment for a child Python that must import optbench_plugin from here."""
    root = os.path.dirname(HERE)
    return dict(os.environ, PYTHONPATH=os.pathsep.join(
        p for p in (root, os.environ.get("PYTHONPATH")) if p))


PYTHON = sys.executable
