"""The problem role: the Problem base class, ``function_problem`` and their session."""

import math
import platform
import sys
import traceback

from .errors import PluginError
from .packed import pack
from .session import (
    Session,
    call_hook,
    check_box,
    check_in_box,
    finite_vector,
    is_real,
    resolve_params,
)


class Problem:
    """Base class of a problem served over the protocol (role ``problem``).

    Set ``name``, ``version`` and ``params`` (defaults) and override
    ``define`` and ``evaluate`` (or ``evaluate_batch``), and ``quality`` if
    ``define`` announces quality measures. A problem has no per-run state:
    optbench may send ``define`` again at any time and evaluates one batch at a
    time, so ``evaluate`` must be a pure function of the point.
    """

    role = "problem"
    name = "python-problem"
    version = "0.0.0"
    params = {}
    reusable = True
    """Whether the process may serve several runs (``capabilities.reusable``)."""

    def libraries(self):
        """Versions of every library the values depend on (the runtime included)."""
        return {"python": platform.python_version()}

    def define(self, params):
        """Return the instance for the resolved ``params``, a dict with the keys

        ``id`` (str), ``dim`` (int), ``lower`` and ``upper`` (lists of ``dim``
        floats) and optionally ``optimum`` (float), ``optimum_location`` (a
        point) and ``quality`` (the names of the measures ``quality`` returns).
        """
        raise NotImplementedError("%s does not implement define" % type(self).__name__)

    def evaluate(self, x):
        """Return the value at ``x`` (a list of floats); NaN or an infinity is
        sent as ``null``, an exception marks the point as failed."""
        raise NotImplementedError("%s does not implement evaluate" % type(self).__name__)

    def evaluate_batch(self, points):
        """Return one value per point; ``None`` marks a failed evaluation.

        The default calls ``evaluate`` on each point and turns an exception
        into ``None`` (its traceback goes to stderr). Override it to evaluate a
        batch at once; an exception raised here fails the whole request.
        """
        values = []
        for x in points:
            try:
                values.append(self.evaluate(x))
            except Exception:
                traceback.print_exc(file=sys.stderr)
                values.append(None)
        return values

    def quality(self, x):
        """Return ``{name: float}`` for the measures ``define`` announced."""
        return {}


class _FunctionProblem(Problem):
    """A Problem made of a Python function; see ``function_problem``."""

    def __init__(self, f, definition, quality, name, version):
        self._f = f
        self._definition = definition
        self._quality = quality
        self.name = name
        self.version = version

    def define(self, params):
        """The fixed definition given to ``function_problem``."""
        return dict(self._definition)

    def evaluate(self, x):
        """``f(x)``."""
        return self._f(x)

    def quality(self, x):
        """Every measure given to ``function_problem`` at ``x``."""
        return {name: measure(x) for name, measure in self._quality.items()}


def _vector(value, dim):
    if is_real(value):
        return [float(value)] * dim
    return [float(v) for v in value]


def function_problem(
    f,
    dim,
    lower,
    upper,
    optimum=None,
    optimum_location=None,
    id=None,
    quality=None,
    name=None,
    version="0.1.0",
):
    """Turn ``f(x) -> float`` (``x`` a list of ``dim`` floats) into a Problem.

    ``lower`` and ``upper`` are numbers (the same for every coordinate) or
    lists; ``quality`` maps a measure's name to a function of the point.
    ``id`` defaults to ``py-`` and the function's name.
    """
    quality = dict(quality or {})
    fname = getattr(f, "__name__", "function")
    definition = {
        "id": id or "py-" + fname,
        "dim": dim,
        "lower": _vector(lower, dim),
        "upper": _vector(upper, dim),
        "optimum": optimum,
        "optimum_location": None if optimum_location is None else _vector(optimum_location, dim),
        "quality": sorted(quality),
    }
    return _FunctionProblem(f, definition, quality, name or fname, version)


def _optional_number(value):
    return float(value) if is_real(value) and math.isfinite(value) else None


