"""An example Python problem: ``f(x) = sum((x_i - center)^2)`` on ``[-5, 5]^dim``.

``python -m optbench_plugin.problems.quadratic``. Parameters ``dim`` (10) and
``center`` (0.5, within the box). The optimum is 0 at ``(center, ...)``; the
quality measure ``norm`` is the distance to it.
"""

import math

from .. import __version__, main
from ..problem import Problem
from ..util import integer, real

LOWER, UPPER = -5.0, 5.0


class Quadratic(Problem):
    """The sphere shifted to ``(center, ..., center)``."""

    name = "py-quadratic"
    version = __version__
    params = {"dim": 10, "center": 0.5}

    def define(self, params):
        """The box ``[-5, 5]^dim`` and the optimum at ``(center, ...)``."""
        dim = integer(params, "dim", 1)
        self.center = real(params, "center", LOWER, UPPER)
        return {
            "id": "py-quadratic",
            "dim": dim,
            "lower": [LOWER] * dim,
            "upper": [UPPER] * dim,
            "optimum": 0.0,
            "optimum_location": [self.center] * dim,
            "quality": ["norm"],
        }

    def evaluate(self, x):
        """``sum((x_i - center)^2)``, summed exactly (``math.fsum``)."""
        c = self.center
        return math.fsum((v - c) ** 2 for v in x)

    def quality(self, x):
        """``norm``: the distance to the optimum."""
        return {"norm": math.sqrt(self.evaluate(x))}


if __name__ == "__main__":
    main(Quadratic())
