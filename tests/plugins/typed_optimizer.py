"""An optimiser plugin that serves what $TYPED_SERVES lists (tests/typed_plugins.rs):
comma-separated words of ``integer``, ``categorical``, ``constraints``. It draws
uniform points from ``random.Random(seed32)``, rounded in every integer or categorical
variable (by half a unit off with $TYPED_CHEAT=1, which a claim of integer variables
forbids), and keeps the best feasible point it was told of (in its log)."""

import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from optbench_plugin import Optimizer, main  # noqa: E402
from typed_support import log_requests  # noqa: E402


class TypedRandom(Optimizer):
    name = "typed-random"
    version = "1.0.0"
    params = {"batch": 4}
    serves = {w: True for w in os.environ.get("TYPED_SERVES", "").split(",") if w}

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        self.rng = random.Random(seed32)
        self.box = list(zip(lower, upper))
        self.batch = params["batch"]
        self.best = math.inf
        return {"batch": self.batch, "domains": self.domains, "form": self.form}

    def ask(self, remaining):
        out = []
        for _ in range(self.batch):
            x = []
            for (lo, hi), d in zip(self.box, self.domains):
                v = lo + (hi - lo) * self.rng.random()
                if d != "continuous":
                    v = float(round(v)) + (0.5 if os.environ.get("TYPED_CHEAT") and v < hi else 0.0)
                x.append(min(v, hi))
            out.append(x)
        return out

    def tell_evaluations(self, points, objectives, constraints, failed):
        for o, g in zip(objectives, constraints):
            if all(c <= 0 for c in g) and o[0] < self.best:
                self.best = o[0]
                sys.stderr.write("typed-random: best feasible %r\n" % self.best)


if __name__ == "__main__":
    log_requests()
    main(TypedRandom())
