"""Any pymoo algorithm as an optbench optimiser, over pymoo's ask-and-tell interface.

``python -m optbench_plugin.adapters.pymoo`` (``pip install './python[pymoo]'``).

Parameters:

- ``algorithm`` ("NSGA2"): a name of ``ALGORITHMS`` (pymoo's class name: NSGA2,
  SMSEMOA, NSGA3, UNSGA3, MOEAD, AGEMOEA, SPEA2, RVEA, CTAEA, GDE3, ... for one or
  more objectives; GA, DE, CMAES, PSO, ES, SRES, ISRES, G3PCX, NelderMead,
  PatternSearch, ... for one).
- ``pop_size`` (None: the algorithm's default).
- ``n_partitions`` (12): for the algorithms that take reference directions
  (NSGA3, UNSGA3, MOEAD, RVEA, CTAEA), ``get_reference_directions("das-dennis", m,
  n_partitions=...)`` for the problem's m objectives.
- ``termination`` ("budget"): "budget" sets pymoo's ``('n_evals', budget)`` (as
  ``minimize(problem, algorithm, ('n_evals', budget), seed=...)`` does; optbench's
  budget ends the run first), "default" pymoo's default termination of the
  algorithm (tolerances), which ends the run with ``points: []`` when it fires.
- ``options`` ({}): more keyword arguments of the algorithm's constructor (plain
  JSON values: ``{"n_offsprings": 10, "eliminate_duplicates": false}``), checked
  against the constructors' signatures; not those the adapter sets.

The run is pymoo's own loop, stepped from outside: ``algorithm.setup(problem,
termination=..., seed=seed32, verbose=False)``, then for each generation
``pop = algorithm.ask()``, the points sent, their values written by
``algorithm.evaluator.eval(problem, pop)`` (the told F and G, so the evaluation
counter and every attribute pymoo derives, CV and feasibility, are pymoo's) and
``algorithm.tell(infills=pop)``. pymoo 0.6 draws from ``algorithm.random_state``
(``numpy.random.default_rng(seed32)``); numpy's global generator and ``random`` are
seeded with ``seed32`` too. An algorithm outside the infill scheme (``ask()`` gives
None) is advanced by ``tell()`` until it asks.

The problem is ``Problem(n_var=d, n_obj=m, n_ieq_constr=k, xl=lower, xu=upper)``:
several objectives (``F``) and inequality constraints (``G``, ``g <= 0`` feasible),
handled as the algorithm handles them (pymoo's feasibility-first comparisons, by the
constraint violation ``CV``). A value optbench sends as ``null`` is ``inf`` (in F or
G).

Integer variables (``serves = {"integer": True}``): pymoo's recommendation for
discrete variables is rounding as a repair (``RoundingRepair``); the adapter gives
an algorithm that has a repair (every ``GeneticAlgorithm``: NSGA2, SMSEMOA, GA, DE,
NSGA3, ...) ``IntegerRounding``, which rounds the integer coordinates only, so
mixed problems keep their continuous ones; it runs on the initial sample and on
every offspring, before duplicates are eliminated. Other algorithms (CMAES, PSO,
NelderMead, ...) have their points rounded after ``ask`` and written back into the
population, so the algorithm is told the value of the point it holds. Every point is
clipped into the box the same way. Categorical variables are not served.

The effective configuration names the algorithm and its class, every constructor
argument given, the algorithm's attributes after construction (operators with their
parameters: ``mating.crossover.eta``, ``survival``, ``pop_size``, ...), the seed, the
termination and the problem's shape.
"""

import copy
import importlib
import inspect
import random

import numpy
import pymoo
from pymoo.core.individual import Individual
from pymoo.core.population import Population
from pymoo.core.problem import Problem
from pymoo.core.repair import Repair
from pymoo.core.variable import Variable

from .. import __version__, main
from ..errors import InvalidParams, Unsupported
from ..optimizer import Optimizer
from ..session import did_you_mean
from ..util import choice, integer, json_safe, keyword_options

