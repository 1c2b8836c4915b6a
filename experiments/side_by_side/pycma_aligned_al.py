"""pycma 4.6.0's own AL loop on bbob-constrained (`cmaes_forms.pycma_al`), once with its
defaults and once with optbench's `cmaes` update: the tutorial's c1, cmu, cc, cs and
damping, its chi_n and h_sigma, C0 = I (`cma_replay.align`). `cma_replay.py` shows that
update equals optbench's bit for bit up to rounding drift when both see the same
genotypes; this measures what that algorithm needs inside pycma's loop, sampler and start
(RESULTS.md section 2, "f8 re-examined", item 4).

    for i in $(seq 1 15); do echo "$i $(target/debug/examples/al_trace F DIM $i 0 |
        awk '/FOPT/{print $2}')"; done > FOPTS        # optbench's f_opt per instance
    python pycma_aligned_al.py F DIM REPS FOPTS [--aligned [--constants-only | --details-only]]
"""
import math
import statistics
import sys
import warnings

import cma
import cocoex

import cma_replay
import cmaes_forms

warnings.simplefilter("ignore")


class Aligned(cma.CMAEvolutionStrategy):
    """`CMAEvolutionStrategy` with optbench's constants and details."""

    def __init__(self, x0, sigma0, opts):
        super().__init__(x0, sigma0, opts)
        if "--constants-only" not in sys.argv:
            cma_replay.align(self, self.N)
        if "--details-only" not in sys.argv:
            t = cma_replay.tutorial(self.N, self.popsize)
            self.c1_dynamic, self.cmu_dynamic, self.cc_dynamic = t["c1"], t["cmu"], t["cc"]
            self.adapt_sigma.cs, self.adapt_sigma.damps = t["cs"], t["ds"]


def main(fn, dim, reps, fopts, aligned):
    fopt = dict(tuple(map(float, line.split())) for line in open(fopts))
    if aligned:
        cmaes_forms.cma.CMAEvolutionStrategy = Aligned
    rows = []
    for inst in range(1, 16):
        for rep in range(reps):
            coco = cocoex.Suite("bbob-constrained", "year:2022", f"dimensions:{dim} "
                                f"function_indices:{fn} instance_indices:{inst}")
            p = coco[0]
            trace = cmaes_forms.pycma_al(p, 2000 * dim, inst + 1000 * rep)
            rows.append(cmaes_forms.hits(trace, fopt[inst]))
    meds = [statistics.median(r[k] for r in rows) for k in range(3)]
    print(f"f{fn} {dim}-D {' '.join(sys.argv[5:]) or 'defaults'}: {len(rows)} runs, median "
          "evaluations to " + ", ".join(f"{t:g}: {m:g}" for t, m in zip(cmaes_forms.TARGETS, meds)))


if __name__ == "__main__":
    main(int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], "--aligned" in sys.argv)
