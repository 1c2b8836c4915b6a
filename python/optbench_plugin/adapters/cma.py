"""pycma's CMA-ES as an optbench optimiser.

``python -m optbench_plugin.adapters.cma`` (``pip install './python[cma]'``).

Parameters:

- ``sigma0`` (0.25): the initial step size, in unit-cube units (a quarter of
  the box's width in every coordinate).
- ``popsize`` (None: pycma's ``4 + 3 ln(dim)``).
- ``restarts`` ("none"): when ``es.stop()`` is truthy, "none" ends the run
  (``points: []``); "ipop" doubles the population and restarts from a point
  drawn uniformly in the box, with a new pycma seed, both drawn from
  ``random.Random(seed32)``.
- ``map`` ("unit"): "unit" runs pycma on ``[0, 1]^dim`` and maps its points
  affinely to the box, so that the isotropic ``sigma0`` and pycma's
  tolerances (``tolx``, ``tolfun`` are absolute) mean the same on every box
  and every coordinate has the same scale; "raw" runs pycma in the box itself
  (``bounds = [lower, upper]``) with ``CMA_stds`` the box widths, so the
  initial step is ``sigma0`` times the width of each coordinate, as when
  pycma is called directly on the problem's own coordinates.
- ``options`` ({}): more pycma options (``cma.CMAOptions()``), except
  ``seed``, ``bounds`` and ``popsize``, which the adapter sets.

Integer variables (``serves = {"integer": True}``): every integer coordinate of
a point is rounded to the nearest integer in the box before it is sent (the value
told is that of the rounded point, for pycma's own solution), and with
``map="raw"`` pycma gets ``integer_variables`` (the integer variables' indices),
its integer handling that keeps their step sizes from collapsing below 1.
Categorical variables are not served (pycma would treat the codes as ordered).

pycma gets ``{'bounds': ..., 'seed': seed32, 'verbose': -9}`` (no output, no
``outcmaes/`` files). Its ``seed`` option seeds numpy's global generator,
which pycma samples from. The effective configuration is all of ``es.opts``
after pycma applied its defaults (JSON-safe, sorted), with ``popsize`` the
population actually used.
"""

import random
import sys

import cma
import numpy

from .. import __version__, main
from ..errors import InvalidParams, Unsupported
from ..optimizer import Optimizer
from ..session import did_you_mean
from ..util import choice, clip, integer, json_safe, real

SET_BY_ADAPTER = ("bounds", "popsize", "seed", "integer_variables")


class Cma(Optimizer):
    """pycma's ``CMAEvolutionStrategy`` stepped by ask/tell, with optional IPOP restarts."""

    name = "pycma"
    version = __version__
    params = {"sigma0": 0.25, "popsize": None, "restarts": "none", "map": "unit", "options": {}}
    serves = {"integer": True}

    def libraries(self):
        """Python, pycma and numpy versions."""
        return dict(super().libraries(), cma=cma.__version__, numpy=numpy.__version__)

    library_seed_at = ["seed"]

    def check(self, params):
        """The parameters as ``start`` uses them: sigma0, popsize, restarts, map, options
        (a pycma option name that does not exist is named with the nearest one)."""
        sigma0 = real(params, "sigma0", positive=True)
        popsize = integer(params, "popsize", 2, allow_none=True)
        restarts = choice(params, "restarts", ("none", "ipop"))
        mapping = choice(params, "map", ("unit", "raw"))
        extra = params["options"]
        if not isinstance(extra, dict):
            raise InvalidParams("options must be an object of pycma options, not %r" % (extra,))
        fixed = sorted(set(extra) & set(SET_BY_ADAPTER))
        if fixed:
            raise InvalidParams("options may not set %s: the adapter sets them" % ", ".join(fixed))
        known = cma.CMAOptions()
        unknown = sorted(set(extra) - set(known))
        if unknown:
            raise InvalidParams(
                "unknown pycma options: %s%s" % (", ".join(unknown), did_you_mean(unknown[0], known))
            )
        return sigma0, popsize, restarts, mapping, extra

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Check the parameters, build the first ``CMAEvolutionStrategy``; return ``es.opts``."""
        sigma0, popsize, self.restarts, self.map, extra = self.check(params)
        widths = [hi - lo for lo, hi in zip(lower, upper)]
        if min(widths) <= 0:
            raise Unsupported("pycma needs lower < upper; coordinate %d has width 0" % widths.index(min(widths)))

        self.lower, self.upper, self.widths = lower, upper, widths
        self.integers = [j for j, d in enumerate(self.domains or []) if d == "integer"]
        self.opts = {"verbose": -9}
        if self.map == "unit":
            self.opts["bounds"] = [0, 1]
            mean = clip([(x - lo) / w for x, lo, w in zip(x0, lower, widths)], [0.0] * dim, [1.0] * dim)
        else:
            self.opts["bounds"] = [list(lower), list(upper)]
            self.opts["CMA_stds"] = widths
            mean = list(x0)
            if self.integers:
                self.opts["integer_variables"] = list(self.integers)
        self.opts.update(extra)
        self.sigma0 = sigma0
        self.restart_rng = random.Random(seed32)
        self.es = self._new_es(mean, popsize, seed32)
        self.solutions = None
        config = dict(json_safe(dict(self.es.opts)))
        config.update(
            popsize=self.es.popsize, sigma0=sigma0, map=self.map, restarts=self.restarts, x0=mean
        )
        if self.integers:
            config["rounded"] = list(self.integers)
        return dict(sorted(config.items()))

    def _new_es(self, mean, popsize, seed):
        opts = dict(self.opts, seed=seed)
        if popsize is not None:
            opts["popsize"] = popsize
        return cma.CMAEvolutionStrategy(mean, self.sigma0, opts)

    def _restart(self):
        dim = len(self.lower)
        u = [self.restart_rng.random() for _ in range(dim)]
        mean = u if self.map == "unit" else clip(
            [lo + w * v for lo, w, v in zip(self.lower, self.widths, u)], self.lower, self.upper
        )
        seed = self.restart_rng.randrange(1, 2**32)
        popsize = 2 * self.es.popsize
        sys.stderr.write("pycma: IPOP restart with popsize %d after %r\n" % (popsize, dict(self.es.stop())))
        self.es = self._new_es(mean, popsize, seed)

    def _to_box(self, x):
        if self.map == "unit":
            x = [lo + w * v for lo, w, v in zip(self.lower, self.widths, x)]
        x = clip(x, self.lower, self.upper)
        for j in self.integers:
            x[j] = float(round(x[j]))
        return x

    def ask(self, remaining):
        """One pycma generation in the box; ``[]`` or an IPOP restart once ``es.stop()``."""
        if self.es.stop():
            if self.restarts == "none":
                return []
            self._restart()
        self.solutions = self.es.ask()
        return [self._to_box(x) for x in self.solutions]

    def tell(self, points, values, failed):
        """Tell pycma the values of its own (unit-cube or raw) solutions."""
        self.es.tell(self.solutions, values)
        self.solutions = None

    def stop(self, reason):
        """Drop the strategy."""
        self.es = self.solutions = None


if __name__ == "__main__":
    main(Cma())