_MOO = "pymoo.algorithms.moo."
_SOO = "pymoo.algorithms.soo.nonconvex."
ALGORITHMS = {
    # several objectives (one too)
    "NSGA2": _MOO + "nsga2", "NSGA3": _MOO + "nsga3", "UNSGA3": _MOO + "unsga3",
    "SMSEMOA": _MOO + "sms", "MOEAD": _MOO + "moead", "AGEMOEA": _MOO + "age",
    "AGEMOEA2": _MOO + "age2", "SPEA2": _MOO + "spea2", "RVEA": _MOO + "rvea",
    "CTAEA": _MOO + "ctaea", "GDE3": _MOO + "gde3", "NSDE": _MOO + "nsde",
    "NSDER": _MOO + "nsder", "CMOPSO": _MOO + "cmopso",
    # one objective
    "GA": _SOO + "ga", "DE": _SOO + "de", "CMAES": _SOO + "cmaes", "BIPOPCMAES": _SOO + "cmaes",
    "PSO": _SOO + "pso", "ES": _SOO + "es", "SRES": _SOO + "sres", "ISRES": _SOO + "isres",
    "G3PCX": _SOO + "g3pcx", "NelderMead": _SOO + "nelder", "PatternSearch": _SOO + "pattern",
    "NRBO": _SOO + "nrbo", "RandomSearch": _SOO + "random_search",
}
"""The algorithms by pymoo class name, with their module. Not here: MOPSO_CD (it
evaluates in ``setup``, outside ask-and-tell), DNSGA2 and KGB (dynamic problems)."""

ONLY_MULTI = ("MOEAD", "RVEA")
"""Algorithms that need at least two objectives (their reference directions)."""

SET_BY_ADAPTER = ("seed", "termination", "repair", "ref_dirs", "pop_size", "verbose", "output",
                  "display", "callback", "evaluator", "save_history", "archive")
"""Constructor arguments ``options`` may not give: the adapter sets them (or they
would print, keep history or change who evaluates)."""

MAX_OBJECTIVES = 16
"""The most objectives the adapter announces (NSGA3, MOEAD and the other
many-objective algorithms take any number; a one-objective algorithm refuses m >= 2
at start)."""

_NOT_CONFIG = frozenset([
    "problem", "pop", "off", "opt", "history", "random_state", "evaluator", "display",
    "output", "callback", "start_time", "data", "is_initialized", "n_iter", "archive",
    "termination", "seed", "verbose", "save_history", "x0", "es", "next_X", "norm",
])
"""Attributes of an algorithm that are run state, not configuration."""


def _class(name):
    """The pymoo class of an algorithm name (an unknown one named with the nearest)."""
    if not isinstance(name, str) or name not in ALGORITHMS:
        raise InvalidParams(
            "unknown pymoo algorithm %r%s; allowed: %s"
            % (name, did_you_mean(name, sorted(ALGORITHMS)), ", ".join(sorted(ALGORITHMS)))
        )
    return getattr(importlib.import_module(ALGORITHMS[name]), name)


def _multi_objective(cls):
    return cls.__module__.startswith(_MOO)


def _constructor_names(cls):
    """Every keyword a constructor of ``cls`` or its bases names."""
    names = set()
    for klass in cls.__mro__:
        init = klass.__dict__.get("__init__")
        if init is None:
            continue
        for p in inspect.signature(init).parameters.values():
            if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY) and p.name != "self":
                names.add(p.name)
    return names


def _takes_ref_dirs(cls):
    return "ref_dirs" in inspect.signature(cls.__init__).parameters


class IntegerRounding(Repair):
    """pymoo's ``RoundingRepair`` on the integer coordinates only (the others are kept),
    within the bounds."""

    def __init__(self, indices, **kwargs):
        super().__init__(**kwargs)
        self.indices = list(indices)

    def _do(self, problem, X, **kwargs):
        X = numpy.array(X, dtype=float)
        X[:, self.indices] = numpy.clip(
            numpy.round(X[:, self.indices]), problem.xl[self.indices], problem.xu[self.indices]
        )
        return X


