"""A problem plugin with integer variables and a constraint (tests/typed_plugins.rs).

Variables: x0 integer in [-3, 3], x1 integer in [0, 5], x2 continuous in [-2, 2].
Objective (x0 - 1)^2 + (x1 - 2)^2 + x2^2, constraint g = 4 - x0 - x1 <= 0.
Worked by hand: the unconstrained optimum (1, 2, 0) has x0 + x1 = 3 < 4; on the
integer points with x0 + x1 >= 4 the least value of (x0 - 1)^2 + (x1 - 2)^2 is 1, at
(2, 2) and (1, 3); so the constrained optimum is 1.0 at (2, 2, 0) and (1, 3, 0).

Parameter ``typed`` (default true): false defines the plain continuous sphere-like
problem of the same box (no domains, no form), for the old-style byte test.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from optbench_plugin import Problem, main  # noqa: E402
from typed_support import log_requests  # noqa: E402


class Typed(Problem):
    name = "typed-problem"
    version = "1.0.0"
    params = {"typed": True}

    def define(self, params):
        self.typed = bool(params["typed"])
        d = {"id": "typed", "dim": 3, "lower": [-3.0, 0.0, -2.0], "upper": [3.0, 5.0, 2.0]}
        if self.typed:
            d["domains"] = ["integer", "integer", "continuous"]
            d["form"] = {"objectives": 1, "constraints": 1, "noisy": False}
            d["optimum"] = 1.0
        return d

    def evaluate(self, x):
        f = (x[0] - 1) ** 2 + (x[1] - 2) ** 2 + x[2] ** 2
        if not self.typed:
            return f
        return {"objectives": f, "constraints": [4 - x[0] - x[1]]}


if __name__ == "__main__":
    log_requests()
    main(Typed())
