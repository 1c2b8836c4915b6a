"""Replays the populations of an optbench `cmaes` run under the augmented Lagrangian through
pycma 4.6.0's `cma.ConstrainedFitnessAL` and compares the multipliers after every generation
(RESULTS.md section 2, "f8 re-examined").

The input is the output of `cargo run --example al_trace -- F D I SEEDS --populations`:
its `P` lines (each point's f and g) are fed to pycma as `cmaes_forms.py` feeds its own
points (`cfun(x)` for each point, then `cfun.update(es)`), and pycma's `lam` and `mu` are
compared with optbench's on the `T` lines. Prints, per seed, the generations and the
largest relative difference, and the first generation that differs by more than 1e-9.

    cargo run --example al_trace -- 8 10 1 3 --populations > /tmp/f8.txt
    python al_replay.py /tmp/f8.txt 10      # a venv with cma==4.6.0 and numpy
"""
import json
import re
import sys
import warnings

import cma
import numpy as np

warnings.simplefilter("ignore")


class NoEs:
    """`ConstrainedFitnessAL.update` with `which='best'` reads nothing from `es`."""


def main(path, dim):
    pops, ours = {}, {}
    for line in open(path):
        if line.startswith("P "):
            _, s, g, rest = line.split(" ", 3)
            pops[(int(s), int(g))] = json.loads(rest)
        elif line.startswith("T "):
            a = line.split(" ", 6)
            lam, mu = re.findall(r"\[[^\]]*\]", a[6])
            ours[(int(a[1]), int(a[2]))] = (json.loads(lam), json.loads(mu))
    for seed in sorted({s for s, _ in pops}):
        cur = {}
        cfun = cma.ConstrainedFitnessAL(lambda x: cur["f"], lambda x: cur["g"],
                                        dimension=dim, archives=False, logging=0)
        worst, first, gen = 0.0, None, 0
        while (seed, gen) in pops:
            for f, g in pops[(seed, gen)]:
                cur["f"], cur["g"] = f, g
                cfun(np.zeros(dim))
            cfun.update(NoEs())
            lam = [] if cfun.al.lam is None else [float(v) for v in cfun.al.lam]
            mu = [] if cfun.al.mu is None else [float(v) for v in cfun.al.mu]
            ol, om = ours[(seed, gen)]
            if len(ol + om) != len(lam + mu):
                first = first or (gen, ol, lam, om, mu)
            elif lam:
                d = max(abs(a - b) / max(abs(b), 1e-300) for a, b in zip(ol + om, lam + mu))
                if d > 1e-9 and first is None:
                    first = (gen, ol, lam, om, mu)
                worst = max(worst, d)
            gen += 1
        print(f"seed {seed}: {gen} generations, largest relative difference {worst:.3g}")
        if first:
            print("  first difference at generation %d: optbench lam %s, pycma lam %s, "
                  "optbench mu %s, pycma mu %s" % first)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