class ToldProblem(Problem):
    """The run's problem as pymoo sees it: its values are those optbench told, set by
    ``told`` before the evaluator asks for them (never computed here)."""

    def __init__(self, lower, upper, objectives, constraints):
        super().__init__(n_var=len(lower), n_obj=objectives, n_ieq_constr=constraints,
                         xl=numpy.array(lower, dtype=float), xu=numpy.array(upper, dtype=float))
        self.values = None

    def told(self, X, F, G):
        """The values of the points ``X`` for the next evaluation."""
        self.values = (X, F, G)

    def _evaluate(self, x, out, *args, **kwargs):
        X, F, G = self.values
        if x.shape != X.shape or not numpy.array_equal(x, X):
            raise RuntimeError("pymoo evaluates other points than it asked (%s, told %s)"
                               % (x.shape, X.shape))
        self.values = None
        out["F"] = F
        if self.n_ieq_constr:
            out["G"] = G


def _unevaluated(evaluator, pop):
    """The individuals of ``pop`` that ``evaluator`` would evaluate (those without every
    value it computes), as a population of the same individuals."""
    wanted = evaluator.evaluate_values_of
    if not evaluator.skip_already_evaluated:
        return pop
    return pop[[i for i, ind in enumerate(pop) if not all(e in ind.evaluated for e in wanted)]]


def _describe(value, depth=3):
    """A JSON-safe description of a configuration value: pymoo objects as their class
    and public attributes (``depth`` levels), pymoo variables as their value, large
    arrays as their shape."""
    if isinstance(value, Variable):
        return _describe(value.value, depth)
    if isinstance(value, numpy.ndarray) and value.size > 64:
        return {"array": list(value.shape)}
    if (type(value).__module__ or "").startswith("pymoo") or isinstance(value, IntegerRounding):
        kind = type(value)
        module = "optbench_plugin.adapters.pymoo" if kind is IntegerRounding else kind.__module__
        out = {"class": "%s.%s" % (module, kind.__qualname__)}
        if depth > 0:
            out.update(_attributes(value, depth - 1))
        return out
    return json_safe(value)


def _attributes(obj, depth):
    """The configuration attributes of a pymoo object (public, not run state, not
    methods), described."""
    return {k: _describe(v, depth) for k, v in sorted(vars(obj).items())
            if not k.startswith("_") and k not in _NOT_CONFIG and not inspect.isroutine(v)}


