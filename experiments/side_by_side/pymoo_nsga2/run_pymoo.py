"""pymoo 0.6.2's NSGA-II on COCO's bbob-biobj (cocoex 2.8.2): the reference side of
optbench's NSGA-II comparison (experiments/side_by_side/pymoo_nsga2/README.md).

For each function, dimension and run: pymoo's ``NSGA2()`` with every default
(pop_size 100, SBX 0.9/15, PM 0.9/20, duplicate elimination), seed = run number, until
10^4 evaluations, on the cocoex problem (unobserved) wrapped as a vectorised pymoo
``Problem``. The wall time of ``minimize`` over its evaluations is pymoo's time per
evaluation, the problem's evaluations included (optbench's ``seconds`` include its own).
Then every evaluated point is fed, in order, to a fresh cocoex problem observed by
COCO's bbob-biobj logger, and the final hypervolume indicator is read from the last line
of the logger's ``.dat`` file (full precision; the ``.info`` file rounds it): COCO's value
``reference - hypervolume`` of all non-dominated points evaluated (optbench's ``best_f``
of a ``HypervolumeGap`` run).

    python run_pymoo.py --out pymoo.json [--functions 1,2,20,55] [--dims 5,10]
                        [--runs 15] [--evals 10000] [--instance 1]

Needs: pip install coco-experiment==2.8.2 pymoo==0.6.2 "numpy<2.4"
"""

import argparse
import glob
import json
import os
import shutil
import sys
import tempfile
import time

import cocoex
import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.problem import Problem
from pymoo.optimize import minimize


class Coco(Problem):
    """A cocoex problem as a vectorised pymoo problem; keeps every evaluated point."""

    def __init__(self, problem):
        super().__init__(
            n_var=problem.dimension,
            n_obj=problem.number_of_objectives,
            xl=problem.lower_bounds,
            xu=problem.upper_bounds,
        )
        self.problem = problem
        self.seen = []

    def _evaluate(self, X, out, *args, **kwargs):
        self.seen.append(np.array(X, copy=True))
        out["F"] = np.array([self.problem(x) for x in X])


def coco_indicator(f, d, instance, points):
    """COCO's final indicator (reference - hypervolume) of `points`, evaluated in order
    on an observed problem: the last line of the bbob-biobj logger's .dat file
    (evaluations, indicator at full precision; the .info file rounds to 2 digits)."""
    here = os.getcwd()
    folder = tempfile.mkdtemp(prefix="pymoo-coco-")
    try:
        # cocoex writes to exdata/<result_folder> under the working directory.
        os.chdir(folder)
        suite = cocoex.Suite("bbob-biobj", "", f"dimensions:{d} function_indices:{f} instance_indices:{instance}")
        observer = cocoex.Observer("bbob-biobj", "result_folder: r log_nondominated: none")
        problem = suite[0]
        problem.observe_with(observer)
        for x in points:
            problem(x)
        problem.free()
        del problem, observer, suite
        (dat,) = glob.glob(os.path.join(folder, "exdata", "**", "*_hyp.dat"), recursive=True)
        last = [l for l in open(dat) if not l.startswith("%")][-1].split()
        return float(last[1]), int(last[0])
    finally:
        os.chdir(here)
        shutil.rmtree(folder, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--functions", default="1,2,20,55")
    ap.add_argument("--dims", default="5,10")
    ap.add_argument("--runs", type=int, default=15)
    ap.add_argument("--evals", type=int, default=10_000)
    ap.add_argument("--instance", type=int, default=1)
    a = ap.parse_args()
    rows = []
    for d in map(int, a.dims.split(",")):
        for f in map(int, a.functions.split(",")):
            for run in range(1, a.runs + 1):
                suite = cocoex.Suite("bbob-biobj", "", f"dimensions:{d} function_indices:{f} instance_indices:{a.instance}")
                pb = Coco(suite[0])
                t0, c0 = time.perf_counter(), time.process_time()
                res = minimize(pb, NSGA2(), ("n_eval", a.evals), seed=run, verbose=False)
                seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
                X = np.concatenate(pb.seen)[: a.evals]
                gap, logged = coco_indicator(f, d, a.instance, X)
                rows.append(dict(function=f, dim=d, instance=a.instance, run=run,
                                 evaluations=int(res.algorithm.evaluator.n_eval),
                                 logged=logged, seconds=seconds, cpu_seconds=cpu, gap=gap))
                print(json.dumps(rows[-1]), file=sys.stderr)
    meta = dict(pymoo=__import__("pymoo").__version__, numpy=np.__version__,
                cocoex=cocoex.__version__, python=sys.version.split()[0])
    json.dump(dict(meta=meta, runs=rows), open(a.out, "w"), indent=1)


if __name__ == "__main__":
    main()
