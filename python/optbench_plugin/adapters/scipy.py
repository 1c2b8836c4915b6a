"""SciPy's differential evolution and Nelder-Mead, inverted into ask/tell.

``python -m optbench_plugin.adapters.scipy`` (``pip install './python[scipy]'``).

Parameter ``method``:

- ``"differential_evolution"`` (default): ``differential_evolution`` with
  ``vectorized=True`` (one generation is one batch), ``updating='deferred'``,
  ``polish=False`` (L-BFGS-B would spend evaluations outside the
  generations), ``maxiter=10**9``, ``tol=0``, ``atol=0`` (optbench owns the
  budget; the run ends early only when every energy of a generation is
  equal) and ``seed32`` as ``rng=`` (``seed=`` in SciPy before 1.15). Its
  parameters: ``popsize`` (15), ``strategy`` ('best1bin'), ``mutation``
  ([0.5, 1]: dithering), ``recombination`` (0.7), ``init``
  ('latinhypercube').
- ``"nelder-mead"``: ``minimize(method='Nelder-Mead', bounds=...)`` from the
  framework's ``x0``, then restarted from points drawn uniformly in the box
  by ``random.Random(seed32)`` until the budget ends. Its parameters:
  ``xatol`` (1e-4), ``fatol`` (1e-4), ``maxfev`` (None: SciPy's
  ``200 * dim``), ``adaptive`` (False).

A coordinate that SciPy's scaling rounds one ulp past a bound is clipped
before it is sent, and the value of the clipped point is told.
"""

import inspect
import random

import numpy
import scipy
from scipy.optimize import differential_evolution, minimize

from .. import __version__, main
from ..errors import InvalidParams
from ..inverted import Inverted
from ..optimizer import Optimizer
from ..util import choice, clip, integer, real

METHODS = ("differential_evolution", "nelder-mead")
STRATEGIES = (
    "best1bin", "best1exp", "rand1bin", "rand1exp", "rand2bin", "rand2exp",
    "randtobest1bin", "randtobest1exp", "currenttobest1bin", "currenttobest1exp",
    "best2bin", "best2exp",
)
INITS = ("latinhypercube", "sobol", "halton", "random")
SEED_KEYWORD = "rng" if "rng" in inspect.signature(differential_evolution).parameters else "seed"
"""``rng`` where SciPy has it (1.15 and later), else the older ``seed``."""


def _mutation(value):
    """SciPy's ``mutation``: a number in [0, 2), or a pair ``[low, high]`` (dithering)."""
    parts = value if isinstance(value, list) else [value]
    ok = len(parts) in (1, 2) and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v < 2 for v in parts
    )
    if not ok or parts != sorted(parts):
        raise InvalidParams(
            "mutation must be a number in [0, 2) or a pair [low, high] of them, not %r" % (value,)
        )
    return (float(parts[0]), float(parts[1])) if len(parts) == 2 else float(parts[0])


class Scipy(Optimizer):
    """SciPy optimisers through ``Inverted``: one thread per run, joined at stop."""

    name = "scipy"
    version = __version__
    params = {
        "method": "differential_evolution",
        "popsize": 15,
        "strategy": "best1bin",
        "mutation": [0.5, 1],
        "recombination": 0.7,
        "init": "latinhypercube",
        "xatol": 1e-4,
        "fatol": 1e-4,
        "maxfev": None,
        "adaptive": False,
    }

    def __init__(self):
        self._inverted = None

    def libraries(self):
        """Python, SciPy and numpy versions."""
        return dict(super().libraries(), scipy=scipy.__version__, numpy=numpy.__version__)

    library_seed_at = [SEED_KEYWORD]

    def check(self, params):
        """Every value ``start`` reads, for the chosen method."""
        method = choice(params, "method", METHODS)
        if method == "differential_evolution":
            choice(params, "strategy", STRATEGIES)
            integer(params, "popsize", 1)
            _mutation(params["mutation"])
            real(params, "recombination", 0.0, 1.0)
            choice(params, "init", INITS)
        else:
            integer(params, "maxfev", 1, allow_none=True)
            real(params, "xatol", 0.0)
            real(params, "fatol", 0.0)
            choice(params, "adaptive", (False, True))

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """Check the parameters, prepare the inverted run; return every option used."""
        self.check(params)
        self.library_seed_at = [SEED_KEYWORD] if params["method"] == "differential_evolution" else None
        self.lower, self.upper = lower, upper
        bounds = list(zip(lower, upper))
        method = choice(params, "method", METHODS)
        if method == "differential_evolution":
            options = {
                "strategy": choice(params, "strategy", STRATEGIES),
                "maxiter": 10**9,
                "popsize": integer(params, "popsize", 1),
                "tol": 0,
                "atol": 0,
                "mutation": _mutation(params["mutation"]),
                "recombination": real(params, "recombination", 0.0, 1.0),
                SEED_KEYWORD: seed32,
                "polish": False,
                "init": choice(params, "init", INITS),
                "updating": "deferred",
                "vectorized": True,
                "workers": 1,
            }
            self._inverted = Inverted(
                lambda f: differential_evolution(f, bounds, **options), vectorized=True
            )
            config = dict(options, seed_keyword=SEED_KEYWORD)
        else:
            maxfev = integer(params, "maxfev", 1, allow_none=True) or 200 * dim
            options = {
                "xatol": real(params, "xatol", 0.0),
                "fatol": real(params, "fatol", 0.0),
                "maxfev": maxfev,
                "maxiter": maxfev,  # each iteration costs >= 1 evaluation: never the binding limit
                "adaptive": bool(choice(params, "adaptive", (False, True))),
            }
            restarts = random.Random(seed32)

            def run(f):
                """Nelder-Mead from x0, then from uniform restarts, until stopped."""
                x = x0
                while True:
                    minimize(f, x, method="Nelder-Mead", bounds=bounds, options=options)
                    x = clip([restarts.uniform(lo, hi) for lo, hi in bounds], lower, upper)

            self._inverted = Inverted(run)
            config = dict(
                options,
                bounds="the box",
                x0="the start message's x0, then uniform restarts from random.Random(seed32)",
            )
        config.update(method=method, scipy=scipy.__version__, numpy=numpy.__version__)
        return dict(sorted(config.items()))

    def ask(self, remaining):
        """The points of SciPy's next call of f (a DE generation, or one point)."""
        return [clip(p, self.lower, self.upper) for p in self._inverted.ask()]

    def tell(self, points, values, failed):
        """Return the values to SciPy."""
        self._inverted.tell(values)

    def stop(self, reason):
        """End SciPy's thread."""
        self._inverted.stop()
        self._inverted = None


if __name__ == "__main__":
    main(Scipy())