class ProblemSession(Session):
    """The protocol state of a problem process: the last definition."""

    role = "problem"
    features = ("packed",)

    def __init__(self, plugin):
        super().__init__(plugin)
        self.handlers.update(define=self.define, evaluate=self.evaluate)
        self.dim = None
        self.quality_names = []

    def define(self, message):
        """Reply ``defined`` with the checked definition."""
        given = message.get("params") or {}
        if not isinstance(given, dict):
            raise PluginError("define: field 'params' must be an object, got %r" % (given,))
        params = resolve_params(self.plugin.params, given)
        self.dim = None
        d = call_hook("define", self.plugin.define, params)
        if not isinstance(d, dict):
            raise PluginError("define returned %r, not a dict" % (d,))
        pid, dim = d.get("id"), d.get("dim")
        if not isinstance(pid, str) or not pid:
            raise PluginError("define: id %r is not a non-empty string" % (pid,))
        if not isinstance(dim, int) or isinstance(dim, bool) or dim < 1:
            raise PluginError("define: dim %r is not an integer >= 1" % (dim,))
        lower = finite_vector(d.get("lower"), dim, "define: lower")
        upper = finite_vector(d.get("upper"), dim, "define: upper")
        check_box(lower, upper, "define")
        optimum = d.get("optimum")
        if optimum is not None and not (is_real(optimum) and math.isfinite(optimum)):
            raise PluginError("define: optimum %r is not a finite number or None" % (optimum,))
        location = d.get("optimum_location")
        if location is not None:
            location = finite_vector(location, dim, "define: optimum_location")
            check_in_box(location, lower, upper, "define: optimum_location")
        names = list(d.get("quality") or [])
        if not all(isinstance(n, str) for n in names) or len(set(names)) != len(names):
            raise PluginError("define: quality %r is not a list of distinct names" % (names,))
        self.dim, self.quality_names = dim, names
        return {
            "type": "defined",
            "id": pid,
            "dim": dim,
            "lower": lower,
            "upper": upper,
            "optimum": None if optimum is None else float(optimum),
            "optimum_location": location,
            "quality": names,
        }

    def evaluate(self, message):
        """Reply ``values`` (and ``quality`` if asked) for a batch of points."""
        if self.dim is None:
            raise PluginError("evaluate before a successful define")
        if "packed_points" in message and "packed" in self.taken:
            flat = self.unpack(message, "packed_points", "evaluate: packed_points")
            if len(flat) % self.dim:
                raise PluginError(
                    "evaluate: packed_points holds %d numbers, not points of %d"
                    % (len(flat), self.dim)
                )
            raw = [flat[i : i + self.dim] for i in range(0, len(flat), self.dim)]
        else:
            raw = message.get("points")
        if not isinstance(raw, list):
            raise PluginError("evaluate: field 'points' must be a list, got %r" % (raw,))
        points = [finite_vector(p, self.dim, "evaluate: point %d" % i) for i, p in enumerate(raw)]
        results = call_hook("evaluate", self.plugin.evaluate_batch, points)
        try:
            results = list(results)
        except TypeError:
            raise PluginError("evaluate_batch returned %r, not a list" % (results,)) from None
        if len(results) != len(points):
            raise PluginError(
                "evaluate_batch returned %d values for %d points" % (len(results), len(points))
            )
        values, failed = [], []
        for i, r in enumerate(results):
            if r is None:
                failed.append(i)
            elif not is_real(r):
                raise PluginError("evaluate: value %d is %r, not a number" % (i, r))
            values.append(_optional_number(r))
        if "packed" in self.taken:
            packed = pack([math.nan if v is None else v for v in values])
            reply = {"type": "values", "packed": packed, "failed": failed}
        else:
            reply = {"type": "values", "values": values, "failed": failed}
        if message.get("quality"):
            failed_set = set(failed)
            reply["quality"] = [
                dict.fromkeys(self.quality_names) if i in failed_set else self._quality(x)
                for i, x in enumerate(points)
            ]
        return reply

    def _quality(self, x):
        measures = call_hook("quality", self.plugin.quality, x)
        if not isinstance(measures, dict) or not set(measures) <= set(self.quality_names):
            raise PluginError(
                "quality returned %r; the announced measures are %r" % (measures, self.quality_names)
            )
        return {n: _optional_number(measures.get(n)) for n in self.quality_names}
