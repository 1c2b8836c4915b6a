"""Uniform random search in the box, standard library only.

``python -m optbench_plugin.adapters.random_search``. Parameter ``batch``
(default 10): points per generation. The generator is
``random.Random(seed32)``, so a run is a pure function of the start message.
"""

import random

from .. import __version__, main
from ..optimizer import Optimizer
from ..util import integer


class RandomSearch(Optimizer):
    """Draws ``batch`` points uniformly in the box per generation; never finishes."""

    name = "random-search"
    version = __version__
    params = {"batch": 10}
    library_seed_at = ["seed"]

    def check(self, params):
        """``batch`` must be an integer >= 1."""
        integer(params, "batch", 1)

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        """A new ``random.Random(seed32)`` and the box."""
        self.batch = integer(params, "batch", 1)
        self.rng = random.Random(seed32)
        self.box = list(zip(lower, [hi - lo for lo, hi in zip(lower, upper)], upper))
        return {"batch": self.batch, "generator": "random.Random (MT19937)", "seed": seed32}

    def ask(self, remaining):
        """``batch`` uniform points."""
        r = self.rng.random
        return [[min(lo + w * r(), hi) for lo, w, hi in self.box] for _ in range(self.batch)]


if __name__ == "__main__":
    main(RandomSearch())
