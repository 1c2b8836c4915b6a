"""Any nevergrad optimiser as an optbench optimiser.

``python -m optbench_plugin.adapters.nevergrad`` (``pip install './python[nevergrad]'``).

Parameters: ``optimizer`` (default "NGOpt"): a name in
``ng.optimizers.registry``; ``num_workers`` (default 1): candidates per
generation (asked together, told together).

The parametrization is ``ng.p.Array(init=x0, lower=lower, upper=upper)``
with ``random_state = np.random.RandomState(seed32)``: every optimiser starts
from the run's x0 (drawn by optbench from the run's seed), not from the box
centre, so that another seed is another run even for optimisers that draw
nothing at first (Cobyla, which NGOpt picks at small budgets). The optimiser
gets the run's evaluation budget (some require it). At every start the
adapter also seeds:

- numpy's global generator and ``random`` with ``seed32``: nevergrad draws
  from ``np.random`` in places (some mutations, ``_Rescaled``);
- pycma's documented default option
  ``cma.options_parameters.cma_default_options['seed']`` with ``seed32``:
  some nevergrad optimisers call pycma without a seed (``CmaFmin2``, which
  NGOpt picks inside a metamodel for small budgets, runs ``cma.fmin`` with
  pycma's default ``seed='time'`` and would differ from run to run).

At stop the optimiser is dropped and collected, which ends the thread of
nevergrad's recast optimisers (Cobyla, which NGOpt picks for some budgets,
runs on one), and the threads started during the run are joined.
"""

import gc
import sys
import threading
import time

import cma.options_parameters
import nevergrad as ng
import numpy

from .. import __version__, main
from ..errors import InvalidParams, Unsupported
from ..optimizer import Optimizer
from ..session import nearest
from ..util import clip, integer, json_safe, seed_everything


def _registered(name):
    registry = ng.optimizers.registry
    if not isinstance(name, str) or name not in registry:
        best = nearest(name, sorted(registry))
        hint = "did you mean %r?" % best if best else "none is close"
        raise InvalidParams(
            "unknown nevergrad optimizer %r (%s; %d are registered: ng.optimizers.registry)"
            % (name, hint, len(registry))
        )
    return registry[name]


class Nevergrad(Optimizer):
    """A nevergrad optimiser stepped by ask/tell, ``num_workers`` candidates at a time."""

    name = "nevergrad"
    version = __version__
    params = {"optimizer": "NGOpt", "num_workers": 1}

    def __init__(self):
        self.opt = None
        self.candidates = []
        self.threads_before = set()

    def libraries(self):
        """Python, nevergrad and numpy versions."""
        return dict(super().libraries(), nevergrad=ng.__version__, numpy=numpy.__version__)

    library_seed_at = ["pycma_default_seed"]

    def check(self, params):
        """A registered optimiser (a typo is named with the nearest name) and a number of
        workers it supports."""
        name = params["optimizer"]
        factory = _registered(name)
        workers = integer(params, "num_workers", 1)
        if workers > 1 and getattr(factory, "no_parallelization", False):
            raise InvalidParams("%s does not support num_workers > 1" % name)
        return name, factory, workers

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Seed everything, build the optimiser from x0; return its name, class, configuration."""
        name, factory, workers = self.check(params)
        for i, (lo, hi) in enumerate(zip(lower, upper)):
            if not lo < hi:
                raise Unsupported("nevergrad needs lower < upper; coordinate %d has width 0" % i)
        evaluations = budget["evaluations"]
        self.lower, self.upper, self.workers = lower, upper, workers
        self.threads_before = set(threading.enumerate())
        seed_everything(seed32)
        cma.options_parameters.cma_default_options["seed"] = seed32
        parametrization = ng.p.Array(
            init=numpy.array(x0), lower=numpy.array(lower), upper=numpy.array(upper)
        )
        parametrization.random_state = numpy.random.RandomState(seed32)
        self.opt = factory(parametrization=parametrization, budget=evaluations, num_workers=workers)
        self.candidates = []
        config = {
            "optimizer": name,
            "class": type(self.opt).__name__,
            "factory": json_safe(factory) if isinstance(factory, type) else repr(factory),
            "factory_config": json_safe(getattr(factory, "_config", None)),
            "num_workers": workers,
            "budget": evaluations,
            "parametrization": "Array(init=x0, lower, upper) of dimension %d, RandomState(seed32)"
            % dim,
            "pycma_default_seed": seed32,
            "nevergrad": ng.__version__,
        }
        selected = getattr(self.opt, "optim", None)  # NGOpt and its kin choose an optimiser
        if selected is not None:
            config["selected"] = getattr(selected, "name", type(selected).__name__)
        return config

    def ask(self, remaining):
        """``num_workers`` candidates, kept for tell."""
        self.candidates = [self.opt.ask() for _ in range(self.workers)]
        return [clip(c.value, self.lower, self.upper) for c in self.candidates]

    def tell(self, points, values, failed):
        """Tell each kept candidate its loss (``inf`` for none)."""
        for candidate, value in zip(self.candidates, values):
            self.opt.tell(candidate, value)
        self.candidates = []

    def stop(self, reason, timeout=5.0):
        """Drop the optimiser and join the threads the run started (at most ``timeout`` s)."""
        self.opt = None
        self.candidates = []
        gc.collect()  # runs the recast optimisers' __del__, which tells their thread to end
        until = time.monotonic() + timeout
        for thread in set(threading.enumerate()) - self.threads_before:
            thread.join(max(0.0, until - time.monotonic()))
            if thread.is_alive():
                sys.stderr.write("nevergrad: thread %r still runs after stop\n" % thread.name)


if __name__ == "__main__":
    main(Nevergrad())