class Pymoo(Optimizer):
    """A pymoo algorithm stepped by ``ask()`` / ``tell(infills=pop)``."""

    name = "pymoo"
    version = __version__
    params = {"algorithm": "NSGA2", "pop_size": None, "n_partitions": 12,
              "termination": "budget", "options": {}}
    serves = {"integer": True, "constraints": True, "objectives": MAX_OBJECTIVES}
    library_seed_at = ["seed"]

    def libraries(self):
        """Python, pymoo and numpy versions."""
        return dict(super().libraries(), pymoo=pymoo.__version__, numpy=numpy.__version__)

    def check(self, params):
        """An algorithm of ``ALGORITHMS``, a population size, the partitions, the
        termination and constructor options the algorithm takes."""
        cls = _class(params["algorithm"])
        pop_size = integer(params, "pop_size", 1, allow_none=True)
        partitions = integer(params, "n_partitions", 1)
        termination = choice(params, "termination", ("budget", "default"))
        options = keyword_options(params, params["algorithm"], _constructor_names(cls),
                                  SET_BY_ADAPTER)
        return cls, pop_size, partitions, termination, options

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Build the algorithm and the problem, ``setup`` with ``seed32``; return the
        effective configuration."""
        cls, pop_size, partitions, termination, options = self.check(params)
        m, k = self.form["objectives"], self.form["constraints"]
        if m > 1 and not _multi_objective(cls):
            raise Unsupported("%s optimises one objective; the problem has %d (use NSGA2, "
                              "SMSEMOA, NSGA3, MOEAD, ...)" % (params["algorithm"], m))
        if m == 1 and params["algorithm"] in ONLY_MULTI:
            raise Unsupported("%s needs at least 2 objectives; the problem has 1" % params["algorithm"])
        for j, (lo, hi) in enumerate(zip(lower, upper)):
            if not lo < hi:
                raise Unsupported("pymoo needs lower < upper; coordinate %d has width 0" % j)
        self.lower, self.upper = numpy.array(lower), numpy.array(upper)
        self.integers = [j for j, d in enumerate(self.domains) if d == "integer"]
        kwargs = dict(options)
        if pop_size is not None:
            kwargs["pop_size"] = pop_size
        if _takes_ref_dirs(cls):
            from pymoo.util.ref_dirs import get_reference_directions

            kwargs["ref_dirs"] = (get_reference_directions("das-dennis", m, n_partitions=partitions)
                                  if m > 1 else numpy.array([[1.0]]))
        if self.integers and "repair" in _constructor_names(cls):
            kwargs["repair"] = IntegerRounding(self.integers)
        # A copy, as minimize() makes: pymoo's constructors share their default operators
        # (``survival=SPEA2Survival()`` in a signature), which keep state across runs.
        self.algorithm = copy.deepcopy(cls(**kwargs))
        self.repaired = isinstance(getattr(self.algorithm, "repair", None), IntegerRounding)
        self.problem = ToldProblem(lower, upper, m, k)
        setup = {"seed": seed32, "verbose": False}
        if termination == "budget" and budget["evaluations"] is not None:
            setup["termination"] = ("n_evals", budget["evaluations"])
        random.seed(seed32)
        numpy.random.seed(seed32)
        self.algorithm.setup(self.problem, **setup)
        self.library_seed = seed32
        self.infills = self.fresh = None
        given = {k: v for k, v in kwargs.items() if k not in ("ref_dirs", "repair")}
        config = {
            "algorithm": params["algorithm"],
            "class": "%s.%s" % (cls.__module__, cls.__name__),
            "arguments": json_safe(given),
            "attributes": _attributes(self.algorithm, 3),
            "seed": seed32,
            "termination": _describe(self.algorithm.termination, 1),
            "problem": {"n_var": dim, "n_obj": m, "n_ieq_constr": k},
            "pymoo": pymoo.__version__,
        }
        if "ref_dirs" in kwargs:
            config["ref_dirs"] = {"method": "das-dennis", "n_partitions": partitions,
                                  "directions": len(kwargs["ref_dirs"])}
        if self.integers:
            config["integer"] = {"variables": self.integers,
                                 "by": "repair IntegerRounding" if self.repaired
                                 else "rounded after ask, written back into the population"}
        return dict(sorted(config.items()))

    def ask(self, remaining, limit=1000):
        """The next population's points (clipped and rounded as the module says); ``[]``
        once pymoo's termination has fired."""
        algorithm = self.algorithm
        for _ in range(limit):
            if not algorithm.has_next():
                return []
            infills = algorithm.ask()
            if infills is None:  # outside the infill scheme: advance without infills
                algorithm.tell()
                continue
            pop = Population.create(infills) if isinstance(infills, Individual) else infills
            fresh = _unevaluated(algorithm.evaluator, pop)
            if len(fresh) > 0:
                break
            algorithm.evaluator.eval(self.problem, infills, algorithm=algorithm)
            algorithm.tell(infills=infills)  # nothing to evaluate: as minimize() does
        else:
            return []
        X = numpy.array(fresh.get("X"), dtype=float)
        admissible = numpy.clip(X, self.lower, self.upper)
        if self.integers:
            admissible[:, self.integers] = numpy.round(admissible[:, self.integers])
        if not numpy.array_equal(admissible, X):
            fresh.set("X", admissible)
        self.infills, self.fresh = infills, fresh
        return admissible.tolist()

    def tell(self, points, values, failed):
        """One objective: ``tell_evaluations`` of the values."""
        self.tell_evaluations(points, [[v] for v in values], [[] for _ in values], failed)

    def tell_evaluations(self, points, objectives, constraints, failed):
        """Write the told F (and G) into the population through pymoo's evaluator, then
        ``tell(infills=pop)``."""
        infills, fresh = self.infills, self.fresh
        self.infills = self.fresh = None
        self.problem.told(fresh.get("X"), numpy.array(objectives, dtype=float),
                          numpy.array(constraints, dtype=float))
        self.algorithm.evaluator.eval(self.problem, infills, algorithm=self.algorithm)
        self.algorithm.tell(infills=infills)

    def stop(self, reason):
        """Drop the algorithm."""
        self.algorithm = self.problem = self.infills = self.fresh = None


if __name__ == "__main__":
    main(Pymoo())
