"""Side by side: optbench's `cmaes` (pycma's augmented Lagrangian) against pycma 4.6.0's
`cma.ConstrainedFitnessAL` on bbob-constrained, and optbench's `cmawm` against the
`cmaes` 0.13.1 package's `CMAwM` on bbob-mixint, on the problems of cocoex 2.8.2.

For every problem of an optbench results directory (experiments/side_by_side/
cmaes_al.toml and cmawm.toml), the reference runs once per instance on the same cocoex problem with
the same start distribution (a uniform point of the box, sigma0 = 0.3 of the width, no
restarts) and the same budget. The statistic is the median over the instances of the
evaluations until the best feasible value is within each target of the optimum
(unsuccessful runs count as infinite), the ratio optbench / reference, and a 95% bootstrap
interval of that ratio (both sides resampled; these distributions are heavy-tailed, so a
median of 15 or 30 runs moves by 1.5x between samples: RESULTS.md section 2). With suite
`bbob` (experiments/side_by_side/cmaes_bbob.toml) the reference is pycma's plain loop on
the unconstrained problems, to check `cmaes`'s two sets of constants (`constants =
"tutorial"` and `"pycma"`) against pycma where no augmented Lagrangian is involved.

Run (the references take about 10 minutes of CPU here):

    cargo run --bin optbench -- run experiments/side_by_side/cmaes_al.toml --out /tmp/al
    cargo run --bin optbench -- run experiments/side_by_side/cmawm.toml --out /tmp/wm
    python3 -m venv /tmp/refs && /tmp/refs/bin/pip install coco-experiment==2.8.2 \
        cma==4.6.0 cmaes==0.13.1 "numpy<2.4"
    S=experiments/side_by_side/cmaes_forms.py
    /tmp/refs/bin/python $S reference bbob-constrained /tmp/al.json
    /tmp/refs/bin/python $S reference bbob-mixint /tmp/wm.json
    /tmp/refs/bin/python $S compare /tmp/al.json,/tmp/wm.json /tmp/al /tmp/wm

More runs per instance (an experiment with `repetitions = R`, as cmaes_al_f8.toml): `reference
SUITE OUT R [FUNCTIONS [DIMS]]` (comma-separated lists) runs repetition r of each instance
with seed `instance + 1000 r`; compare pairs the runs by (problem, repetition), so a reference
with fewer repetitions than the optbench run compares only those it has.
"""

import json
import math
import statistics
import sys
import warnings
from collections import defaultdict
from pathlib import Path

import cma
import cocoex
import numpy as np
from cmaes import CMAwM

TARGETS = [1e1, 1e0, 1e-1, 1e-2, 1e-3, 1e-5]


class Hits:
    """Every improvement of the best feasible value: (evaluation, value)."""

    def __init__(self):
        self.count, self.best, self.trace = 0, math.inf, []

    def seen(self, f, feasible=True):
        self.count += 1
        if feasible and f < self.best:
            self.best = f
            self.trace.append((self.count, f))


def start(problem, rng):
    lb, ub = np.asarray(problem.lower_bounds), np.asarray(problem.upper_bounds)
    return lb, ub, lb + rng.random(len(lb)) * (ub - lb)


def pycma_al(problem, budget, seed):
    """pycma's documented loop: tell the AL fitness, then `cfun.update(es)`."""
    hits = Hits()
    rng = np.random.default_rng(seed)
    lb, ub, x0 = start(problem, rng)
    w = ub - lb
    last = {}

    def constraints(x):
        g = problem.constraint(x)
        f = problem(x)
        last["f"] = f
        hits.seen(f, all(gi <= 0 for gi in g))
        return list(g)

    cfun = cma.ConstrainedFitnessAL(lambda x: last["f"], constraints, archives=False,
                                    logging=0)  # no files of its logger
    # tolstagnation 0: as pycma's fmin_con2 (and ConstrainedFitnessAL's example) set it
    # under the augmented Lagrangian, and as optbench's cmaes skips its stagnation rule there.
    opts = {"bounds": [list(lb), list(ub)], "CMA_stds": list(w / w.max()),
            "seed": seed, "verbose": -9, "tolstagnation": 0}
    es = cma.CMAEvolutionStrategy(list(x0), 0.3 * w.max(), opts)
    while not es.stop() and hits.count < budget:
        X = es.ask()
        if hits.count + len(X) > budget:
            for x in X[: budget - hits.count]:
                cfun(x)
            break
        es.tell(X, [cfun(x) for x in X])
        cfun.update(es)
    return hits.trace


