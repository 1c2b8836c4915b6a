"""The ``cmaes`` package's CMA-ES and CMA-ES with margin as an optbench optimiser.

``python -m optbench_plugin.adapters.cmaes`` (``pip install './python[cmaes]'``).

Parameters:

- ``method`` ("auto"): "CMA" (continuous variables), "CMAwM" (CMA-ES with margin,
  Hamano et al. 2022: integer variables as steps of 1, continuous ones beside them)
  or "auto": CMAwM when the problem has an integer variable, else CMA. CMA on a
  problem with integer variables is refused (``unsupported``).
- ``sigma0`` (0.25): the initial step in units of each coordinate's width: the
  library gets ``sigma = sigma0`` and ``cov = diag(width^2)``, so the initial
  standard deviation of coordinate j is ``sigma0 * (upper_j - lower_j)``.
- ``popsize`` (None: the library's ``4 + floor(3 ln d)``).
- ``restarts`` ("none"): when ``should_stop()``, "none" ends the run (``points:
  []``); "ipop" doubles the population and restarts from a point drawn uniformly in
  the box with a new seed, both from ``random.Random(seed32)``.
- ``lr_adapt`` (False): CMA's learning-rate adaptation (Nomura et al. 2023).
- ``margin`` (None: the library's ``1 / (d * popsize)``): CMAwM's margin.

The library runs in the box's own coordinates: ``mean = x0`` (the start message's),
``bounds`` the box, ``steps`` 1 on the integer variables and 0 elsewhere (CMAwM),
``seed = seed32``. A generation is ``popsize`` calls of ``ask()``, told together with
``tell([(x, value), ...])``; CMAwM's ``ask()`` gives the point to evaluate (integral
on the integer variables, ``lower + k``) and the one to tell, which the adapter keeps.
Constraints and several objectives are not served.

The effective configuration names the class, every argument it got (``cov`` as its
diagonal), the population size used, the margin, and the strategy's constants after
the library computed them (``mu``, ``c1``, ``cmu``, ``c_sigma``, ``d_sigma``, ``cc``,
``tol_x``, ...).
"""

import random
import sys
from importlib.metadata import version

import cmaes
import numpy

from .. import __version__, main
from ..errors import Unsupported
from ..optimizer import Optimizer
from ..util import choice, clip, integer, json_safe, real

METHODS = ("auto", "CMA", "CMAwM")


def _constants(strategy):
    """The scalar constants of a ``cmaes.CMA`` (its private attributes, named without
    the underscore), for the configuration."""
    return {k.lstrip("_"): v for k, v in sorted(vars(strategy).items())
            if isinstance(v, (bool, int, float, numpy.integer, numpy.floating)) and k != "_g"}


class Cmaes(Optimizer):
    """``cmaes.CMA`` or ``cmaes.CMAwM`` stepped by ask/tell, with optional IPOP restarts."""

    name = "cmaes"
    version = __version__
    params = {"method": "auto", "sigma0": 0.25, "popsize": None, "restarts": "none",
              "lr_adapt": False, "margin": None}
    serves = {"integer": True}
    library_seed_at = ["seed"]

    def libraries(self):
        """Python, cmaes and numpy versions."""
        return dict(super().libraries(), cmaes=version("cmaes"), numpy=numpy.__version__)

    def check(self, params):
        """Every parameter ``start`` reads."""
        choice(params, "method", METHODS)
        real(params, "sigma0", positive=True)
        integer(params, "popsize", 2, allow_none=True)
        choice(params, "restarts", ("none", "ipop"))
        choice(params, "lr_adapt", (False, True))
        if params["margin"] is not None:
            real(params, "margin", positive=True)

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Build the first strategy from x0; return the effective configuration."""
        self.check(params)
        integers = [j for j, d in enumerate(self.domains) if d == "integer"]
        method = params["method"]
        if method == "auto":
            method = "CMAwM" if integers else "CMA"
        if method == "CMA" and integers:
            raise Unsupported("CMA does not serve the integer variables %s: use method CMAwM "
                              "(or auto)" % integers)
        widths = [hi - lo for lo, hi in zip(lower, upper)]
        if min(widths) <= 0:
            raise Unsupported("cmaes needs lower < upper; coordinate %d has width 0"
                              % widths.index(min(widths)))
        self.method, self.restarts = method, params["restarts"]
        self.lower, self.upper = lower, upper
        self.arguments = {
            "sigma": float(params["sigma0"]),
            "bounds": numpy.array([lower, upper], dtype=float).T,
            "cov": numpy.diag(numpy.array(widths, dtype=float) ** 2),
        }
        if method == "CMA":
            self.arguments["lr_adapt"] = params["lr_adapt"]
        else:
            self.arguments["steps"] = numpy.array(
                [1.0 if j in integers else 0.0 for j in range(dim)])
            self.arguments["margin"] = params["margin"]
        self.restart_rng = random.Random(seed32)
        self.strategy = self._new(numpy.array(x0, dtype=float), params["popsize"], seed32)
        self.told = None
        inner = self.strategy if method == "CMA" else self.strategy._cma
        config = {
            "class": "cmaes.%s" % method,
            "mean": list(x0),
            "seed": seed32,
            "population_size": self.strategy.population_size,
            "restarts": self.restarts,
            "constants": json_safe(_constants(inner)),
            "cmaes": version("cmaes"),
        }
        for k, v in self.arguments.items():
            config[k] = json_safe(numpy.diag(v) if k == "cov" else v)
        if method == "CMAwM":
            config["margin"] = float(self.strategy.margin) if integers else None
        return dict(sorted(config.items()))

    def _new(self, mean, popsize, seed):
        kind = cmaes.CMA if self.method == "CMA" else cmaes.CMAwM
        return kind(mean=mean, seed=seed, population_size=popsize, **self.arguments)

    def ask(self, remaining):
        """One generation of ``population_size`` points; ``[]`` or an IPOP restart once
        ``should_stop()``."""
        if self.strategy.should_stop():
            if self.restarts == "none":
                return []
            mean = [lo + (hi - lo) * self.restart_rng.random()
                    for lo, hi in zip(self.lower, self.upper)]
            seed = self.restart_rng.randrange(1, 2**32)
            popsize = 2 * self.strategy.population_size
            sys.stderr.write("cmaes: IPOP restart with popsize %d\n" % popsize)
            self.strategy = self._new(numpy.array(clip(mean, self.lower, self.upper)), popsize, seed)
        asked = [self.strategy.ask() for _ in range(self.strategy.population_size)]
        if self.method == "CMA":
            self.told = asked
            return [clip(x, self.lower, self.upper) for x in asked]
        self.told = [x_tell for _, x_tell in asked]
        return [clip(x_eval, self.lower, self.upper) for x_eval, _ in asked]

    def tell(self, points, values, failed):
        """Tell the strategy its own points with their values."""
        self.strategy.tell(list(zip(self.told, values)))
        self.told = None

    def stop(self, reason):
        """Drop the strategy."""
        self.strategy = self.told = None


if __name__ == "__main__":
    main(Cmaes())
