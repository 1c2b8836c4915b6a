"""The optimiser role: the ask/tell base class and the session that speaks for it."""

import math
import operator
import platform

from .errors import PluginError
from .packed import pack
from .session import (
    Session,
    call_hook,
    check_box,
    check_in_box,
    field,
    finite_vector,
    is_real,
    resolve_params,
)
from .typed import CONTINUOUS, INTEGER, check_domains, check_form, check_serves
from .util import seed_everything


class Optimizer:
    """Base class of an ask/tell optimiser served over the protocol.

    Set the class attributes ``name``, ``version`` and ``params`` (every
    parameter with its default, ``None`` for "the library decides") and
    override ``start``, ``ask`` and, if the optimiser learns, ``tell`` and
    ``stop``. The base class does the protocol: it assigns the point ids (0, 1,
    ... per run), keeps the outstanding points, checks that a ``tell`` carries
    exactly the ids of the last generation, turns ``null`` values into
    ``float('inf')``, checks every point before sending it (``dim`` finite
    coordinates within the box; anything else becomes an ``error`` of kind
    ``internal``) and turns an exception in these methods into an ``error``
    reply (kind ``library``; raise ``InvalidParams`` for a bad parameter).

    Before each ``start`` it seeds ``random`` (and numpy's global generator if
    numpy is imported) with ``seed32`` and sets ``self.library_seed = seed32``;
    set ``library_seed`` in ``start`` if the library gets another seed.

    An instance is reused: after ``stop`` the next ``start`` must reset every
    piece of state, so that a reused process gives the points of a fresh one.

    Beyond one continuous objective: declare what the optimiser serves in
    ``serves`` (``{"integer": True, "constraints": True, "objectives": 2, ...}``,
    sent in ``hello.capabilities``; optbench refuses a problem that needs more).
    Before each ``start`` the base class sets ``self.domains`` (one domain per
    variable: ``"continuous"``, ``"integer"`` or ``{"categorical": [labels]}``)
    and ``self.form`` (``{"objectives": m, "constraints": k, "noisy": bool}``);
    points must then be integral in every integer or categorical variable the
    optimiser serves. Override ``tell_evaluations`` to read objective vectors
    and constraint values.
    """

    role = "optimizer"
    name = "python-optimizer"
    version = "0.0.0"
    params = {}
    reusable = True
    """Whether ``start`` may come again after ``stop`` (``capabilities.reusable``)."""
    serves = {}
    """What it serves beyond one continuous, noise-free objective: ``integer``,
    ``categorical``, ``constraints``, ``noise`` (bools), ``objectives`` (an int)."""
    domains = None
    """The variables' domains of the current run (set before ``start``)."""
    form = None
    """The problem's form of the current run (set before ``start``)."""
    library_seed = None
    library_seed_at = None
    """Where the library's seed sits in the configuration ``start`` returns (a list of
    keys from the top, e.g. ``["rng"]``), so configurations compare without it."""

    def check(self, params):
        """Raise ``InvalidParams`` (naming the parameter and, for a name, the nearest
        valid one) if the resolved ``params`` cannot run; before any run, without
        changing any state. The default accepts every value (names are checked by the
        base class)."""

    def libraries(self):
        """Versions of every library the results depend on (the runtime included)."""
        return {"python": platform.python_version()}

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Begin a run; return the effective configuration (a JSON-safe dict).

        ``lower``, ``upper`` and ``x0`` are lists of ``dim`` floats, ``seed`` a
        64-bit int, ``seed32`` its non-zero 32-bit fold, ``budget`` the dict
        ``{"evaluations": int or None, "iterations": int or None}`` and
        ``params`` the resolved parameters (every key of ``self.params``).
        The default returns ``params``.
        """
        return dict(params)

    def ask(self, remaining):
        """Return the next generation: a list of points (lists of ``dim`` floats).

        ``remaining`` is the number of evaluations left (``None`` if the budget
        counts only iterations). Return ``[]`` when the optimiser has finished.
        A generation larger than ``remaining`` is never told.
        """
        raise NotImplementedError("%s does not implement ask" % type(self).__name__)

    def tell(self, points, values, failed):
        """Learn the values of the last generation, in the order it was asked.

        ``values`` are floats, ``float('inf')`` where the evaluation gave no
        finite value; ``failed`` is a list of bools, True where the evaluation
        failed (its value is ``inf`` too).
        """

    def tell_evaluations(self, points, objectives, constraints, failed):
        """Learn every value of the last generation, for a problem of more than one
        objective or with constraints (if ``serves`` says so).

        ``objectives`` has one list of ``m`` floats per point, ``constraints`` one list
        of ``k`` floats (``g <= 0`` is feasible); ``float('inf')`` stands for ``null``
        (no finite value: rank it worst, an infinite constraint value as infeasible).
        The default tells the first objectives to ``tell``.
        """
        self.tell(points, [o[0] for o in objectives], failed)

    def stop(self, reason):
        """End the run (``reason``: budget, iterations, optimizer, cancelled)."""


_FLOAT = frozenset([float])


def _is_count(value):
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def _is_list(value):
    return isinstance(value, list)


def _ids_text(ids, limit=8):
    """A short text for a list of ids (the first ``limit`` of them)."""
    if not isinstance(ids, list):
        return repr(ids)
    shown = ", ".join(map(repr, ids[:limit]))
    return "[%s%s]" % (shown, ", ..." if len(ids) > limit else "")


class OptimizerSession(Session):
    """The protocol state of one optimiser process: the current run, its ids."""

    role = "optimizer"

    def __init__(self, plugin):
        super().__init__(plugin)
        self.handlers.update(
            start=self.start, ask=self.ask, tell=self.tell, stop=self.stop, check=self.check
        )
        self.active = False
        self.box = None
        self.next_id = 0
        self.outstanding_ids = []
        self.outstanding_points = []
        self.integral = []

    def check(self, message):
        """Reply ``checked`` if the parameters are valid (the plugin's ``check``), else an
        ``error`` of kind ``invalid_params``; no state changes."""
        given = message.get("params") or {}
        if not isinstance(given, dict):
            raise PluginError("check: field 'params' must be an object, got %r" % (given,))
        params = resolve_params(self.plugin.params, given)
        call_hook("check", self.plugin.check, params)
        return {"type": "checked"}

    def start(self, message):
        """Reply ``started`` with the plugin's effective configuration."""
        dim = field(message, "dim", lambda v: _is_count(v) and v >= 1, "an integer >= 1")
        lower = finite_vector(field(message, "lower", _is_list, "a list"), dim, "lower")
        upper = finite_vector(field(message, "upper", _is_list, "a list"), dim, "upper")
        check_box(lower, upper, "start")
        x0 = finite_vector(field(message, "x0", _is_list, "a list"), dim, "x0")
        check_in_box(x0, lower, upper, "x0")
        seed = field(message, "seed", _is_count, "an integer >= 0")
        seed32 = field(message, "seed32", lambda v: _is_count(v) and 1 <= v < 2**32, "in 1..2^32-1")
        budget = message.get("budget") or {}
        if not isinstance(budget, dict):
            raise PluginError("start: field 'budget' must be an object, got %r" % (budget,))
        budget = {"evaluations": budget.get("evaluations"), "iterations": budget.get("iterations")}
        given = message.get("params") or {}
        if not isinstance(given, dict):
            raise PluginError("start: field 'params' must be an object, got %r" % (given,))
        params = resolve_params(self.plugin.params, given)

        domains = check_domains(message.get("domains"), dim, lower, upper, "start")
        form = check_form(message.get("form"), "start")
        if self.active:  # a start without a stop: end the old run first
            self._end("cancelled")
        served = check_serves(self.plugin.serves)
        self.integral = [
            j
            for j, d in enumerate(domains)
            if d != CONTINUOUS and served.get("integer" if d == INTEGER else "categorical")
        ]
        self.plugin.domains, self.plugin.form = domains, form
        self.box = (dim, lower, upper)
        self.next_id = 0
        self.outstanding_ids, self.outstanding_points = [], []
        seed_everything(seed32, import_numpy=False)
        self.plugin.library_seed = seed32
        config = call_hook(
            "start", self.plugin.start, dim, list(lower), list(upper), x0, seed, seed32, budget, params
        )
        if not isinstance(config, dict):
            raise PluginError("start returned %r, not a dict (the effective config)" % (config,))
        library_seed = self.plugin.library_seed
        if library_seed is not None and not _is_count(library_seed):
            raise PluginError("library_seed is %r, not an integer >= 0 or None" % (library_seed,))
        self.active = True
        reply = {"type": "started", "config": config, "library_seed": library_seed}
        if self.plugin.library_seed_at is not None:
            reply["library_seed_at"] = list(self.plugin.library_seed_at)
        return reply

    def _require_run(self, kind):
        if not self.active:
            raise PluginError("%s outside a run (no successful start, or after stop)" % kind)

    def ask(self, message):
        """Reply ``points``: the plugin's next generation, with fresh ids."""
        self._require_run("ask")
        if self.outstanding_ids:
            raise PluginError(
                "ask while the %d points of the last generation are not told"
                % len(self.outstanding_ids)
            )
        return self._generation(message.get("remaining"), "ask")

    def _generation(self, remaining, kind):
        """Ask the plugin for a generation; the ``points`` reply, packed if taken."""
        if remaining is not None and not _is_count(remaining):
            raise PluginError(
                "%s: field 'remaining' must be an integer >= 0, got %r" % (kind, remaining)
            )
        generation = call_hook("ask", self.plugin.ask, remaining)
        try:
            generation = list(generation)
        except TypeError:
            raise PluginError("ask returned %r, not a list of points" % (generation,)) from None
        points = self._checked(generation)
        ids = list(range(self.next_id, self.next_id + len(points)))
        self.next_id += len(points)
        self.outstanding_ids, self.outstanding_points = ids, points
        if "packed" in self.taken:
            return {"type": "points", "ids": ids, "packed": pack([c for p in points for c in p])}
        return {"type": "points", "ids": ids, "points": points}

    def _checked(self, generation):
        """The points as lists of ``dim`` finite floats in the box, integral in the
        integer and categorical variables the plugin serves, or PluginError."""
        points = self._in_box(generation)
        for i, p in enumerate(points):
            for j in self.integral:
                if p[j] != math.floor(p[j]):
                    raise PluginError(
                        "ask: point %d coordinate %d = %r is not integral (variable %d is %s)"
                        % (i, j, p[j], j, "integer" if self.plugin.domains[j] == INTEGER else "categorical")
                    )
        return points

    def _in_box(self, generation):
        """The points as lists of ``dim`` finite floats in the box, or PluginError."""
        dim, lower, upper = self.box
        # The common case, lists of plain floats inside the box, checked at C speed;
        # anything else point by point (numpy rows, ints, and the error messages).
        if all(type(p) is list and len(p) == dim for p in generation):
            flat = [c for p in generation for c in p]
            n = len(generation)
            if (
                set(map(type, flat)) <= _FLOAT
                and all(map(math.isfinite, flat))
                and all(map(operator.le, lower * n, flat))
                and all(map(operator.le, flat, upper * n))
            ):
                return [p[:] for p in generation]
        points = []
        for i, p in enumerate(generation):
            what = "ask: point %d" % i
            point = finite_vector(p, dim, what)
            check_in_box(point, lower, upper, what)
            points.append(point)
        return points

    def tell(self, message):
        """Pass the values of the last generation to the plugin; reply ``ok``.

        With ``tell_ask`` taken, a ``tell`` that carries ``ask`` is answered by
        the next generation's ``points`` instead.
        """
        self._require_run("tell")
        ids = message.get("ids")
        if ids != self.outstanding_ids or not self.outstanding_ids:
            raise PluginError(
                "tell ids %s are not the ids of the last generation %s"
                % (_ids_text(ids), _ids_text(self.outstanding_ids))
            )
        ask = message.get("ask")
        if ask is not None and ("tell_ask" not in self.taken or not isinstance(ask, dict)):
            raise PluginError("tell: field 'ask' %r, but tell_ask was not offered" % (ask,))
        if "packed_values" in message and "packed" in self.taken:
            raw = self.unpack(message, "packed_values", "tell: packed_values")
        else:
            raw = message.get("values")
        if not isinstance(raw, list) or len(raw) != len(ids):
            raise PluginError("tell: expected %d values, got %r" % (len(ids), raw))
        values = []
        for v in raw:
            if type(v) is float:
                values.append(v if math.isfinite(v) else math.inf)
                continue
            if v is not None and not is_real(v):
                raise PluginError("tell: value %r is not a number or null" % (v,))
            values.append(float(v) if v is not None and math.isfinite(v) else math.inf)
        failed_ids = message.get("failed") or []
        if not isinstance(failed_ids, list) or not set(failed_ids) <= set(ids):
            raise PluginError("tell: 'failed' %r is not a list of the told ids" % (failed_ids,))
        failed_set = set(failed_ids)
        failed = [i in failed_set for i in ids]
        rows = self._rows(message, len(ids))
        points = self.outstanding_points
        self.outstanding_ids, self.outstanding_points = [], []
        if rows is None:
            call_hook("tell", self.plugin.tell, points, values, failed)
        else:
            objectives, constraints = rows
            if objectives is None:
                objectives = [[v] for v in values]
            call_hook("tell", self.plugin.tell_evaluations, points, objectives, constraints, failed)
        if ask is not None:
            return self._generation(ask.get("remaining"), "tell: ask")
        return {"type": "ok"}

    def _rows(self, message, n):
        """The objective rows (None when the form has one objective) and constraint rows
        of a ``tell`` of ``n`` ids, or None when it carries neither (a one-objective
        tell)."""
        has = [name for name in ("objectives", "constraints") if name in message or "packed_" + name in message]
        if not has:
            return None
        # The widths are the start's form, or (a caller that announced none) the rows'.
        form = self.plugin.form or {}
        m = form.get("objectives", 1) if form.get("objectives", 1) > 1 else None
        k = form.get("constraints") or None
        objectives = self._matrix(message, "objectives", n, m) if "objectives" in has else None
        if "constraints" in has:
            constraints = self._matrix(message, "constraints", n, k)
        else:
            constraints = [[] for _ in range(n)]
        return objectives, constraints

    def _matrix(self, message, name, n, width):
        """``n`` rows of ``width`` floats (``inf`` for ``null``) of field ``name`` or
        ``packed_<name>``; ``width`` None: that of the rows themselves."""
        what = "tell: " + name
        if "packed_" + name in message and "packed" in self.taken:
            flat = self.unpack(message, "packed_" + name, "tell: packed_" + name)
            if width is None:
                width = len(flat) // n if n else 0
            if len(flat) != n * width:
                raise PluginError("%s: %d numbers for %d ids x %d" % (what, len(flat), n, width))
            rows = [flat[i * width : (i + 1) * width] for i in range(n)]
        else:
            rows = message.get(name)
            if not isinstance(rows, list) or len(rows) != n:
                raise PluginError("%s: expected %d rows, got %r" % (what, n, rows))
            if width is None:
                width = len(rows[0]) if rows and isinstance(rows[0], list) else 0
        out = []
        for i, row in enumerate(rows):
            if not isinstance(row, list) or len(row) != width:
                raise PluginError("%s: row %d is %r, not %d numbers" % (what, i, row, width))
            cells = []
            for v in row:
                if v is not None and not is_real(v):
                    raise PluginError("%s: %r is not a number or null" % (what, v))
                cells.append(float(v) if v is not None and math.isfinite(v) else math.inf)
            out.append(cells)
        return out

    def stop(self, message):
        """End the run (if one is active); reply ``stopped``."""
        if self.active:
            self._end(str(message.get("reason", "cancelled")))
        return {"type": "stopped"}

    def _end(self, reason):
        self.active = False
        self.outstanding_ids, self.outstanding_points = [], []
        call_hook("stop", self.plugin.stop, reason)

