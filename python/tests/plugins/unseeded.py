"""A plugin that breaks determinism: it draws from the operating system."""

import random

from optbench_plugin import Optimizer, main


class Unseeded(Optimizer):
    name = "unseeded"

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        self.rng = random.SystemRandom()
        self.box = list(zip(lower, upper))
        return {}

    def ask(self, remaining):
        return [[self.rng.uniform(lo, hi) for lo, hi in self.box]]


if __name__ == "__main__":
    main(Unseeded())
