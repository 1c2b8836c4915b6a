"""The problem role: the Problem base class, ``function_problem`` and their session."""

import math
import platform
import random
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
from .typed import SINGLE, check_domains, check_form


class Problem:
    """Base class of a problem served over the protocol (role ``problem``).

    Set ``name``, ``version`` and ``params`` (defaults) and override
    ``define`` and ``evaluate`` (or ``evaluate_batch``), and ``quality`` if
    ``define`` announces quality measures. A problem has no per-run state:
    optbench may send ``define`` again at any time and evaluates one batch at a
    time, so ``evaluate`` must be a pure function of the point.

    Beyond one continuous objective: ``define`` may return ``domains`` (one
    per variable: ``"continuous"``, ``"integer"``, ``{"categorical": [labels]}``)
    and ``form`` (``{"objectives": m, "constraints": k, "noisy": bool}``).
    ``evaluate`` of a problem of another form returns a dict: ``objectives``
    (``m`` floats, or one number when ``m`` is 1), ``constraints`` (``k``
    floats, ``g <= 0`` feasible) and, when noisy, ``noise_free`` (the
    objectives without noise, shaped as ``objectives``). A noisy problem draws
    its noise only from ``self.rng``, a ``random.Random`` the base class seeds
    from the request's ``noise_seed`` before each batch.
    """

    role = "problem"
    name = "python-problem"
    version = "0.0.0"
    params = {}
    reusable = True
    """Whether the process may serve several runs (``capabilities.reusable``)."""
    rng = None
    """A noisy problem's noise generator for the current batch (seeded by the base class)."""

    def libraries(self):
        """Versions of every library the values depend on (the runtime included)."""
        return {"python": platform.python_version()}

    def define(self, params):
        """Return the instance for the resolved ``params``, a dict with the keys

        ``id`` (str), ``dim`` (int), ``lower`` and ``upper`` (lists of ``dim``
        floats) and optionally ``optimum`` (float), ``optimum_location`` (a
        point), ``quality`` (the names of the measures ``quality`` returns),
        ``domains`` and ``form`` (see the class).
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
        self.form = dict(SINGLE)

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
        domains = check_domains(d.get("domains"), dim, lower, upper, "define")
        form = check_form(d.get("form"), "define")
        self.dim, self.quality_names, self.form = dim, names, form
        typed = {}
        if any(x != "continuous" for x in domains):
            typed["domains"] = domains
        if form != SINGLE:
            typed["form"] = form
        return {
            **typed,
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
        if self.form["noisy"]:
            seed = message.get("noise_seed")
            if not (isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0):
                raise PluginError("evaluate: field 'noise_seed' must be an integer >= 0, got %r" % (seed,))
            self.plugin.rng = random.Random(seed)
        results = call_hook("evaluate", self.plugin.evaluate_batch, points)
        try:
            results = list(results)
        except TypeError:
            raise PluginError("evaluate_batch returned %r, not a list" % (results,)) from None
        if len(results) != len(points):
            raise PluginError(
                "evaluate_batch returned %d values for %d points" % (len(results), len(points))
            )
        if self.form != SINGLE:
            return self._typed_reply(message, points, results)
        values, failed = [], []
        for i, r in enumerate(results):
            if r is None:
                failed.append(i)
            elif not is_real(r):
                raise PluginError("evaluate: value %d is %r, not a number" % (i, r))
            values.append(_optional_number(r))
        return self._reply(message, points, values, failed, {})

    def _typed_reply(self, message, points, results):
        """The ``values`` reply of a problem of another form: the first objectives in
        ``values``, and the rows its form needs."""
        m, k, noisy = self.form["objectives"], self.form["constraints"], self.form["noisy"]
        shapes = [("objectives", m), ("constraints", k)] + ([("noise_free", m)] if noisy else [])
        rows = {name: [] for name, _ in shapes}
        failed = []
        for i, r in enumerate(results):
            if r is None:
                failed.append(i)
                r = {}
            elif not isinstance(r, dict) or not set(r) <= set(rows):
                raise PluginError(
                    "evaluate: value %d is %r, not a dict of %s" % (i, r, ", ".join(rows))
                )
            for name, width in shapes:
                rows[name].append(self._row(r, name, width, i, failed))
        values = [row[0] for row in rows["objectives"]]
        vectors = {}
        for name, width in shapes:
            if name == "objectives" and m == 1 or width == 0:
                continue
            if "packed" in self.taken:
                flat = [math.nan if v is None else v for row in rows[name] for v in row]
                vectors["packed_" + name] = pack(flat)
            else:
                vectors[name] = rows[name]
        return self._reply(message, points, values, failed, vectors)

    @staticmethod
    def _row(result, name, width, i, failed):
        """``width`` numbers (None for non-finite) of ``result[name]``; all None for a
        failed point."""
        if i in failed:
            return [None] * width
        if name not in result:
            if width == 0:
                return []
            raise PluginError("evaluate: value %d has no %r" % (i, name))
        row = result[name]
        if is_real(row) and width == 1 and name != "constraints":
            row = [row]
        if not isinstance(row, (list, tuple)) or len(row) != width or not all(map(is_real, row)):
            raise PluginError(
                "evaluate: value %d: %s is %r, not %d numbers" % (i, name, row, width)
            )
        return [_optional_number(v) for v in row]

    def _reply(self, message, points, values, failed, vectors):
        """The ``values`` reply: values (packed if taken), failed, ``vectors``, quality."""
        if "packed" in self.taken:
            packed = pack([math.nan if v is None else v for v in values])
            reply = {"type": "values", "packed": packed, "failed": failed}
        else:
            reply = {"type": "values", "values": values, "failed": failed}
        reply.update(vectors)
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
