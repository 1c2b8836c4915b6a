"""A conforming plugin with bad habits: it prints, and leaves a thread behind.

Uses the global ``random`` (seeded by the base class before every start).
"""

import os
import random
import threading

from optbench_plugin import Optimizer, main


class Messy(Optimizer):
    name = "messy"

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        print("banner of a library that prints")
        threading.Thread(target=threading.Event().wait).start()  # never ends, not a daemon
        self.box = list(zip(lower, upper))
        return {}

    def ask(self, remaining):
        os.write(1, b"C code writing on descriptor 1\n")
        return [[random.uniform(lo, hi) for lo, hi in self.box] for _ in range(3)]


if __name__ == "__main__":
    main(Messy())
