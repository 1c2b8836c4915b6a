"""Feeds the genotypes of an optbench `cmaes` run under the augmented Lagrangian to
pycma 4.6.0's `CMAEvolutionStrategy.tell`, generation by generation, and compares the
mean, sigma, p_sigma, p_c and C both hold after each tell (RESULTS.md section 2, "f8
re-examined", item 4).

The input is `cargo run --example al_trace -- F D I SEEDS --populations --states`. pycma
starts from optbench's start (`I` line: genotype mean, sigma0, C0 = I), without bounds
(so its genotype is the point told; optbench's box transform maps genotypes to the points
it evaluates, and the update of both sees the unrepaired genotypes), with optbench's
(the tutorial's) c1, cmu, cc, cs and damping set (`--pycma-constants` keeps pycma's). The
AL values are pycma's own `ConstrainedFitnessAL` of the logged f and g (the multipliers
are bit-identical to optbench's, `al_replay.py`). Every generation, pycma's `ask` is
called (its bookkeeping), then `tell(optbench's genotypes, AL values)`.

Prints, per seed, the first generation at which a quantity differs by more than `tol`
(relative, as max |a - b| / max |b|) and the largest differences.

    cargo run --example al_trace -- 8 10 12 1 --populations --states > /tmp/f8s.txt
    python cma_replay.py /tmp/f8s.txt 10 [--pycma-constants]
"""
import json
import sys
import warnings

import cma
import numpy as np

warnings.simplefilter("ignore")


def tutorial(n, lam):
    """The tutorial's Table 1, as optbench's `cmaes/weights.rs` computes them."""
    mu = lam // 2
    raw = np.log((lam + 1) / 2) - np.log(np.arange(1, lam + 1))
    mueff = raw[:mu].sum() ** 2 / (raw[:mu] ** 2).sum()
    cc = (4 + mueff / n) / (n + 4 + 2 * mueff / n)
    c1 = 2 / ((n + 1.3) ** 2 + mueff)
    cmu = min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((n + 2) ** 2 + mueff))
    cs = (mueff + 2) / (n + mueff + 5)
    ds = 1 + 2 * max(0, np.sqrt((mueff - 1) / (n + 1)) - 1) + cs
    return dict(cc=cc, c1=c1, cmu=cmu, cs=cs, ds=ds)


def chi_n(n):
    """The tutorial's `E ||N(0, I)||` (pycma's `Mh.chiN` differs in the 4th digit)."""
    return n ** 0.5 * (1 - 1 / (4 * n) + 1 / (21 * n ** 2))


def tutorial_hsig(self, es):
    """The tutorial's h_sigma (pycma's threshold is `2 + 4 / (N + 1)` on `|ps|^2 / N`)."""
    self._update_ps(es)
    g = es.countiter
    return (np.linalg.norm(self.ps) / np.sqrt(1 - (1 - self.cs) ** (2 * g))
            < (1.4 + 2 / (es.N + 1)) * chi_n(es.N))


def align(es, dim):
    """pycma's details that differ from the tutorial at the 1e-5 level, set to optbench's:
    C0 = I (pycma perturbs its diagonal by 1e-5 i to break ties), chi_n and h_sigma."""
    es.sm.C = np.eye(dim)
    es.sm.update_now(-1)
    cma.utilities.math.Mh.chiN = staticmethod(chi_n)
    cma.sigma_adaptation.CMAAdaptSigmaCSA.hsig = tutorial_hsig


def rel(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


def main(path, dim, keep_pycma, tol=1e-9):
    init, pops, states = {}, {}, {}
    for line in open(path):
        tag, rest = line[:2], line[2:]
        if tag == "I ":
            s, j = rest.split(" ", 1)
            init[int(s)] = json.loads(j)
        elif tag in ("P ", "S "):
            s, g, j = rest.split(" ", 2)
            (pops if tag == "P " else states)[(int(s), int(g))] = json.loads(j)
    for seed in sorted(init):
        st0 = init[seed]
        lam = len(pops[(seed, 0)])
        es = cma.CMAEvolutionStrategy(st0["m"], st0["sigma"],
                                      {"popsize": lam, "verbose": -9, "seed": seed,
                                       "tolstagnation": 0, "CMA_active": True})
        assert np.allclose(np.reshape(st0["C"], (dim, dim)), np.eye(dim))
        if not keep_pycma:
            align(es, dim)
            t = tutorial(dim, lam)
            es.c1_dynamic, es.cmu_dynamic, es.cc_dynamic = t["c1"], t["cmu"], t["cc"]
            es.adapt_sigma.cs, es.adapt_sigma.damps = t["cs"], t["ds"]
        cur = {}
        cfun = cma.ConstrainedFitnessAL(lambda x: cur["f"], lambda x: cur["g"],
                                        dimension=dim, archives=False, logging=0)
        first, worst, gen = {}, {}, 0
        while (seed, gen) in states:
            s = states[(seed, gen)]
            es.ask()
            vals = []
            for f, g in pops[(seed, gen)]:
                cur["f"], cur["g"] = f, g
                vals.append(cfun(np.zeros(dim)))
            X = [np.asarray(x) for x in s["x"]]
            es.tell(X, vals, check_points=False)  # no repair: they were sampled
            cfun.update(es)
            ours = {"mean": s["m"], "sigma": s["sigma"], "ps": s["ps"], "pc": s["pc"],
                    "C": np.reshape(s["C"], (dim, dim)).T}
            theirs = {"mean": es.mean, "sigma": es.sigma, "ps": es.adapt_sigma.ps,
                      "pc": es.pc, "C": es.sm.C}
            for k in ours:
                d = rel(ours[k], theirs[k])
                worst[k] = max(worst.get(k, 0), d)
                if d > tol and k not in first:
                    first[k] = (gen, d)
            gen += 1
        print(f"seed {seed}: {gen} generations")
        for k in worst:
            f = first.get(k)
            print(f"  {k:5s} largest relative difference {worst[k]:.3g}; "
                  + (f"first > {tol:g} at generation {f[0]} ({f[1]:.3g})" if f else "never above tol"))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), "--pycma-constants" in sys.argv)