def pycma_plain(problem, budget, seed):
    """pycma's ask-and-tell loop on an unconstrained problem, with the same start and
    bounds as `pycma_al` and pycma's own termination criteria (stagnation included)."""
    hits = Hits()
    rng = np.random.default_rng(seed)
    lb, ub, x0 = start(problem, rng)
    w = ub - lb
    opts = {"bounds": [list(lb), list(ub)], "CMA_stds": list(w / w.max()),
            "seed": seed, "verbose": -9}
    es = cma.CMAEvolutionStrategy(list(x0), 0.3 * w.max(), opts)
    while not es.stop() and hits.count < budget:
        X = es.ask()
        F = []
        for x in X[: budget - hits.count]:
            F.append(problem(x))
            hits.seen(F[-1])
        if len(F) < len(X):
            break
        es.tell(X, F)
    return hits.trace


def cmaes_cmawm(problem, budget, seed):
    """The `cmaes` package's CMAwM loop: evaluate x_for_eval, tell x_for_tell."""
    hits = Hits()
    rng = np.random.default_rng(seed)
    lb, ub, mean = start(problem, rng)
    w = ub - lb
    n, k = len(lb), problem.number_of_integer_variables
    steps = np.zeros(n)
    steps[:k] = 1.0  # cocoex's integer variables come first
    opt = CMAwM(mean=mean, sigma=0.3 * w.max(), bounds=np.stack([lb, ub], axis=1),
                steps=steps, seed=seed, cov=np.diag((w / w.max()) ** 2))
    while hits.count < budget:
        told = []
        for _ in range(opt.population_size):
            if hits.count >= budget:
                break
            x_eval, x_tell = opt.ask()
            v = problem(x_eval)
            hits.seen(v)
            told.append((x_tell, v))
        if len(told) < opt.population_size:
            break
        opt.tell(told)
        if opt.should_stop():
            break
    return hits.trace


# The problems and budgets (evaluations per variable) of
# experiments/side_by_side/cmaes_al.toml and cmawm.toml.
PROBLEMS = {
    "bbob-constrained": ([1, 8, 14], [2, 5, 10], 2000),
    "bbob-mixint": ([1, 2], [5, 10], 1000),
    # experiments/side_by_side/cmaes_bbob.toml: the unimodal bbob functions, no restarts.
    "bbob": ([1, 2, 6, 8, 10, 11, 12, 14], [5, 10], 2000),
}
RUNS = {"bbob-constrained": "pycma_al", "bbob-mixint": "cmaes_cmawm", "bbob": "pycma_plain"}
# cocoex's suite options: bbob's instances 1-15 as optbench numbers them (bbob's own
# default and `year:2009` list other instances under the same indices), the others 2022's.
SUITE_OPTIONS = {"bbob": "instances:1-15"}
INSTANCES = range(1, 16)


def hits(trace, fopt):
    """Evaluations until the best value is within each target of `fopt` (inf: never)."""
    out = [math.inf] * len(TARGETS)
    for e, best in trace:
        for k, t in enumerate(TARGETS):
            if out[k] == math.inf and best - fopt <= t:
                out[k] = e
    return out


def key(suite, fn, dim, inst, rep):
    """The trace's key: repetition 0 as before, later ones with an ` r<rep>` suffix."""
    return f"{suite} {fn} {dim} {inst}" + (f" r{rep}" if rep else "")


