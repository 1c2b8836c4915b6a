"""Any Optuna sampler as an optbench optimiser, over Optuna's ask-and-tell interface.

``python -m optbench_plugin.adapters.optuna`` (``pip install './python[optuna]'``).

Parameters:

- ``sampler`` ("TPESampler"): a name of ``SAMPLERS``: TPESampler, NSGAIISampler,
  NSGAIIISampler, RandomSampler, CmaEsSampler, QMCSampler, GPSampler (GPSampler
  needs PyTorch; without it the run is refused at start, ``unsupported``).
- ``options`` ({}): more keyword arguments of the sampler (plain JSON values:
  ``{"n_startup_trials": 20, "multivariate": false}``, ``{"population_size":
  20}``), checked against its signature; not ``seed``, ``constraints_func`` or
  ``x0``, which the adapter sets.
- ``batch`` (1): trials asked per generation (asked together, told together); 1
  is ``study.optimize``'s sequential loop.

The study is ``optuna.create_study(directions=["minimize"] * m, sampler=...)`` in
memory, with the sampler's ``seed = seed32``. Each point is one
``study.ask(distributions)`` of the typed variables, named ``x0, x1, ...`` (zero
padded, so that their sorted order is theirs): ``FloatDistribution(lower, upper)``
for a continuous one, ``IntDistribution(lower, upper)`` for an integer one,
``CategoricalDistribution(labels)`` for a categorical one (its point coordinate is the
label's code). Its values are told with ``study.tell(trial, values)`` (all m
objectives; ``inf`` for ``null``); a failed evaluation is told as
``TrialState.FAIL``.

Constraints go through the sampler's ``constraints_func``, which Optuna calls in
``tell`` (the sampler's ``after_trial``) and stores in the trial's system attributes
(``constraints``): the adapter keeps each told trial's row and ``constraints_func``
returns it. Only samplers with a ``constraints_func`` (TPESampler, NSGAIISampler,
NSGAIIISampler, GPSampler) take a problem with constraints; CmaEsSampler takes one
objective only. CmaEsSampler gets ``x0`` from the start message.

The effective configuration names the sampler's class, the arguments given, the
sampler's attributes after construction (``n_startup_trials``, ``population_size``,
the Parzen estimator's parameters, its strategies' classes, ...), the distributions
and the directions.
"""

import importlib.util
import inspect
import json
import math

import numpy
import optuna
from optuna.distributions import CategoricalDistribution, FloatDistribution, IntDistribution
from optuna.trial import TrialState

from .. import __version__, main
from ..errors import InvalidParams, Unsupported
from ..optimizer import Optimizer
from ..session import did_you_mean
from ..typed import CONTINUOUS, INTEGER, labels
from ..util import integer, json_safe, keyword_options

SAMPLERS = ("TPESampler", "NSGAIISampler", "NSGAIIISampler", "RandomSampler", "CmaEsSampler",
            "QMCSampler", "GPSampler")
"""The samplers by Optuna class name."""

ONE_OBJECTIVE = ("CmaEsSampler",)
NEEDS = {"GPSampler": "torch"}
"""Samplers that import a library only when they first sample (after their startup
trials): checked at start instead."""
SET_BY_ADAPTER = ("seed", "constraints_func", "x0")
_STATE = ("rng", "cma_rng", "thread_lock", "search_space", "random_sampler", "independent_sampler")
"""Sampler attributes that are run state or helpers, not configuration."""

MAX_OBJECTIVES = 16
"""The most objectives announced (TPE, NSGA-II, NSGA-III, random and QMC sampling take
any number; CmaEsSampler refuses m >= 2 at start)."""


def _sampler_class(name):
    if not isinstance(name, str) or name not in SAMPLERS:
        raise InvalidParams("unknown Optuna sampler %r%s; allowed: %s"
                            % (name, did_you_mean(name, SAMPLERS), ", ".join(SAMPLERS)))
    return getattr(optuna.samplers, name)


def _describe(value):
    """A JSON-safe description of a sampler attribute: named tuples as dicts, other
    objects as their class."""
    if hasattr(value, "_asdict"):
        return {k: _describe(v) for k, v in sorted(value._asdict().items())}
    if value is None or isinstance(value, (bool, int, float, str, list, tuple, dict)):
        return json_safe(value)
    if callable(value) and not isinstance(value, type) and hasattr(value, "__qualname__"):
        return json_safe(value)
    return "<%s.%s>" % (type(value).__module__, type(value).__qualname__)


def _attributes(sampler):
    out = {}
    for k, v in sorted(vars(sampler).items()):
        name = k.lstrip("_")
        if name in _STATE or name.startswith("cached"):
            continue
        out[name] = _describe(v)
    return out