def reference(suite, out, reps=1, functions=None, dims=None):
    """Runs the reference on every problem of `suite` (or of `functions` x `dims`),
    `reps` runs per instance (seed `inst + 1000 rep`: repetition 0 is seed `inst`); writes
    the traces to `out` after each run (a run already in `out` is kept)."""
    run = globals()[RUNS[suite]]
    all_functions, all_dims, per_dim = PROBLEMS[suite]
    traces = json.loads(Path(out).read_text()) if Path(out).exists() else {}
    for fn in functions or all_functions:
        for dim in dims or all_dims:
            for inst in INSTANCES:
                for rep in range(reps):
                    k = key(suite, fn, dim, inst, rep)
                    if k in traces:
                        continue
                    coco = cocoex.Suite(suite, SUITE_OPTIONS.get(suite, "year:2022"), f"dimensions:{dim} "
                                        f"function_indices:{fn} instance_indices:{inst}")
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        trace = run(coco[0], per_dim * dim, inst + 1000 * rep)
                    traces[k] = trace
                    Path(out).write_text(json.dumps(traces))
                    print(coco[0].id, rep, len(trace), file=sys.stderr, flush=True)


def ratio_interval(ours, ref, resamples=2000):
    """The 2.5 and 97.5 percentiles of median(ours) / median(ref) over `resamples`
    bootstrap resamples of each side (seeded: the same lists give the same interval);
    runs that miss the target count as infinite, as in the medians."""
    rng = np.random.default_rng(12345)
    a = np.median(rng.choice(np.asarray(ours, float), (resamples, len(ours))), axis=1)
    b = np.median(rng.choice(np.asarray(ref, float), (resamples, len(ref))), axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.where(np.isinf(a) & np.isinf(b), np.nan, a / b)
    r = r[~np.isnan(r)]
    return (np.percentile(r, 2.5), np.percentile(r, 97.5)) if len(r) else (math.nan, math.nan)


def compare(reference_files, results):
    traces = {}
    for f in reference_files:
        traces.update(json.loads(Path(f).read_text()))
    records = [json.loads(line) for d in results
               for line in Path(d, "results.jsonl").read_text().splitlines() if line.strip()]
    groups = defaultdict(lambda: defaultdict(list))
    for r in records:
        p = r["problem_params"]
        suite = r["problem"].split("?")[0]
        fn, dim, inst = p["function"], p["dim"], p["instance"]
        k = key(suite, fn, dim, inst, r.get("rep", 0))
        if k not in traces:
            continue
        ours = hits([(e["eval"], e["best"]) for e in r["trace"]], r["optimum"])
        ref = hits(traces[k], r["optimum"])
        groups[(suite, r["optimizer"], fn, dim)]["ours"].append(ours)
        groups[(suite, r["optimizer"], fn, dim)]["ref"].append(ref)
    ratios = defaultdict(list)
    print("| suite | optimizer | f | dim | runs | target | median evals optbench | reference "
          "| ratio | 95% interval |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (name, opt, fn, dim), g in sorted(groups.items()):
        for k, t in enumerate(TARGETS):
            ours, ref = [h[k] for h in g["ours"]], [h[k] for h in g["ref"]]
            a, b = statistics.median(ours), statistics.median(ref)
            if math.isinf(a) and math.isinf(b):
                continue
            ratio = a / b
            ratios[name].append(ratio)
            lo, hi = ratio_interval(ours, ref)
            print(f"| {name} | {opt} | {fn} | {dim} | {len(ours)} | {t:g} | {a:g} | "
                  f"{b:g} | {ratio:.2f} | {lo:.2f}-{hi:.2f} |")
    for name, rs in ratios.items():
        finite = [r for r in rs if 0 < r < math.inf]
        gm = math.exp(sum(math.log(r) for r in finite) / len(finite)) if finite else math.nan
        print(f"\n{name}: geometric mean ratio {gm:.3f} over {len(finite)} finite of "
              f"{len(rs)} (function, dim, target); median ratio {statistics.median(rs):.3f}")


if __name__ == "__main__":
    if sys.argv[1] == "reference":
        # reference SUITE OUT [REPS [FUNCTIONS [DIMS]]], lists comma-separated
        extra = sys.argv[4:]
        ints = lambda i: [int(v) for v in extra[i].split(",")] if len(extra) > i else None
        reference(sys.argv[2], sys.argv[3], int(extra[0]) if extra else 1, ints(1), ints(2))
    else:
        compare(sys.argv[2].split(","), sys.argv[3:])