class Optuna(Optimizer):
    """An Optuna study stepped by ``ask(distributions)`` / ``tell``."""

    name = "optuna"
    version = __version__
    params = {"sampler": "TPESampler", "options": {}, "batch": 1}
    serves = {"integer": True, "categorical": True, "constraints": True,
              "objectives": MAX_OBJECTIVES}
    library_seed_at = ["seed"]

    def libraries(self):
        """Python, Optuna and numpy versions."""
        return dict(super().libraries(), optuna=optuna.__version__, numpy=numpy.__version__)

    def check(self, params):
        """A sampler of ``SAMPLERS``, options its constructor takes, a batch size."""
        cls = _sampler_class(params["sampler"])
        known = set(inspect.signature(cls.__init__).parameters) - {"self"}
        options = keyword_options(params, params["sampler"], known, SET_BY_ADAPTER)
        return cls, options, integer(params, "batch", 1)

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Build the sampler and the study; return the effective configuration."""
        cls, options, self.batch = self.check(params)
        m, k = self.form["objectives"], self.form["constraints"]
        name = params["sampler"]
        takes = inspect.signature(cls.__init__).parameters
        if m > 1 and name in ONE_OBJECTIVE:
            raise Unsupported("%s optimises one objective; the problem has %d" % (name, m))
        if k and "constraints_func" not in takes:
            raise Unsupported("%s takes no constraints_func; the problem has %d constraint%s "
                              "(use TPESampler, NSGAIISampler, NSGAIIISampler or GPSampler)"
                              % (name, k, "s" if k > 1 else ""))
        width = len(str(dim - 1))
        self.names = ["x%0*d" % (width, j) for j in range(dim)]
        self.distributions = {}
        for n, d, lo, hi in zip(self.names, self.domains, lower, upper):
            if d == CONTINUOUS:
                self.distributions[n] = FloatDistribution(lo, hi)
            elif d == INTEGER:
                self.distributions[n] = IntDistribution(int(lo), int(hi))
            else:
                self.distributions[n] = CategoricalDistribution(labels(d))
        self.lower, self.upper = lower, upper
        kwargs = dict(options, seed=seed32)
        if k:
            self.constraints = {}
            kwargs["constraints_func"] = self._constraints_of
        if "x0" in takes:
            kwargs["x0"] = {n: (v if d == CONTINUOUS else int(round(v)) if d == INTEGER
                                else labels(d)[int(round(v))])
                            for n, d, v in zip(self.names, self.domains, x0)}
        if name in NEEDS and importlib.util.find_spec(NEEDS[name]) is None:
            raise Unsupported("%s needs %s, which is not installed" % (name, NEEDS[name]))
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        sampler = cls(**kwargs)
        self.study = optuna.create_study(directions=["minimize"] * m, sampler=sampler)
        self.trials = []
        config = {
            "sampler": name,
            "class": "%s.%s" % (cls.__module__, cls.__qualname__),
            "arguments": json_safe({a: v for a, v in kwargs.items() if a != "constraints_func"}),
            "attributes": _attributes(sampler),
            "seed": seed32,
            "batch": self.batch,
            "directions": ["minimize"] * m,
            "distributions": {n: json_safe(json.loads(optuna.distributions.distribution_to_json(d)))
                              for n, d in self.distributions.items()},
            "constraints": "constraints_func (the told rows)" if k else None,
            "optuna": optuna.__version__,
        }
        return dict(sorted(config.items()))

    def _constraints_of(self, trial):
        return self.constraints.pop(trial.number)

    def _coordinate(self, j, value):
        d = self.domains[j]
        if d == CONTINUOUS:
            return min(max(float(value), self.lower[j]), self.upper[j])
        if d == INTEGER:
            return float(value)
        return float(labels(d).index(value))

    def ask(self, remaining):
        """``batch`` trials, each a point of the distributions."""
        self.trials = [self.study.ask(self.distributions) for _ in range(self.batch)]
        return [[self._coordinate(j, t.params[n]) for j, n in enumerate(self.names)]
                for t in self.trials]

    def tell(self, points, values, failed):
        """One objective: ``tell_evaluations`` of the values."""
        self.tell_evaluations(points, [[v] for v in values], [[] for _ in values], failed)

    def tell_evaluations(self, points, objectives, constraints, failed):
        """``study.tell`` each trial its objectives (and keep its constraint row for
        ``constraints_func``), or ``TrialState.FAIL`` for a failed evaluation."""
        trials, self.trials = self.trials, []
        for trial, values, row, bad in zip(trials, objectives, constraints, failed):
            if bad:
                self.study.tell(trial, state=TrialState.FAIL)
                continue
            if self.form["constraints"]:
                self.constraints[trial.number] = [float(g) for g in row]
            self.study.tell(trial, [v if not math.isnan(v) else math.inf for v in values])

    def stop(self, reason):
        """Drop the study."""
        self.study = None
        self.trials = []


if __name__ == "__main__":
    main(Optuna())
